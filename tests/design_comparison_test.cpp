// Tests of io/design_comparison, comparison.json: every field written,
// read back exactly, NaN and infinity written as null and read back as
// NaN, a missing baseline absent and its ratio null, and bad files named
// with their field.

#include "vic/report/design_comparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "vic/io/input_error.h"

namespace vic::report {
namespace {

ScheduleScore Score(const std::string& name, bool certified, double scale) {
  ScheduleScore s;
  s.name = name;
  s.certified = certified;
  s.swing_rms_error_m = 0.4e-3 * scale;
  s.stance_tangential_rms_error_m = 0.7e-3 * scale;
  s.peak_contact_force_N = 17.25 * scale;
  s.max_torque_Nm = {3.5 * scale, 12.0 / 7.0 * scale, 0.1 * scale};
  s.objective_m = 0.81e-3 * scale;
  return s;
}

TEST(ComparisonJson, EveryFieldRoundTripsExactly) {
  DesignComparison c;
  c.schedules = {Score("designed", true, 1.0), Score("constant", true, 1.9),
                 Score("switched", false, 0.9)};
  c.ratio_designed_to_constant = 1.0 / 1.9;
  c.ratio_designed_to_switched = 1.0 / 0.9;
  const nlohmann::json j = ComparisonJson(c);
  // The layout a script reads.
  ASSERT_EQ(j["schedules"].size(), 3u);
  for (const char* key : {"name", "certified", "swing_rms_error_m", "stance_tangential_rms_error_m",
                          "peak_contact_force_N", "max_torque_Nm", "objective"}) {
    EXPECT_TRUE(j["schedules"][0].contains(key)) << key;
  }
  EXPECT_EQ(j["schedules"][2]["name"], "switched");
  EXPECT_EQ(j["schedules"][2]["certified"], false);
  EXPECT_EQ(j["schedules"][1]["max_torque_Nm"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["ratio_designed_to_constant"].get<double>(), 1.0 / 1.9);

  const DesignComparison back = ParseComparisonJson(j.dump(2), "comparison.json");
  ASSERT_EQ(back.schedules.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const ScheduleScore &a = c.schedules[i], &b = back.schedules[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.certified, b.certified);
    EXPECT_EQ(a.swing_rms_error_m, b.swing_rms_error_m);
    EXPECT_EQ(a.stance_tangential_rms_error_m, b.stance_tangential_rms_error_m);
    EXPECT_EQ(a.peak_contact_force_N, b.peak_contact_force_N);
    EXPECT_EQ(a.max_torque_Nm, b.max_torque_Nm);
    EXPECT_EQ(a.objective_m, b.objective_m);
  }
  EXPECT_EQ(back.ratio_designed_to_constant, c.ratio_designed_to_constant);
  EXPECT_EQ(back.ratio_designed_to_switched, c.ratio_designed_to_switched);
  EXPECT_EQ(back.Find("constant")->peak_contact_force_N, 17.25 * 1.9);
  EXPECT_EQ(back.Find("paper"), nullptr);
}

TEST(ComparisonJson, NotMeasuredIsNullAndReadsBackAsNaN) {
  DesignComparison c;
  ScheduleScore infeasible;  // every number NaN
  infeasible.name = "designed";
  ScheduleScore diverged = Score("constant", false, 1.0);
  diverged.objective_m = std::numeric_limits<double>::infinity();
  diverged.max_torque_Nm[1] = std::nan("");
  c.schedules = {infeasible, diverged};
  // No switched baseline: absent, its ratio null.
  const nlohmann::json j = ComparisonJson(c);
  EXPECT_EQ(j["schedules"].size(), 2u);
  EXPECT_TRUE(j["schedules"][0]["swing_rms_error_m"].is_null());
  EXPECT_TRUE(j["schedules"][1]["objective"].is_null()) << "infinity is not a JSON number";
  EXPECT_TRUE(j["schedules"][1]["max_torque_Nm"][1].is_null());
  EXPECT_TRUE(j["schedules"][1]["max_torque_Nm"][0].is_number());
  EXPECT_TRUE(j.contains("ratio_designed_to_switched"));
  EXPECT_TRUE(j["ratio_designed_to_switched"].is_null());
  EXPECT_TRUE(j["ratio_designed_to_constant"].is_null());
  const std::string text = j.dump();
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);

  const DesignComparison back = ParseComparisonJson(text, "c.json");
  EXPECT_TRUE(std::isnan(back.schedules[0].objective_m));
  EXPECT_TRUE(std::isnan(back.schedules[0].peak_contact_force_N));
  EXPECT_TRUE(std::isnan(back.schedules[1].objective_m));
  EXPECT_TRUE(std::isnan(back.schedules[1].max_torque_Nm[1]));
  EXPECT_EQ(back.schedules[1].max_torque_Nm[0], 3.5);
  EXPECT_TRUE(std::isnan(back.ratio_designed_to_switched));
  EXPECT_EQ(back.Find("switched"), nullptr);
}

TEST(ComparisonJson, AnUnknownNameIsRefusedWrittenOrRead) {
  DesignComparison c;
  c.schedules = {Score("variable", true, 1.0)};
  EXPECT_THROW(ComparisonJson(c), std::invalid_argument);
  c.schedules[0].name = "designed";
  nlohmann::json j = ComparisonJson(c);
  j["schedules"][0]["name"] = "paper";
  try {
    ParseComparisonJson(j.dump(), "out/comparison.json");
    FAIL() << "accepted an unknown schedule name";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), "out/comparison.json");
    EXPECT_EQ(e.field(), "schedules[0].name");
  }
}

