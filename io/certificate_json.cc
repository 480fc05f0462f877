#include "vic/io/certificate_json.h"

#include <algorithm>
#include <cmath>

#include "vic/check.h"
#include "vic/io/input_error.h"
#include "vic/io/json_input.h"
#include "vic/io/json_number.h"
#include "vic/io/sha256.h"
#include "vic/io/verify_json.h"
#include "vic/stability_conditions.h"

namespace vic::io {
namespace {

// One validation run, with the scenario it ran (its name, step and
// duration).
nlohmann::json RunJson(const design::ScenarioRun& r, const sim::Scenario& s) {
  return {{"name", s.name},
          {"ok", r.ok},
          {"failure", r.ok ? nlohmann::json(nullptr) : nlohmann::json(r.failure)},
          {"dt_s", s.integration.dt_s},
          {"duration_s", s.integration.duration_s},
          {"samples", r.samples},
          {"rms_error_m", FiniteOrNull(r.rms_error_m)},
          {"max_error_m", FiniteOrNull(r.max_error_m)},
          {"rms_force_error_N", FiniteOrNull(r.rms_force_error_N)},
          {"peak_contact_force_N", FiniteOrNull(r.peak_contact_force_N)},
          {"max_torque_Nm",
           {FiniteOrNull(r.max_torque_Nm[0]), FiniteOrNull(r.max_torque_Nm[1]),
            FiniteOrNull(r.max_torque_Nm[2])}}};
}

}  // namespace

nlohmann::json CertificateFileEntry(const std::string& file_name, const std::string& bytes) {
  return {{"file", file_name.empty() ? nlohmann::json(nullptr) : nlohmann::json(file_name)},
          {"sha256", Sha256Hex(bytes)}};
}

nlohmann::json CertificateJson(const ImpedanceSchedule& s, const ExportRecord& record,
                               const RobotGainTable& table, const nlohmann::json& files) {
  const design::Assessment& a = record.assessment;
  VerifyInputs in;
  in.schedule_source = record.schedule_source;
  in.schedule = s;
  // The set the results hold (the record does not carry the problem's).
  bool c4 = false, c4p = false;
  for (const ConditionResult& r : a.results) {
    c4 = c4 || r.id == ConditionId::kC4;
    c4p = c4p || r.id == ConditionId::kC4p;
  }
  in.condition_set = ConditionSetName(c4 && c4p ? ConditionSet::kBoth
                                      : c4p     ? ConditionSet::kPaper
                                                : ConditionSet::kRederived);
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
  j["format_version"] = kCertificateFormatVersion;
  j["status"] = a.accepted() ? "certified" : "NOT CERTIFIED";
  j["certified"] = a.accepted();
  j["tool"] = record.tool;
  j["problem"] = record.problem;
  j["schedule"] = v["schedule"];
  nlohmann::json checks = v["checks"];
  checks["method"] =
      "A1, C1-C4: certified for all t by sampling with Weyl's bound between samples and adaptive "
      "splitting (docs/theory.md section 9), and where that is inconclusive by the exact "
      "decision in rational arithmetic; Assumption 3 and Theorem 1: certified for all t over the "
      "tube (interval enclosures of the leg's inertia, method interval-tube), or sampled along "
      "the desired gait in the fast mode (method sampled): each condition's \"method\" says "
      "which. `vic verify --certificate` re-checks the files and each verdict";
  j["checks"] = checks;
  // The tube of Assumption 3 and Theorem 1, against the validation runs: the
  // certificate holds for the simulated motions only if it covers them.
  // The acceptance compared them (design::Assessment); the radius and
  // velocity are those the conditions were certified over.
  double tube_m = 0.0, tube_mps = 0.0;
  bool tube = false;
  for (const ConditionResult& r : a.results) {
    if (r.method != CheckMethod::kIntervalTube) continue;
    tube = true;
    tube_m = r.tube_radius_m;
    tube_mps = r.tube_velocity_mps;
  }
  j["tube"] = {{"radius_m", tube ? nlohmann::json(tube_m) : nlohmann::json(nullptr)},
               {"velocity_mps", tube ? nlohmann::json(tube_mps) : nlohmann::json(nullptr)},
               {"largest_tracking_error_m", FiniteOrNull(a.largest_tracking_error_m)},
               {"covers_validation", tube && a.tube_covers_validation}};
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
  if (!record.leg_provenance.is_null()) j["leg_provenance"] = record.leg_provenance;
  VIC_DEMAND(a.validation.runs.size() <= record.scenarios.size(),
             "a validation run of no scenario of the record");
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < a.validation.runs.size(); ++i)
    runs.push_back(RunJson(a.validation.runs[i], record.scenarios[i].scenario));
  j["validation"] = {
      {"objective_m", a.validation.ok && std::isfinite(a.validation.objective_m())
                          ? nlohmann::json(a.validation.objective_m())
                          : nlohmann::json(nullptr)},
      {"objective",
       "sqrt(sum_s w_s mean_k |e(t_k)|^2 (+ weighted force-error and effort terms)), "
       "m, at the scenarios' control ticks"},
      {"within_limits", a.validation_ok},
      {"limits",
       {{"peak_contact_force_N", FiniteOrNull(record.limits.peak_contact_force_N)},
        {"max_torque_Nm",
         {FiniteOrNull(record.limits.max_torque_Nm[0]),
          FiniteOrNull(record.limits.max_torque_Nm[1]),
          FiniteOrNull(record.limits.max_torque_Nm[2])}}}},
      {"scenarios", runs}};
  j["design"] = record.design;
  return j;
}

