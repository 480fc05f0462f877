#include "vic/io/certificate_json.h"

#include <cmath>

#include "vic/io/input_error.h"
#include "vic/io/json_input.h"
#include "vic/io/verify_report.h"

namespace vic::io {
namespace {

nlohmann::json RunJson(const ValidationRun& r) {
  return {{"name", r.scenario},
          {"ok", r.ok},
          {"failure", r.ok ? nlohmann::json(nullptr) : nlohmann::json(r.failure)},
          {"dt_s", r.dt_s},
          {"duration_s", r.duration_s},
          {"samples", r.samples},
          {"rms_error_m", r.rms_error_m},
          {"max_error_m", r.max_error_m},
          {"rms_force_error_N", r.rms_force_error_N},
          {"peak_contact_force_N", r.peak_contact_force_N},
          {"max_torque_Nm", {r.max_torque_Nm[0], r.max_torque_Nm[1], r.max_torque_Nm[2]}}};
}

nlohmann::json LimitJson(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json CertificateJson(const ImpedanceSchedule& s, const ExportRecord& record,
                               const RobotGainTable& table, const nlohmann::json& files) {
  const ScheduleVerdicts& a = record.verdicts;
  VerifyInputs in;
  in.schedule_source = record.schedule_source;
  in.schedule = s;
  // The set the results hold (the record does not carry the problem's).
  bool c4 = false, c4p = false;
  for (const ConditionResult& r : a.results) {
    c4 = c4 || r.id == ConditionId::kC4;
    c4p = c4p || r.id == ConditionId::kC4p;
  }
  in.condition_set = c4 && c4p ? "both" : c4p ? "paper" : "rederived";
  in.eps = record.eps;
  in.leg = record.leg;
  in.gait = record.gait;
  for (const ConditionResult& r : a.results) {
    if (r.id == ConditionId::kT1)
      in.notes.push_back("Theorem 1 checked for the scenarios' observer gain");
  }
  const nlohmann::json v = VerifyReportJson(in, a.results);
  nlohmann::json j;
  j["format"] = "vic-certificate";
  j["format_version"] = 1;
  j["status"] = a.accepted() ? "certified" : "NOT CERTIFIED";
  j["certified"] = a.accepted();
  j["tool"] = record.tool;
  j["problem"] = record.problem;
  j["schedule"] = v["schedule"];
  nlohmann::json checks = v["checks"];
  checks["method"] =
      "A1, C1-C4: certified for all t by sampling with Weyl's bound between samples and adaptive "
      "splitting (docs/theory.md section 9), and where that is inconclusive by the exact "
      "decision in rational arithmetic (each condition's \"method\"); Assumption 3 and Theorem 1: "
      "sampled along the desired gait. `vic verify --certificate` re-checks the files and each "
      "verdict";
  j["checks"] = checks;
  j["conditions"] = v["conditions"];
  j["certifier_verdict"] = v["overall"];
  j["reasons"] = a.reasons;
  j["notes"] = a.notes;
  j["gain_table"] = {{"sha256", table.table_sha256},
                     {"rate_Hz", table.rate_Hz},
                     {"rows", table.rows()},
                     {"period_s", table.period_s},
                     {"alpha_per_s", table.alpha_per_s},
                     {"entries", table.full ? "full" : "diagonal"},
                     {"significant_digits", kGainTableDigits}};
  j["files"] = files;
  nlohmann::json runs = nlohmann::json::array();
  for (const ValidationRun& r : a.runs) runs.push_back(RunJson(r));
  j["validation"] = {
      {"objective_m", a.validation_complete && std::isfinite(a.validation_objective_m)
                          ? nlohmann::json(a.validation_objective_m)
                          : nlohmann::json(nullptr)},
      {"objective",
       "sqrt(sum_s w_s mean_k |e(t_k)|^2 (+ weighted force-error and effort terms)), "
       "m, at the scenarios' control ticks"},
      {"within_limits", a.within_limits},
      {"limits",
       {{"peak_contact_force_N", LimitJson(record.limits.peak_contact_force_N)},
        {"max_torque_Nm",
         {LimitJson(record.limits.max_torque_Nm[0]), LimitJson(record.limits.max_torque_Nm[1]),
          LimitJson(record.limits.max_torque_Nm[2])}}}},
      {"scenarios", runs}};
  j["design"] = record.design;
  return j;
}

CertificateSummary ParseCertificateJson(const std::string& text, const std::string& file) {
  const JsonInput in(text, file);
  const nlohmann::json& j = in.root();
  CertificateSummary c;
  try {
    if (in.Get(j, "format", "") != "vic-certificate")
      throw InputError(file, "format", "not a vic certificate");
    c.certified = in.Get(j, "certified", "").get<bool>();
    c.status = in.Get(j, "status", "").get<std::string>();
    const nlohmann::json& checks = in.Get(j, "checks", "");
    c.eps = in.Get(checks, "eps", "checks.").get<double>();
    c.condition_set = in.Get(checks, "condition_set", "checks.").get<std::string>();
    for (const nlohmann::json& r : in.Get(j, "conditions", "")) {
      c.conditions.push_back({in.Get(r, "id", "conditions[].").get<std::string>(),
                              in.Get(r, "verdict", "conditions[].").get<std::string>(),
                              in.Get(r, "method", "conditions[].").get<std::string>(),
                              in.Get(r, "worst_margin", "conditions[].").get<double>(),
                              in.Get(r, "worst_margin_time_s", "conditions[].").get<double>()});
    }
    const nlohmann::json& table = in.Get(j, "gain_table", "");
    c.table_sha256 = in.Get(table, "sha256", "gain_table.").get<std::string>();
    c.rate_Hz = in.Get(table, "rate_Hz", "gain_table.").get<double>();
    c.rows = in.Get(table, "rows", "gain_table.").get<int>();
    const nlohmann::json& validation = in.Get(j, "validation", "");
    const nlohmann::json& objective = in.Get(validation, "objective_m", "validation.");
    c.validation_objective_m = objective.is_null() ? std::nan("") : objective.get<double>();
    for (const nlohmann::json& r : in.Get(validation, "scenarios", "validation.")) {
      CertificateSummary::Run run;
      run.name = in.Get(r, "name", "validation.scenarios[].").get<std::string>();
      run.ok = in.Get(r, "ok", "validation.scenarios[].").get<bool>();
      run.rms_error_m = in.Get(r, "rms_error_m", "validation.scenarios[].").get<double>();
      run.max_error_m = in.Get(r, "max_error_m", "validation.scenarios[].").get<double>();
      run.peak_contact_force_N =
          in.Get(r, "peak_contact_force_N", "validation.scenarios[].").get<double>();
      const nlohmann::json& tau = in.Get(r, "max_torque_Nm", "validation.scenarios[].");
      for (int i = 0; i < 3; ++i) run.max_torque_Nm[i] = tau.at(i).get<double>();
      c.validation.push_back(run);
    }
    c.files = in.Get(j, "files", "");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "", std::string("unexpected certificate content: ") + e.what());
  }
  return c;
}

}  // namespace vic::io
