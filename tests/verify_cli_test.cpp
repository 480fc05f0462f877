// Tests of the `vic verify` command as a user runs it: the exit codes (0
// certified, 1 violated, 3 inconclusive, 2 bad input), the JSON object, the
// paper's Table 1 verdicts both ways, and that bad input leaves no output file.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "test_support.h"

namespace {

const std::string kData = std::string(VIC_SOURCE_DIR) + "/data/";

using RunResult = vic::testing::CommandResult;

// Runs `vic verify ARGS`, capturing stdout and stderr (stderr via a file).
RunResult Verify(const std::string& args) { return vic::testing::RunVic("verify " + args); }

class VerifyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vic_verify_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path dir_;
};

// H inside lambda(M_e) of the paper's leg along its gait (0.13 .. 0.64 kg),
// stiff enough for C2-C4: every condition holds.
const char* const kGoodSchedule = R"(
period_s: 1
alpha: 2
H: {constant: [0.35, 0.35, 0.35], sin: [[0.01, 0.01, 0.01]]}
D: {constant: [40, 40, 40], cos: [[2, 2, 2]]}
K: {constant: [400, 400, 400], sin: [[20, 20, 20]]}
)";

const nlohmann::json* FindCondition(const nlohmann::json& j, const std::string& id) {
  for (const auto& c : j["conditions"]) {
    if (c["id"] == id) return &c;
  }
  return nullptr;
}

TEST_F(VerifyCli, DefaultChecksThePaperAndFindsAssumption3Violated) {
  const RunResult r = Verify("");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("paper's Table 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("A3.lower  sampled-violated"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("C4        certified"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("overall: violated (exit code 1)"), std::string::npos) << r.out;
}

TEST_F(VerifyCli, JsonHasOneObjectPerConditionAndTheOverallVerdict) {
  const RunResult r = Verify(kData + "paper_schedule.yaml --json --conditions both");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["overall"], "violated");
  EXPECT_EQ(j["exit_code"], 1);
  std::vector<std::string> ids;
  for (const auto& c : j["conditions"]) ids.push_back(c["id"]);
  EXPECT_EQ(ids, (std::vector<std::string>{"A1.H", "A1.D", "A1.K", "C1", "C2", "C3", "C4", "C4p",
                                           "A3.lower", "A3.upper", "T1"}));
  for (const auto& c : j["conditions"]) {
    for (const char* key : {"verdict", "method", "worst_margin", "worst_margin_time_s",
                            "witness_time_s", "violated_intervals", "samples"}) {
      EXPECT_TRUE(c.contains(key)) << c["id"] << " lacks " << key;
    }
  }
  const nlohmann::json* c4p = FindCondition(j, "C4p");
  ASSERT_NE(c4p, nullptr);
  EXPECT_EQ((*c4p)["verdict"], "violated");
  ASSERT_EQ((*c4p)["violated_intervals"].size(), 1u);
  EXPECT_NEAR((*c4p)["violated_intervals"][0][0].get<double>(), 0.98, 0.01);
  EXPECT_NEAR((*c4p)["violated_intervals"][0][1].get<double>(), 2.98, 0.01);
  EXPECT_EQ((*FindCondition(j, "C4"))["verdict"], "certified");
  EXPECT_TRUE((*FindCondition(j, "C4"))["witness_time_s"].is_null());
  EXPECT_EQ((*FindCondition(j, "A3.lower"))["method"], "sampled");
  EXPECT_EQ((*FindCondition(j, "A3.lower"))["samples"], 4001);
  bool note = false;
  for (const auto& n : j["notes"])
    note = note || n.get<std::string>().find("total time derivative") != std::string::npos;
  EXPECT_TRUE(note) << j["notes"];
}

TEST_F(VerifyCli, GainTableGivesThePaperVerdicts) {
  const RunResult r = Verify("--table " + kData + "paper_gain_table.csv --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["table"]["harmonics"], 1);
  EXPECT_EQ(j["table"]["tolerance_met"], true);
  EXPECT_EQ((*FindCondition(j, "C2"))["verdict"], "certified");
  EXPECT_EQ((*FindCondition(j, "A3.lower"))["verdict"], "sampled-violated");
}

TEST_F(VerifyCli, ExitCodeZeroWhenEverythingHolds) {
  const RunResult r = Verify(Write("good.yaml", kGoodSchedule));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("overall: certified"), std::string::npos) << r.out;
}

TEST_F(VerifyCli, ExitCodeThreeWhenAConditionSitsOnZero) {
  // D = alpha H exactly and H constant: C3 = D - alpha H - Hdot/2 is 0, within
  // round-off of the boundary: neither certified nor violated.
  const RunResult r = Verify(Write("edge.yaml", R"(
period_s: 1
alpha: 2
H: {constant: [0.3, 0.3, 0.3]}
D: {constant: [0.6, 0.6, 0.6]}
K: {constant: [400, 400, 400]}
)"));
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("C3        inconclusive"), std::string::npos) << r.out;
}

TEST_F(VerifyCli, BadInputIsExitCodeTwoWithTheField) {
  struct Case {
    std::string args, message;
  };
  const std::string bad = Write("bad.yaml", "period_s: 1\nalpha: 2\nH: {constant: [1, 1]}\n");
  const Case cases[] = {
      {"/nonexistent/s.yaml", "/nonexistent/s.yaml: no such file"},
      {bad, "H.constant: expected a list of 3 numbers"},
      {"--alpha 2", "--alpha: applies to a gain table only"},
      {"--eps -1", "--eps"},
      {"--X 0", "--X"},
      {"--conditions papper", "papper"},
      {kData + "paper_schedule.yaml --table " + kData + "paper_gain_table.csv", "not both"},
  };
  for (const Case& c : cases) {
    const RunResult r = Verify(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
}

TEST_F(VerifyCli, PlotIsWrittenAndNeverOverwrittenUnlessForced) {
  const std::string png = (dir_ / "margins.png").string();
  RunResult r = Verify("--plot " + png);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  std::ifstream in(png, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  // Existing file, no --force: bad input, before any work, file untouched.
  const std::string marker = Write("keep.png", "not a png");
  r = Verify("--plot " + marker);
  EXPECT_EQ(r.exit_code, 2);
  std::ifstream k(marker);
  std::string text;
  std::getline(k, text);
  EXPECT_EQ(text, "not a png");
  r = Verify("--plot " + png + " --force");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_GT(std::filesystem::file_size(png), 0u);
}

}  // namespace