CertificateSummary ParseCertificateJson(const std::string& text, const std::string& file) {
  const JsonInput in(text, file);
  const nlohmann::json& j = in.root();
  CertificateSummary c;
  if (in.Get(j, "format", "") != "vic-certificate")
    throw InputError(file, "format", "not a vic certificate");
  const long version = in.Integer(j, "format_version", "");
  if (version != kCertificateFormatVersion)
    throw InputError(file, "format_version",
                     "version " + std::to_string(version) + ", this tool reads version " +
                         std::to_string(kCertificateFormatVersion));
  c.certified = in.Bool(j, "certified", "");
  c.status = in.String(j, "status", "");
  const nlohmann::json& checks = in.Get(j, "checks", "");
  c.eps = in.Number(checks, "eps", "checks.");
  c.condition_set = in.String(checks, "condition_set", "checks.");
  for (const nlohmann::json& r : in.Array(j, "conditions", "")) {
    const std::string at = "conditions[].";
    c.conditions.push_back({in.String(r, "id", at), in.String(r, "verdict", at),
                            in.String(r, "method", at), in.NumberOrNull(r, "worst_margin", at),
                            in.NumberOrNull(r, "worst_margin_time_s", at)});
  }
  const nlohmann::json& table = in.Get(j, "gain_table", "");
  c.table_sha256 = in.String(table, "sha256", "gain_table.");
  c.rate_Hz = in.Number(table, "rate_Hz", "gain_table.");
  c.rows = static_cast<int>(in.Integer(table, "rows", "gain_table."));
  const nlohmann::json& validation = in.Get(j, "validation", "");
  c.validation_objective_m = in.NumberOrNull(validation, "objective_m", "validation.");
  for (const nlohmann::json& r : in.Array(validation, "scenarios", "validation.")) {
    const std::string at = "validation.scenarios[].";
    CertificateSummary::Run run;
    run.name = in.String(r, "name", at);
    run.ok = in.Bool(r, "ok", at);
    // A diverged run's metrics may not be finite: written as null.
    run.rms_error_m = in.NumberOrNull(r, "rms_error_m", at);
    run.max_error_m = in.NumberOrNull(r, "max_error_m", at);
    run.peak_contact_force_N = in.NumberOrNull(r, "peak_contact_force_N", at);
    const nlohmann::json& tau = in.Get(r, "max_torque_Nm", at);
    if (!tau.is_array() || tau.size() != 3)
      throw InputError(file, at + "max_torque_Nm", "expected 3 numbers (N m)");
    for (int i = 0; i < 3; ++i) {
      if (tau[i].is_null()) {
        run.max_torque_Nm[i] = std::nan("");
      } else if (tau[i].is_number()) {
        run.max_torque_Nm[i] = tau[i].get<double>();
      } else {
        throw InputError(file, at + "max_torque_Nm", "expected 3 numbers (N m)");
      }
    }
    c.validation.push_back(run);
  }
  c.files = in.Get(j, "files", "");
  return c;
}

}  // namespace vic::io
