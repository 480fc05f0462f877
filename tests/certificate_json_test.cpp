// Tests of the export certificate (io/certificate_json.h) on records built
// here, without a design: every fact ParseCertificateJson reads comes back
// as CertificateJson wrote it (a completed and a failed validation run, the
// condition results of a real certification), the status follows
// acceptance (certified and within the limits), the condition set is the
// one the results hold, no limit and no objective are written as null, and
// a file that is not a certificate, is malformed or lacks a field is
// refused naming the file and the field. design_export_test.cpp checks the
// certificate of a whole export against the files written with it.

#include "vic/io/certificate_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "io_test_support.h"
#include "vic/certifier.h"
#include "vic/io/input_error.h"
#include "vic/io/robot_gain_table.h"
#include "vic/schedule.h"

namespace vic::io {
namespace {

using vic::testing::ExpectInputError;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A validation run, complete or failed, its metrics scaled by `scale`.
design::ScenarioRun Run(bool ok, double scale) {
  design::ScenarioRun r;
  r.ok = ok;
  r.failure = ok ? "" : "diverged at 0.125 s";
  r.samples = ok ? 200 : 62;
  r.rms_error_m = 1.25e-3 * scale;
  r.max_error_m = 4.5e-3 * scale;
  r.rms_force_error_N = 0.75 * scale;
  r.peak_contact_force_N = 17.5 * scale;
  r.max_torque_Nm = {3.25 * scale, 9.5 * scale, 6.125 * scale};
  return r;
}

// The scenario a run ran: its name, step and duration.
design::DesignScenario Scenario(const std::string& name, double dt_s, double duration_s) {
  design::DesignScenario d;
  d.scenario.name = name;
  d.scenario.integration.dt_s = dt_s;
  d.scenario.integration.duration_s = duration_s;
  return d;
}

// The paper's schedule, certified on the rederived set, with a completed
// and a failed validation run, held to a force and one torque limit.
struct Fixture {
  ImpedanceSchedule schedule = PaperSchedule();
  ExportRecord record;
  RobotGainTable table;
  nlohmann::json files = {{"schedule", {{"file", "s.yaml"}, {"sha256", std::string(64, 'a')}}}};

  Fixture() {
    record.tool = "vic test";
    record.schedule_source = "the paper's Table 1";
    record.problem = "reduced.yaml";
    record.eps = 1e-3;
    record.leg = "test leg";
    record.gait = "test gait";
    CertifierOptions o;
    o.eps = record.eps;
    record.assessment.results = CertifySchedule(schedule, ConditionSet::kRederived, o);
    record.assessment.certified = true;
    record.assessment.validation.ok = false;  // a run did not complete
    record.assessment.validation_ok = false;
    record.assessment.validation.runs = {Run(true, 1.0), Run(false, 3.0)};
    record.scenarios = {Scenario("ground", 1e-4, 0.4), Scenario("late touchdown", 2.5e-4, 0.75)};
    record.assessment.reasons = {"scenario 'late touchdown' did not complete"};
    record.limits.peak_contact_force_N = 18.0;
    record.limits.max_torque_Nm = {kInf, 14.0, kInf};
    const double rate_Hz = 8.0;
    table = TableFromCsv(GainTableCsvText(schedule, rate_Hz, false), rate_Hz, false);
    table.table_sha256 = std::string(64, 'b');
  }

