// Tests of cli/design_records, where an assessment becomes the
// certificate's record, and of the certificate it writes: every field of
// every validation run comes through, each run named after the problem's
// scenario with its step and duration, and the record carries the
// problem's limits, eps, leg and gait.

#include "design_records.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "vic/format_number.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/robot_gain_table.h"

namespace vic::cli {
namespace {

// The certificate of the paper's schedule with `record` (8 Hz table).
nlohmann::json Certificate(const io::ExportRecord& record) {
  const ImpedanceSchedule s = PaperSchedule();
  const io::RobotGainTable table =
      io::TableFromCsv(io::GainTableCsvText(s, 8.0, false), 8.0, false);
  return io::CertificateJson(s, record, table, nlohmann::json::object());
}

TEST(DesignRecords, EveryFieldOfEveryValidationRunReachesTheCertificate) {
  const design::DesignProblem problem = io::DefaultDesignProblem();
  ASSERT_GE(problem.scenarios.size(), 2u);
  design::Assessment a;
  for (std::size_t i = 0; i < problem.scenarios.size(); ++i) {
    const double k = static_cast<double>(i + 1);
    design::ScenarioRun run;
    run.ok = i != 1;
    run.failure = run.ok ? "" : "diverged at t = 0.25 s";
    run.samples = 100 * static_cast<int>(i + 1);
    run.rms_error_m = 1e-4 * k;
    run.max_error_m = 3e-4 * k;
    run.rms_force_error_N = 0.5 * k;
    run.peak_contact_force_N = 10.0 * k;
    run.max_torque_Nm = {1.0 * k, 2.0 * k, 3.0 * k};
    a.validation.runs.push_back(run);
  }
  a.results.resize(3);
  a.results[1].id = ConditionId::kC2;
  a.validation.ok = false;
  a.certified = true;
  a.validation_ok = false;
  a.reasons = {"validation run 2 failed"};
  a.notes = {"a note"};
  a.traces.resize(2);  // for plots, not the certificate

  const io::ExportRecord record = ExportRecordOf(problem, a, "vic test", "s.yaml", "p.yaml");
  EXPECT_EQ(record.tool, "vic test");
  EXPECT_EQ(record.schedule_source, "s.yaml");
  EXPECT_EQ(record.problem, "p.yaml");
  EXPECT_TRUE(record.assessment.traces.empty());
  EXPECT_EQ(record.scenarios.size(), problem.scenarios.size());
  EXPECT_EQ(record.limits.peak_contact_force_N, problem.limits.peak_contact_force_N);
  EXPECT_EQ(record.limits.max_torque_Nm, problem.limits.max_torque_Nm);
  EXPECT_EQ(record.eps, problem.eps);
  EXPECT_EQ(record.leg, "'" + problem.leg.name + "'");
  EXPECT_NE(record.gait.find("period " + FormatNumber(problem.gait.period_s, "%g") + " s"),
            std::string::npos)
      << record.gait;
  EXPECT_TRUE(record.design.is_null());

  const nlohmann::json j = Certificate(record);
  const nlohmann::json& runs = j["validation"]["scenarios"];
  ASSERT_EQ(runs.size(), problem.scenarios.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const design::ScenarioRun& in = a.validation.runs[i];
    const nlohmann::json& out = runs[i];
    const sim::Scenario& s = problem.scenarios[i].scenario;
    EXPECT_EQ(out["name"], s.name);
    EXPECT_EQ(out["dt_s"], s.integration.dt_s);
    EXPECT_EQ(out["duration_s"], s.integration.duration_s);
    EXPECT_EQ(out["ok"], in.ok);
    if (in.ok) {
      EXPECT_TRUE(out["failure"].is_null());
    } else {
      EXPECT_EQ(out["failure"], in.failure);
    }
    EXPECT_EQ(out["samples"], in.samples);
    EXPECT_EQ(out["rms_error_m"], in.rms_error_m);
    EXPECT_EQ(out["max_error_m"], in.max_error_m);
    EXPECT_EQ(out["rms_force_error_N"], in.rms_force_error_N);
    EXPECT_EQ(out["peak_contact_force_N"], in.peak_contact_force_N);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(out["max_torque_Nm"][k], in.max_torque_Nm[k]);
  }
  ASSERT_EQ(j["conditions"].size(), 3u);
  EXPECT_EQ(j["conditions"][1]["id"], "C2");
  EXPECT_EQ(j["status"], "NOT CERTIFIED");  // certified, but not within the limits
  EXPECT_FALSE(j["validation"]["within_limits"].get<bool>());
  EXPECT_TRUE(j["validation"]["objective_m"].is_null());  // a run did not complete
  EXPECT_EQ(j["reasons"], nlohmann::json(a.reasons));
  EXPECT_EQ(j["notes"], nlohmann::json(a.notes));
}

TEST(DesignRecords, ACompletedValidationCarriesItsObjective) {
  const design::DesignProblem problem = io::DefaultDesignProblem();
  design::Assessment a;
  a.validation.runs.resize(problem.scenarios.size());
  for (design::ScenarioRun& r : a.validation.runs) r.ok = true;
  a.validation.ok = true;
  a.validation.objective_m2 = 4e-6;
  a.certified = true;
  a.validation_ok = true;
  const nlohmann::json j = Certificate(ExportRecordOf(problem, a, "vic test", "s", "p"));
  EXPECT_DOUBLE_EQ(j["validation"]["objective_m"].get<double>(), 2e-3);
  EXPECT_TRUE(j["validation"]["within_limits"].get<bool>());
  EXPECT_EQ(j["status"], "certified");
}

}  // namespace
}  // namespace vic::cli
