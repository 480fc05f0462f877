#include "vic/designer/pareto.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace vic::design {
namespace {

// A family's score, NaN for every term when it has none: no feasible
// schedule under this limit.
FamilyScore Measured(const FamilyDesign& f) {
  FamilyScore s = f.score;
  if (f.feasible) return s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.certified = false;
  s.swing_rms_error_m = s.stance_tangential_rms_error_m = s.peak_contact_force_N = nan;
  s.max_torque_Nm = {nan, nan, nan};
  s.objective_m = nan;
  return s;
}

}  // namespace

std::vector<double> ParetoForceLimits(const DesignProblem& problem, int points) {
  if (points < kMinParetoPoints || points > kMaxParetoPoints)
    throw std::invalid_argument(
        "--pareto: expected a count of force limits from " + std::to_string(kMinParetoPoints) +
        " to " + std::to_string(kMaxParetoPoints) + ", got " + std::to_string(points));
  const double L = problem.limits.peak_contact_force_N;
  if (!std::isfinite(L) || !(L > 0.0))
    throw std::invalid_argument(
        "limits.peak_contact_force_N: a Pareto sweep needs a finite, positive peak-contact-force "
        "limit to sweep around");
  std::vector<double> limits(points);
  for (int k = 0; k < points; ++k) {
    // L * span^(2k/(n-1) - 1): L / span at k = 0, L * span at k = n - 1.
    const double exponent = 2.0 * k / (points - 1) - 1.0;
    limits[k] = L * std::pow(kParetoSpan, exponent);
  }
  limits.front() = L / kParetoSpan;  // exactly, whatever pow's rounding
  limits.back() = L * kParetoSpan;
  return limits;
}

std::vector<ParetoPoint> SweepParetoFronts(const DesignProblem& problem, int points,
                                           const ParetoCallback& progress) {
  const std::vector<double> limits = ParetoForceLimits(problem, points);
  std::vector<ParetoPoint> out(limits.size());
  // From the loosest limit down, each design also starting from the one
  // before it (continuation along the front): a schedule that met a
  // slightly looser limit is often a few steps from one that meets this
  // one, where the problem's own starts, made for no limit, may not get
  // inside in their budget.
  WarmStarts warm;
  for (int run = 0; run < points; ++run) {
    const int k = points - 1 - run;
    DesignProblem p = problem;
    p.limits.peak_contact_force_N = limits[k];
    ParetoProgress where;
    where.index = run;
    where.count = points;
    where.force_limit_N = limits[k];
    if (progress) progress(where);
    const auto start = std::chrono::steady_clock::now();
    const DesignResult r = Design(
        p,
        [&](const SearchProgress& s) {
          if (!progress) return;
          ParetoProgress inner = where;
          inner.stage = &s;
          progress(inner);
        },
        warm);
    ParetoPoint& point = out[k];
    point.force_limit_N = limits[k];
    point.scores.push_back(Measured(r.variable));
    if (r.constant) point.scores.push_back(Measured(*r.constant));
    if (r.switched) point.scores.push_back(Measured(*r.switched));
    point.simulations = r.simulations;
    point.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto keep = [](const FamilyDesign& f, std::vector<double>* x) {
      if (f.feasible) *x = f.x;  // else the last feasible one stays
    };
    keep(r.variable, &warm.variable);
    if (r.constant) keep(*r.constant, &warm.constant);
    if (r.switched) keep(*r.switched, &warm.switched);
    if (progress) {
      where.done = &point;
      progress(where);
    }
  }
  return out;
}

}  // namespace vic::design