  nlohmann::json Json() const { return CertificateJson(schedule, record, table, files); }
  CertificateSummary RoundTrip() const { return ParseCertificateJson(Json().dump(2), "c.json"); }
};

TEST(CertificateJson, EveryFactTheSummaryReadsRoundTrips) {
  const Fixture fx;
  ASSERT_FALSE(fx.record.assessment.results.empty());
  const CertificateSummary c = fx.RoundTrip();
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.status, "NOT CERTIFIED");
  EXPECT_EQ(c.eps, fx.record.eps);
  EXPECT_EQ(c.condition_set, "rederived");
  ASSERT_EQ(c.conditions.size(), fx.record.assessment.results.size());
  for (std::size_t i = 0; i < c.conditions.size(); ++i) {
    const ConditionResult& r = fx.record.assessment.results[i];
    EXPECT_EQ(c.conditions[i].id, ConditionName(r.id));
    EXPECT_EQ(c.conditions[i].verdict, VerdictName(r.verdict));
    EXPECT_EQ(c.conditions[i].method, MethodName(r.method));
    EXPECT_EQ(c.conditions[i].worst_margin, r.worst_margin);
    EXPECT_EQ(c.conditions[i].worst_margin_time_s, r.worst_margin_time_s);
  }
  EXPECT_EQ(c.table_sha256, fx.table.table_sha256);
  EXPECT_EQ(c.rate_Hz, fx.table.rate_Hz);
  // The paper's period of 4 s at 8 Hz.
  EXPECT_EQ(c.rows, 32);
  EXPECT_EQ(c.rows, fx.table.rows());
  ASSERT_EQ(c.validation.size(), fx.record.assessment.validation.runs.size());
  for (std::size_t i = 0; i < c.validation.size(); ++i) {
    const design::ScenarioRun& r = fx.record.assessment.validation.runs[i];
    const CertificateSummary::Run& got = c.validation[i];
    EXPECT_EQ(got.name, fx.record.scenarios[i].scenario.name);
    EXPECT_EQ(got.ok, r.ok);
    EXPECT_EQ(got.rms_error_m, r.rms_error_m);
    EXPECT_EQ(got.max_error_m, r.max_error_m);
    EXPECT_EQ(got.peak_contact_force_N, r.peak_contact_force_N);
    EXPECT_EQ(got.max_torque_Nm, r.max_torque_Nm);
  }
  EXPECT_EQ(c.files, fx.files);
  // 17 significant digits survive the text (dump) exactly.
  Fixture odd;
  odd.record.assessment.validation.runs[0].rms_error_m = 0.1 + 0.2;
  EXPECT_EQ(odd.RoundTrip().validation[0].rms_error_m, 0.1 + 0.2);
}

TEST(CertificateJson, StatusIsCertifiedOnlyWhenCertifiedAndWithinTheLimits) {
  for (bool certified : {false, true}) {
    for (bool within_limits : {false, true}) {
      Fixture fx;
      fx.record.assessment.certified = certified;
      fx.record.assessment.validation_ok = within_limits;
      const bool accepted = certified && within_limits;
      const nlohmann::json j = fx.Json();
      EXPECT_EQ(j["certified"], accepted);
      EXPECT_EQ(j["validation"]["within_limits"], within_limits);
      const CertificateSummary c = fx.RoundTrip();
      EXPECT_EQ(c.certified, accepted) << certified << within_limits;
      EXPECT_EQ(c.status, accepted ? "certified" : "NOT CERTIFIED");
    }
  }
}

TEST(CertificateJson, ConditionSetIsTheOneTheResultsHold) {
  Fixture fx;
  CertifierOptions o;
  o.eps = fx.record.eps;
  fx.record.assessment.results = CertifySchedule(fx.schedule, ConditionSet::kPaper, o);
  EXPECT_EQ(fx.RoundTrip().condition_set, "paper");
  fx.record.assessment.results = CertifySchedule(fx.schedule, ConditionSet::kBoth, o);
  EXPECT_EQ(fx.RoundTrip().condition_set, "both");
}

TEST(CertificateJson, NoLimitAndNoObjectiveAreNull) {
  Fixture fx;
  nlohmann::json j = fx.Json();
  const nlohmann::json& limits = j["validation"]["limits"];
  EXPECT_EQ(limits["peak_contact_force_N"], 18.0);
  EXPECT_TRUE(limits["max_torque_Nm"][0].is_null());
  EXPECT_EQ(limits["max_torque_Nm"][1], 14.0);
  EXPECT_TRUE(limits["max_torque_Nm"][2].is_null());
  // A run did not complete: no objective, read back as NaN.
  EXPECT_TRUE(j["validation"]["objective_m"].is_null());
  EXPECT_TRUE(std::isnan(fx.RoundTrip().validation_objective_m));
  // Complete, the objective is written; complete but not finite, null.
  fx.record.assessment.validation.ok = true;
  fx.record.assessment.validation.objective_m2 = 0.0625;  // J, m^2: sqrt(J) = 0.25 m
  EXPECT_EQ(fx.RoundTrip().validation_objective_m, 0.25);
  fx.record.assessment.validation.objective_m2 = kInf;
  EXPECT_TRUE(fx.Json()["validation"]["objective_m"].is_null());
  // A failed run says why; a completed one has no failure.
  j = fx.Json();
  EXPECT_TRUE(j["validation"]["scenarios"][0]["failure"].is_null());
  EXPECT_EQ(j["validation"]["scenarios"][1]["failure"], "diverged at 0.125 s");
}

TEST(CertificateJson, RefusesAFileThatIsNotACertificateOrIsMalformed) {
  const Fixture fx;
  nlohmann::json j = fx.Json();
  j["format"] = "vic-comparison";
  ExpectInputError([&] { ParseCertificateJson(j.dump(), "c.json"); },
                   {"c.json: format", "not a vic certificate"}, "another format");
  const std::string text = fx.Json().dump();
  ExpectInputError([&] { ParseCertificateJson(text.substr(0, text.size() / 2), "c.json"); },
                   {"c.json", "malformed JSON"}, "a truncated file");
}

// Each field the summary needs, removed: the message names the file and the
// field's path.
TEST(CertificateJson, AMissingFieldIsNamedWithItsPath) {
  const Fixture fx;
  struct Case {
    std::vector<std::string> path;  // object keys; "#0" = element 0 of an array
    std::string named;
  };
  const std::vector<Case> cases = {
      {{"certified"}, "certified"},
      {{"status"}, "status"},
      {{"checks", "eps"}, "checks.eps"},
      {{"checks", "condition_set"}, "checks.condition_set"},
      {{"conditions", "#0", "verdict"}, "conditions[].verdict"},
      {{"conditions", "#0", "worst_margin_time_s"}, "conditions[].worst_margin_time_s"},
      {{"gain_table", "sha256"}, "gain_table.sha256"},
      {{"gain_table", "rows"}, "gain_table.rows"},
      {{"validation", "objective_m"}, "validation.objective_m"},
      {{"validation", "scenarios", "#1", "max_error_m"}, "validation.scenarios[].max_error_m"},
      {{"validation", "scenarios", "#0", "max_torque_Nm"}, "validation.scenarios[].max_torque_Nm"},
      {{"files"}, "files"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = fx.Json();
    nlohmann::json* node = &j;
    for (std::size_t k = 0; k + 1 < c.path.size(); ++k) {
      const std::string& key = c.path[k];
      node = key[0] == '#' ? &(*node)[std::stoi(key.substr(1))] : &(*node)[key];
    }
    ASSERT_EQ(node->erase(c.path.back()), 1u) << c.named;
    ExpectInputError([&] { ParseCertificateJson(j.dump(), "c.json"); },
                     {"c.json: " + c.named + ": missing field"}, c.named);
  }
}

// A field of the wrong type is an InputError naming the file, the field
// and what was expected, never a nlohmann exception escaping to the caller.
TEST(CertificateJson, AWrongTypeIsAnInputErrorNamingTheFile) {
  const Fixture fx;
  struct Case {
    std::vector<std::string> path;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {{"certified"}, "certified: expected true or false, found string"},
      {{"gain_table", "rows"}, "gain_table.rows: expected a whole number, found string"},
      {{"checks", "eps"}, "checks.eps: expected a number, found string"},
      {{"status"}, "status: expected a string"}};
  for (const Case& c : cases) {
    nlohmann::json j = fx.Json();
    nlohmann::json* node = &j;
    for (const std::string& key : c.path) node = &(*node)[key];
    *node = c.path.back() == "status" ? nlohmann::json(3) : nlohmann::json("many");
    ExpectInputError([&] { ParseCertificateJson(j.dump(), "c.json"); }, {"c.json: " + c.expected},
                     c.path.back());
  }
  nlohmann::json j = fx.Json();
  j["validation"]["scenarios"][0]["max_torque_Nm"] = {1.0, 2.0};  // one torque short
  ExpectInputError([&] { ParseCertificateJson(j.dump(), "c.json"); },
                   {"c.json: validation.scenarios[].max_torque_Nm: expected 3 numbers (N m)"},
                   "two torques");
}

// What CertificateJson writes, ParseCertificateJson reads back, a run
// metric that is not finite (NaN or infinity: a diverged run's RMS, say)
// included: written as null, read as NaN.
TEST(CertificateJson, AFailedRunWithoutFiniteMetricsReadsBack) {
  Fixture fx;
  design::ScenarioRun& r = fx.record.assessment.validation.runs[1];
  r.rms_error_m = std::nan("");
  r.max_error_m = kInf;
  const CertificateSummary c = fx.RoundTrip();
  ASSERT_EQ(c.validation.size(), 2u);
  EXPECT_FALSE(c.validation[1].ok);
  EXPECT_FALSE(std::isfinite(c.validation[1].rms_error_m));
  EXPECT_FALSE(std::isfinite(c.validation[1].max_error_m));
  EXPECT_TRUE(fx.Json()["validation"]["scenarios"][1]["rms_error_m"].is_null());
}

}  // namespace
}  // namespace vic::io