TEST(ComparisonJson, BadFilesNameTheField) {
  DesignComparison c;
  c.schedules = {Score("designed", true, 1.0)};
  nlohmann::json j = ComparisonJson(c);
  j["schedules"][0].erase("stance_tangential_rms_error_m");
  try {
    ParseComparisonJson(j.dump(), "c.json");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.field(), "schedules[0].stance_tangential_rms_error_m");
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
  }
  j = ComparisonJson(c);
  j["schedules"][0]["max_torque_Nm"][2] = "big";
  try {
    ParseComparisonJson(j.dump(), "c.json");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.field(), "schedules[0].max_torque_Nm[2]");
  }
  EXPECT_THROW(ParseComparisonJson("{", "c.json"), io::InputError);
  // Malformed: the line and column, what was found and expected, in the
  // reader's words and not the JSON library's.
  const std::string text = ComparisonJson(c).dump(2);
  const std::size_t comma = text.find(',', text.find("\"format\""));
  try {
    ParseComparisonJson(text.substr(0, comma) + text.substr(comma + 1), "out/comparison.json");
    FAIL() << "a missing comma accepted";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), "out/comparison.json");
    EXPECT_EQ(e.field().rfind("line 3, column 3 (byte ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("unexpected string \"format_version\", expected JSON"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseComparisonJson(R"({"format": "vic-certificate"})", "c.json"), io::InputError);
}

// "engines" (engine_comparison.h): absent without rows; every field of a
// row round-trips, a run that did not complete keeps its reason and reads
// its numbers as NaN; a bad row is named at its field.
TEST(ComparisonJson, EngineRowsRoundTripAndABadRowIsNamed) {
  DesignComparison c;
  c.schedules = {Score("designed", true, 1.0)};
  EXPECT_FALSE(ComparisonJson(c).contains("engines"));
  EngineScore vic{"vic", "designed", "", true, "", 0.7e-3, 0.06e-3, 118.5, 3.17, 0.81e-3};
  EngineScore mj{"mujoco", "designed", "changing terrain", false, "diverged at t = 1 s"};
  c.engines = {vic, mj};
  const DesignComparison back = ParseComparisonJson(ComparisonJson(c).dump(), "c.json");
  ASSERT_EQ(back.engines.size(), 2u);
  const EngineScore& a = back.engines[0];
  EXPECT_EQ(a.engine, "vic");
  EXPECT_EQ(a.schedule, "designed");
  EXPECT_EQ(a.scenario, "");
  EXPECT_TRUE(a.completed);
  EXPECT_EQ(a.swing_rms_error_m, vic.swing_rms_error_m);
  EXPECT_EQ(a.stance_tangential_rms_error_m, vic.stance_tangential_rms_error_m);
  EXPECT_EQ(a.peak_contact_force_N, vic.peak_contact_force_N);
  EXPECT_EQ(a.observer_rms_error_N, vic.observer_rms_error_N);
  EXPECT_EQ(a.objective_m, vic.objective_m);
  const EngineScore& b = back.engines[1];
  EXPECT_EQ(b.scenario, "changing terrain");
  EXPECT_FALSE(b.completed);
  EXPECT_EQ(b.failure, mj.failure);
  EXPECT_TRUE(std::isnan(b.swing_rms_error_m) && std::isnan(b.objective_m));
  EXPECT_EQ(FindEngineScore(back.engines, "mujoco", "designed", "changing terrain"),
            &back.engines[1]);
  EXPECT_EQ(FindEngineScore(back.engines, "mujoco", "designed"), nullptr);
  c.engines[1].engine = "bullet";
  EXPECT_THROW(ComparisonJson(c), std::invalid_argument);
  c.engines[1].engine = "mujoco";
  for (const auto& [field, value] : {std::pair<std::string, nlohmann::json>{"engine", "bullet"},
                                     {"schedule", "paper"},
                                     {"completed", "yes"},
                                     {"observer_rms_error_N", "small"}}) {
    nlohmann::json j = ComparisonJson(c);
    j["engines"][1][field] = value;
    try {
      ParseComparisonJson(j.dump(), "c.json");
      ADD_FAILURE() << "accepted " << field << " = " << value;
    } catch (const io::InputError& e) {
      EXPECT_EQ(e.field(), "engines[1]." + field);
    }
  }
}

TEST(ComparisonJson, LivesInTheOutputFolder) {
  EXPECT_EQ(ComparisonPath("out/design"), "out/design/comparison.json");
}

}  // namespace
}  // namespace vic::report
