#include "vic/designer/search_stages.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlopt.hpp>

#include "vic/designer/nlopt_adapter.h"

namespace vic::design {
namespace {

// The dual solve of one LD_CCSAQ / LD_MMA step stops after this many
// evaluations: NLopt's default of 100000 spent 48 s on one step of the
// switched baseline's search on the default problem (seed 4); with 1000
// that step takes a fraction of a second.
constexpr int kDualEvaluations = 1000;

// The normalised objective of a candidate whose run did not complete: far
// above every completed one (J of the start is the normalisation).
constexpr double kFailedRunObjective = 1e3;

// Offsets of the NLopt constraints (normalised): NLopt counts a constraint
// within its tolerance as met; these make the points it settles on strictly
// feasible, as the incumbent requires. The cheap ones by far less than any
// margin that matters, the limits by 1e-4 of the limit.
constexpr double kCheapOffset = 1e-7;
constexpr double kLimitOffset = 1e-4;

// COBYLA's first step, as a fraction of each variable's range (the
// constants are on a log scale: 0.05 of ln(upper/lower) is a 35 % step for
// a K range of 10-20000 N/m).
constexpr double kDerivativeFreeInitialStep = 0.05;

// The finite limits of a problem, as (scenario, quantity) pairs: quantity 0
// is the peak contact force, 1-3 the joint torques (objective.h's order).
struct LimitIndex {
  int scenario, quantity;
  double limit;
};

std::vector<LimitIndex> FiniteLimits(const SearchInput& in) {
  std::vector<LimitIndex> out;
  const ScenarioLimits& l = in.problem->limits;
  const int S = static_cast<int>(in.objective->scenarios().size());
  for (int s = 0; s < S; ++s) {
    if (std::isfinite(l.peak_contact_force_N)) out.push_back({s, 0, l.peak_contact_force_N});
    for (int q = 0; q < 3; ++q) {
      if (std::isfinite(l.max_torque_Nm[q])) out.push_back({s, 1 + q, l.max_torque_Nm[q]});
    }
  }
  return out;
}

int NloptAlgorithm(GradientMethod m) {
  switch (m) {
    case GradientMethod::kSlsqp:
      return nlopt::LD_SLSQP;
    case GradientMethod::kMma:
      return nlopt::LD_MMA;
    case GradientMethod::kCcsaq:
      break;
  }
  return nlopt::LD_CCSAQ;
}

double LimitValue(const ScenarioRun& r, int quantity) {
  return quantity == 0 ? r.peak_contact_force_N : r.max_torque_Nm[quantity - 1];
}

// J of the best feasible point, else of the least violating simulated one:
// the normalisation that makes the objective of order one.
double Reference(const SearchState& state) {
  const SearchPoint& b = state.best().feasible ? state.best() : state.least_violating();
  const double j = b.simulated && b.evaluation.ok ? b.evaluation.objective_m2 : 0.0;
  return j > 0.0 && std::isfinite(j) ? j : 1.0;
}

}  // namespace

std::string GradientStage(SearchState* state, const std::vector<double>& x0, int max_evaluations) {
  const SearchInput& in = state->in();
  const int n = in.family->size();
  const int m_cheap = in.constraints->size();
  const std::vector<LimitIndex> limits = FiniteLimits(in);
  const int m = m_cheap + static_cast<int>(limits.size());
  const double reference = Reference(*state);

  // NLopt asks for the objective and then the constraints at the same x:
  // one simulation (with its gradient) serves both.
  struct Cached {
    std::vector<double> x;
    double f = 0.0;
    std::vector<double> grad, c, jac;
  } cache;
  int evaluations = 0;
  auto at = [&](const double* x) -> const Cached& {
    if (!cache.x.empty() && std::memcmp(cache.x.data(), x, n * sizeof(double)) == 0) return cache;
    ++evaluations;
    cache.x.assign(x, x + n);
    SearchPoint p;
    p.x = cache.x;
    p.g.resize(m_cheap);
    std::vector<double> g_jac(static_cast<std::size_t>(m_cheap) * n);
    in.constraints->Evaluate(x, p.g.data(), g_jac.data());
    state->AddCheapEvaluation();
    p.g_max = *std::max_element(p.g.begin(), p.g.end());
    double J = 0.0;
    std::vector<double> dJ(n), limit_gradient;
    const long before = in.objective->simulations();
    const bool ok =
        in.objective->Gradient(*in.family, x, &J, dJ.data(), &p.evaluation, &limit_gradient);
    state->AddSimulations(in.objective->simulations() - before);
    p.simulated = true;
    state->Consider(p);
    cache.grad.assign(n, 0.0);
    if (ok) {
      cache.f = J / reference;
      for (int j = 0; j < n; ++j) cache.grad[j] = dJ[j] / reference;
    } else {
      cache.f = kFailedRunObjective;
    }
    cache.c.assign(m, 0.0);
    cache.jac.assign(static_cast<std::size_t>(m) * n, 0.0);
    for (int i = 0; i < m_cheap; ++i) cache.c[i] = p.g[i] + kCheapOffset;
    std::copy(g_jac.begin(), g_jac.end(), cache.jac.begin());
    for (std::size_t k = 0; k < limits.size(); ++k) {
      const LimitIndex& l = limits[k];
      const int row = m_cheap + static_cast<int>(k);
      // A run that stopped early has no meaningful maxima: report the limit
      // as broken so that the step is cut back.
      const double value =
          ok ? LimitValue(p.evaluation.runs[l.scenario], l.quantity) : 2.0 * l.limit;
      cache.c[row] = value / l.limit - 1.0 + kLimitOffset;
      if (!ok) continue;
      const double* d =
          limit_gradient.data() + static_cast<std::size_t>(4 * l.scenario + l.quantity) * n;
      for (int j = 0; j < n; ++j) cache.jac[static_cast<std::size_t>(row) * n + j] = d[j] / l.limit;
    }
    return cache;
  };
  NloptProblem p;
  p.lower = in.family->lower();
  p.upper = in.family->upper();
  p.objective = [&](const double* x, double* grad) {
    const Cached& c = at(x);
    if (grad) std::copy(c.grad.begin(), c.grad.end(), grad);
    return c.f;
  };
  p.constraint_count = m;
  p.constraints = [&](const double* x, double* c, double* J) {
    const Cached& cc = at(x);
    std::copy(cc.c.begin(), cc.c.end(), c);
    if (J) std::copy(cc.jac.begin(), cc.jac.end(), J);
  };
  p.should_stop = [&]() { return evaluations >= max_evaluations || state->OutOfTime(); };
  NloptSettings settings;
  settings.max_evaluations = max_evaluations;
  settings.xtol_rel = 1e-6;
  settings.ftol_rel = 1e-6;
  settings.dual_max_evaluations = kDualEvaluations;
  std::vector<double> x = x0;
  return RunNlopt(NloptAlgorithm(in.problem->search.gradient_method), p, settings, &x);
}

std::string DerivativeFreeStage(SearchState* state, const std::vector<double>& x0,
                                int max_evaluations) {
  const SearchInput& in = state->in();
  const int n = in.family->size();
  const int m_cheap = in.constraints->size();
  const double reference = Reference(*state);
  SearchPoint last;
  int evaluations = 0;
  auto at = [&](const double* x) -> const SearchPoint& {
    if (!last.x.empty() && std::memcmp(last.x.data(), x, n * sizeof(double)) == 0) return last;
    ++evaluations;
    last = state->Evaluate(x, true);
    return last;
  };
  NloptProblem p;
  p.lower = in.family->lower();
  p.upper = in.family->upper();
  p.objective = [&](const double* x, double*) {
    const SearchPoint& q = at(x);
    return q.evaluation.ok ? q.evaluation.objective_m2 / reference : kFailedRunObjective;
  };
  p.constraint_count = m_cheap + 2;
  p.constraints = [&](const double* x, double* c, double*) {
    const SearchPoint& q = at(x);
    for (int i = 0; i < m_cheap; ++i) c[i] = q.g[i] + kCheapOffset;
    c[m_cheap] = q.evaluation.limit_violation + kLimitOffset;
    c[m_cheap + 1] = q.evaluation.ok ? -1.0 : 1.0;
  };
  p.should_stop = [&]() { return evaluations >= max_evaluations || state->OutOfTime(); };
  NloptSettings settings;
  settings.max_evaluations = max_evaluations;
  settings.initial_step.resize(n);
  for (int i = 0; i < n; ++i)
    settings.initial_step[i] = kDerivativeFreeInitialStep * (p.upper[i] - p.lower[i]);
  std::vector<double> x = x0;
  return RunNlopt(nlopt::LN_COBYLA, p, settings, &x);
}

}  // namespace vic::design
