#include "vic/io/verify_json.h"

#include <algorithm>
#include <cmath>

#include "vic/io/exit_codes.h"
#include "vic/io/json_number.h"

namespace vic::io {
namespace {

nlohmann::json Nullable(double v, bool present) {
  return present ? FiniteOrNull(v) : nlohmann::json(nullptr);
}

nlohmann::json MatrixJson(const Matrix3d& A) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) out.push_back({A(r, 0), A(r, 1), A(r, 2)});
  return out;
}

nlohmann::json IntervalsJson(const std::vector<TimeInterval>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const TimeInterval& i : v) out.push_back({i.begin_s, i.end_s});
  return out;
}

}  // namespace

int VerifyExitCode(Verdict overall) {
  switch (overall) {
    case Verdict::kCertified:
    case Verdict::kSampledOk:
      return kExitOk;
    case Verdict::kViolated:
    case Verdict::kSampledViolated:
      return kExitViolated;
    case Verdict::kInconclusive:
      return kExitInconclusive;
  }
  return kExitInconclusive;
}

Verdict ReportedOverall(const VerifyInputs& in, const std::vector<ConditionResult>& results) {
  return in.table ? in.table->verdict : OverallVerdict(results);
}

nlohmann::json VerifyReportJson(const VerifyInputs& in,
                                const std::vector<ConditionResult>& results) {
  nlohmann::json j;
  const ImpedanceSchedule& s = in.schedule;
  j["schedule"] = {
      {"source", in.schedule_source},
      {"omega_rad_per_s", s.omega_rad_per_s},
      {"period_s", s.period_s()},
      {"harmonics", std::max(s.H.harmonics(), std::max(s.D.harmonics(), s.K.harmonics()))},
      {"alpha", s.alpha}};
  if (in.table) {
    const TableSummary& t = *in.table;
    nlohmann::json residual;
    const char* names[3] = {"H", "D", "K"};
    for (int i = 0; i < 3; ++i) {
      residual[names[i]] = {
          {"rms", t.residual[i].rms}, {"max", t.residual[i].max}, {"scale", t.residual[i].scale}};
    }
    j["table"] = {{"file", t.file},
                  {"rows", t.rows_read},
                  {"closing_row_dropped", t.closing_row_dropped},
                  {"period_s", t.period_s},
                  {"period_from_header", t.period_from_header},
                  {"alpha_from_header", t.alpha_from_header},
                  {"harmonics", t.harmonics},
                  {"harmonic_cap", t.harmonic_cap},
                  {"relative_tolerance", t.relative_tolerance},
                  {"tolerance_met", t.tolerance_met},
                  {"residual", residual},
                  {"largest_gap_s", t.largest_gap_s},
                  {"covers_period", t.covers_period},
                  {"verdict", VerdictName(t.verdict)},
                  {"reasons", t.reasons}};
    nlohmann::json rows = nlohmann::json::array();
    for (const GainTableRowsCheck& c : t.rows) {
      rows.push_back({{"id", ConditionName(c.id)},
                      {"rows", c.rows},
                      {"failing_rows", c.failing_rows},
                      {"worst_margin", c.worst_margin},
                      {"worst_margin_time_s", c.worst_margin_time_s}});
    }
    j["table"]["row_checks"] = rows;
  }
  nlohmann::json checks = {{"condition_set", in.condition_set}, {"eps", in.eps}};
  checks["leg"] = in.leg.empty() ? nlohmann::json(nullptr) : nlohmann::json(in.leg);
  checks["gait"] = in.gait.empty() ? nlohmann::json(nullptr) : nlohmann::json(in.gait);
  if (in.observer_gain_X) {
    nlohmann::json X = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) {
      X.push_back(
          {(*in.observer_gain_X)(r, 0), (*in.observer_gain_X)(r, 1), (*in.observer_gain_X)(r, 2)});
    }
    checks["observer_gain_X_s_per_kg"] = X;
  } else {
    checks["observer_gain_X_s_per_kg"] = nullptr;
  }
  j["checks"] = checks;
  nlohmann::json conditions = nlohmann::json::array();
  for (const ConditionResult& r : results) {
    const bool weyl = r.method == CheckMethod::kWeylAdaptive;
    const bool exact = r.method == CheckMethod::kExact;
    const bool sampled = r.method == CheckMethod::kSampled;
    const bool tube = r.method == CheckMethod::kIntervalTube;
    conditions.push_back({
        {"id", ConditionName(r.id)},
        {"formula", ConditionFormula(r.id)},
        {"unit", ConditionUnit(r.id)},
        {"verdict", VerdictName(r.verdict)},
        {"method", MethodName(r.method)},
        {"samples", r.samples},
        {"eps", r.eps},
        {"horizon_s", r.horizon_s},
        {"all_t", r.covers_period},
        {"worst_margin", Nullable(r.worst_margin, !sampled)},
        {"worst_margin_time_s", Nullable(r.worst_margin_time_s, !sampled)},
        {"margin_lower_bound", Nullable(r.margin_lower_bound, !sampled)},
        {"margin_tolerance", Nullable(r.margin_tolerance, !sampled)},
        {"enclosure_converged",
         sampled ? nlohmann::json(nullptr) : nlohmann::json(r.enclosure_converged)},
        {"enclosure_evaluations", r.enclosure_evaluations},
        {"lowest_sample_margin", Nullable(r.lowest_sample_margin, sampled)},
        {"lowest_sample_time_s", Nullable(r.lowest_sample_time_s, sampled)},
        {"tube_radius_m", Nullable(r.tube_radius_m, tube)},
        {"tube_velocity_mps", Nullable(r.tube_velocity_mps, tube)},
        {"observer_gain_X_s_per_kg",
         r.id == ConditionId::kT1 ? MatrixJson(r.observer_gain_X) : nlohmann::json(nullptr)},
        {"touches_eps", exact ? nlohmann::json(r.touches_eps) : nlohmann::json(nullptr)},
        {"polynomial_degree",
         exact ? nlohmann::json(r.polynomial_degree) : nlohmann::json(nullptr)},
        {"exact_decisions", exact ? nlohmann::json(r.exact_decisions) : nlohmann::json(nullptr)},
        {"fast_path_samples", r.fast_path_samples},
        {"method_note", r.method_note},
        {"witness_time_s", Nullable(r.witness_time_s, r.has_witness)},
        {"witness_margin", Nullable(r.witness_margin, r.has_witness)},
        {"violated_intervals", IntervalsJson(r.violated_intervals)},
        {"unresolved_intervals", IntervalsJson(r.unresolved_intervals)},
        {"derivative_bound", Nullable(r.derivative_bound, weyl)},
        {"termwise_derivative_bound", Nullable(r.termwise_derivative_bound, weyl)},
        {"max_depth_reached", r.max_depth_reached},
    });
  }
  j["conditions"] = conditions;
  j["notes"] = in.notes;
  const Verdict overall = ReportedOverall(in, results);
  j["overall"] = VerdictName(overall);
  j["exit_code"] = VerifyExitCode(overall);
  return j;
}

}  // namespace vic::io
