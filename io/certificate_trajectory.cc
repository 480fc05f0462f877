#include "vic/io/certificate_trajectory.h"

#include <algorithm>
#include <cmath>

#include "vic/certifier.h"
#include "vic/format_number.h"
#include "vic/trajectory_certifier.h"

namespace vic::io {
namespace {

// The profile's step (the checks for all t do not depend on it beyond the
// scale of their round-off allowance): the design problems' default.
constexpr double kProfileStep_s = 1e-3;

// Relative slack on comparing two enclosures of the same minimum.
constexpr double kRelSlack = 1e-9;

std::string Exact(double v) { return FormatNumber(v, "%.17g"); }

bool ReadMatrix(const nlohmann::json& j, Matrix3d* out) {
  if (!j.is_array() || j.size() != 3) return false;
  for (int r = 0; r < 3; ++r) {
    if (!j[r].is_array() || j[r].size() != 3) return false;
    for (int c = 0; c < 3; ++c) {
      if (!j[r][c].is_number()) return false;
      (*out)(r, c) = j[r][c].get<double>();
    }
  }
  return out->allFinite();
}

double NumberOr(const nlohmann::json& entry, const char* key, double fallback) {
  const auto it = entry.find(key);
  return it != entry.end() && it->is_number() ? it->get<double>() : fallback;
}

// The string at `key`, or "" where there is none or it is not a string (the
// finding then names what was expected).
std::string StringOr(const nlohmann::json& entry, const char* key) {
  const auto it = entry.find(key);
  return it != entry.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

void RecheckTrajectoryCondition(const nlohmann::json& entry, ConditionId id,
                                const ImpedanceSchedule& s, const std::optional<LegModel>& leg,
                                const std::optional<GaitParameters>& gait, double eps,
                                std::vector<CertificateFinding>* findings,
                                std::vector<std::string>* not_checked) {
  const std::string name = ConditionName(id);
  const std::string method = StringOr(entry, "method");
  if (method != MethodName(CheckMethod::kIntervalTube)) {
    not_checked->push_back(name + ": recorded by the method '" + method +
                           "' (the sampled fast mode proves nothing between samples to re-check)");
    return;
  }
  if (!leg || !gait) {
    not_checked->push_back(name +
                           ": the schedule file carries no certified_for leg and gait to "
                           "check it on");
    return;
  }
  Matrix3d X = Matrix3d::Zero();
  if (id == ConditionId::kT1) {
    const auto it = entry.find("observer_gain_X_s_per_kg");
    if (it == entry.end() || !ReadMatrix(*it, &X)) {
      not_checked->push_back(name + ": the certificate records no observer gain for it");
      return;
    }
  }
  auto add = [&](const std::string& item, bool agrees, const std::string& detail) {
    findings->push_back({name + ": " + item, agrees, detail});
  };
  CertifierOptions o;
  o.eps = eps;
  o.tube_radius_m = NumberOr(entry, "tube_radius_m", -1.0);
  o.tube_velocity_mps = NumberOr(entry, "tube_velocity_mps", -1.0);
  std::string why;
  if (!o.IsValid(&why)) {
    add("tube", false, "the certificate's tube is not one the certifier takes: " + why);
    return;
  }
  TrajectoryProfile profile;
  if (!ComputeTrajectoryProfile(*leg, CycloidGait(*gait), kProfileStep_s, &profile, &why)) {
    add("the gait", false, "the schedule file's gait: " + why);
    return;
  }
  const ConditionResult d = id == ConditionId::kT1
                                ? CertifyTheorem1(X, profile, o)
                                : CertifyAssumption3(s, profile, id == ConditionId::kA3Upper, o);
  const std::string verdict = StringOr(entry, "verdict");
  const std::string found = VerdictName(d.verdict);
  add("verdict", verdict == found,
      found + " for all t over the tube of " + FormatNumber(o.tube_radius_m * 1e3, "%.3g") +
          " mm and " + FormatNumber(o.tube_velocity_mps, "%.3g") + " m/s" +
          (verdict == found ? "" : "; the certificate says " + verdict));
  const nlohmann::json& worst_j = entry.value("worst_margin", nlohmann::json(nullptr));
  const nlohmann::json& time_j = entry.value("worst_margin_time_s", nlohmann::json(nullptr));
  if (!worst_j.is_number() || !time_j.is_number()) {
    add("margins", false, "the certificate gives no worst margin or no time for it");
    return;
  }
  const double worst = worst_j.get<double>(), time = time_j.get<double>();
  const double lower = NumberOr(entry, "margin_lower_bound", -INFINITY);
  const double slack = 4.0 * d.roundoff + kRelSlack * std::max(std::abs(worst), 1e-300);
  // Both enclosures hold the true minimum over the tube: they must meet.
  bool ok = lower <= d.worst_margin + slack && d.margin_lower_bound <= worst + slack;
  std::string detail = "the minimum margin is in [" + Exact(d.margin_lower_bound) + ", " +
                       Exact(d.worst_margin) + "] " + ConditionUnit(id);
  if (!ok) {
    detail += "; the certificate's [" + Exact(lower) + ", " + Exact(worst) + "] does not meet it";
  }
  // The recorded worst margin is attained: the desired motion's margin at
  // its time, plus the round-off allowance.
  const double at_time =
      std::isfinite(time) ? TrajectoryConditionMargin(id, s, X, profile, time, eps) : NAN;
  if (!(std::abs(at_time + d.roundoff - worst) <= slack)) {
    ok = false;
    detail += "; at its time t = " + Exact(time) + " s the margin is " + Exact(at_time) +
              ", not the certificate's " + Exact(worst);
  }
  add("margins", ok, detail);
}

}  // namespace vic::io
