// Tests of the `vic verify` command as a user runs it: the exit codes (0
// certified, 1 violated, 3 inconclusive, 2 bad input), the JSON object, the
// paper's Table 1 verdicts both ways, and that bad input leaves no output file.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "reduced_design_problem.h"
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
  EXPECT_NE(r.out.find("A3.lower  violated"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("C4        certified"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("overall: violated (exit code 1)"), std::string::npos) << r.out;
}

// Every condition is decided for all t unless the fast mode is asked for:
// no report says "sampled" without --sampled, and every one that does
// names the mode.
TEST_F(VerifyCli, NothingIsSampledUnlessTheFastModeIsAskedFor) {
  for (const std::string& args : {std::string(""), Write("good.yaml", kGoodSchedule)}) {
    const RunResult r = Verify(args);
    EXPECT_EQ(r.out.find("sampled"), std::string::npos) << r.out;
    const RunResult j = Verify(args + " --json");
    const nlohmann::json report = nlohmann::json::parse(j.out);  // outlives the loop
    for (const auto& c : report["conditions"]) {
      EXPECT_NE(c["method"], "sampled") << c["id"];
      const std::string v = c["verdict"];
      EXPECT_TRUE(v == "certified" || v == "violated" || v == "inconclusive") << c["id"] << v;
    }
    const RunResult fast = Verify(args + " --sampled");
    EXPECT_NE(fast.out.find("sampled: "), std::string::npos) << fast.out;
    EXPECT_NE(fast.out.find("nothing is proven between samples"), std::string::npos) << fast.out;
  }
  const RunResult tube = Verify("--sampled --tube 0.001");
  EXPECT_EQ(tube.exit_code, 2);
  EXPECT_NE(tube.err.find("--tube"), std::string::npos) << tube.err;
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
  EXPECT_EQ((*FindCondition(j, "A3.lower"))["method"], "interval-tube");
  EXPECT_EQ((*FindCondition(j, "A3.lower"))["tube_radius_m"], 0.0);
  const nlohmann::json fast =
      nlohmann::json::parse(Verify(kData + "paper_schedule.yaml --json --sampled").out);
  EXPECT_EQ((*FindCondition(fast, "A3.lower"))["method"], "sampled");
  EXPECT_EQ((*FindCondition(fast, "A3.lower"))["samples"], 4001);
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
  EXPECT_EQ((*FindCondition(j, "A3.lower"))["verdict"], "violated");
}

TEST_F(VerifyCli, ExitCodeZeroWhenEverythingHolds) {
  const RunResult r = Verify(Write("good.yaml", kGoodSchedule));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("overall: certified"), std::string::npos) << r.out;
}

TEST_F(VerifyCli, AConditionSittingOnZeroIsDecidedExactly) {
  // D = alpha H exactly and H constant: C3 = D - alpha H - Hdot/2 is 0 for
  // all t. The Weyl path cannot decide it; the exact path does: not
  // positive definite (eps = 0 asks for lambda_min > 0), violated everywhere.
  const RunResult r = Verify(Write("edge.yaml", R"(
period_s: 1
alpha: 2
H: {constant: [0.3, 0.3, 0.3]}
D: {constant: [0.6, 0.6, 0.6]}
K: {constant: [400, 400, 400]}
)") + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& c3 = *FindCondition(j, "C3");
  EXPECT_EQ(c3["verdict"], "violated");
  EXPECT_EQ(c3["method"], "exact");
  EXPECT_EQ(c3["touches_eps"], true);
  EXPECT_GT(c3["fast_path_samples"].get<int>(), 0);
  EXPECT_NE(c3["method_note"].get<std::string>().find("inconclusive"), std::string::npos);
  EXPECT_EQ((*FindCondition(j, "C2"))["method"], "weyl-adaptive");  // decided by the fast path
}

TEST_F(VerifyCli, ExitCodeThreeOnlyBeyondTheExactPathsSize) {
  // C3 = D - alpha H - Hdot/2 = 0 for all t again, now with 66 harmonics:
  // H = 0.35 + h sum_k cos(2k t), D = alpha H + Hdot/2 (w = 2 rad/s, h =
  // 2^-20: every coefficient exact). Beyond the exact path's 64 harmonics the
  // Weyl path alone cannot decide: inconclusive, exit code 3, and it says why.
  const double h = std::ldexp(1.0, -20);
  std::ostringstream y;
  y.precision(17);
  y << "omega_rad_per_s: 2\nalpha: 2\nK: {constant: [400, 400, 400]}\n";
  y << "H:\n  constant: [0.35, 0.35, 0.35]\n  cos:\n";
  for (int k = 1; k <= 66; ++k) y << "    - [" << h << ", " << h << ", " << h << "]\n";
  y << "D:\n  constant: [0.7, 0.7, 0.7]\n  cos:\n";
  for (int k = 1; k <= 66; ++k) y << "    - [" << 2 * h << ", " << 2 * h << ", " << 2 * h << "]\n";
  y << "  sin:\n";
  for (int k = 1; k <= 66; ++k)
    y << "    - [" << -k * h << ", " << -k * h << ", " << -k * h << "]\n";
  const RunResult r = Verify(Write("big.yaml", y.str()) + " --json");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& c3 = *FindCondition(j, "C3");
  EXPECT_EQ(c3["verdict"], "inconclusive");
  EXPECT_EQ(c3["method"], "weyl-adaptive");
  EXPECT_NE(c3["method_note"].get<std::string>().find("beyond the exact path's limit of 64"),
            std::string::npos)
      << c3["method_note"];
  EXPECT_EQ(j["overall"], "inconclusive");
}

TEST_F(VerifyCli, ExactFlagDecidesEveryScheduleConditionExactly) {
  RunResult r = Verify(kData + "paper_schedule.yaml --exact --conditions both --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* id : {"A1.H", "A1.D", "A1.K", "C1", "C2", "C3", "C4", "C4p"}) {
    const nlohmann::json& c = *FindCondition(j, id);
    EXPECT_EQ(c["method"], "exact") << id;
    EXPECT_TRUE(c["margin_lower_bound"].is_number()) << id;
    EXPECT_LE(c["margin_lower_bound"].get<double>(), c["worst_margin"].get<double>()) << id;
  }
  EXPECT_EQ((*FindCondition(j, "C4p"))["verdict"], "violated");
  EXPECT_EQ((*FindCondition(j, "A3.lower"))["method"], "interval-tube");
  // The exact path decides whole periods only.
  r = Verify(kData + "paper_schedule.yaml --exact --horizon 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--exact decides whole periods"), std::string::npos) << r.err;
}

TEST_F(VerifyCli, CertificateRecheckExitCodes) {
  // An export of the paper's schedule against the reduced design problem
  // (NOT CERTIFIED: Assumption 3 fails; the re-check confirms what the
  // certificate says, violations included).
  const std::string problem = Write("reduced.yaml", vic::testing::kReducedProblem);
  const std::filesystem::path good = dir_ / "good";
  std::filesystem::create_directories(good);
  const RunResult e = vic::testing::RunVic(
      "export " + kData + "paper_schedule.yaml --rate 10 --out " + (good / "p").string() +
      " --problem " + problem + " --allow-uncertified");
  ASSERT_TRUE(std::filesystem::exists(good / "p_certificate.json")) << e.out << e.err;
  RunResult r = Verify("--certificate " + (good / "p_certificate.json").string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;  // agrees, but says NOT CERTIFIED
  EXPECT_NE(r.out.find("agree with the certificate, which says NOT CERTIFIED"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("C2: verdict: certified by the exact path"), std::string::npos) << r.out;

  // Tampering (each kind: certificate_check_test) is exit code 1 with the
  // item named.
  const std::filesystem::path bad = dir_ / "tampered";
  std::filesystem::copy(good, bad, std::filesystem::copy_options::recursive);
  std::filesystem::remove(bad / "p.h");
  r = Verify("--certificate " + (bad / "p_certificate.json").string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("DISAGREES  p.h: SHA-256: the file is missing"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("DISAGREE with the certificate"), std::string::npos) << r.out;
  // Not a certificate at all: bad input.
  r = Verify("--certificate " + Write("x.json", "{\"format\": \"other\"}"));
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  r = Verify("--certificate " + (good / "p_certificate.json").string() + " --json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(VerifyCli, BadInputIsExitCodeTwoWithTheField) {
  struct Case {
    std::string args, message;
  };
  const std::string bad = Write("bad.yaml", "period_s: 1\nalpha: 2\nH: {constant: [1, 1]}\n");
  const std::string no_alpha = Write("no_alpha.csv",
                                     "# period_s: 1\nt,H11,H22,H33,D11,D22,D33,K11,K22,K33\n"
                                     "0,1,1,1,2,2,2,3,3,3\n0.5,1,1,1,2,2,2,3,3,3\n");
  const Case cases[] = {
      {"/nonexistent/s.yaml", "/nonexistent/s.yaml: no such file"},
      {bad, "H.constant: expected a list of 3 numbers"},
      {"--alpha 2", "--alpha: applies to a gain table only"},
      {"--eps -1", "--eps"},
      {"--X 0", "--X"},
      {"--conditions papper", "papper"},
      {kData + "paper_schedule.yaml --table " + kData + "paper_gain_table.csv", "not both"},
      // The reader asks for a '# alpha:' line; the command line adds its flag.
      {"--table " + no_alpha, no_alpha + ": alpha: not given: add a '# alpha: A' line (A in "
                                         "1/s) or pass --alpha A"},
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
  // The library says the file exists; the command line names its flag.
  EXPECT_NE(r.err.find(marker + ": --plot: file exists; pass --force to overwrite it"),
            std::string::npos)
      << r.err;
  std::ifstream k(marker);
  std::string text;
  std::getline(k, text);
  EXPECT_EQ(text, "not a png");
  r = Verify("--plot " + png + " --force");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_GT(std::filesystem::file_size(png), 0u);
}

// No false certificate (issue 9): `period_s: 1e16` (1e19, 1e300) or
// `--horizon 1e19` gave Assumption 3 and Theorem 1 "sampled-ok" with 0
// samples and exit 0, although H is 500 times below Assumption 3's bound.
// Now the work is estimated first and refused with the limit: exit 2.
TEST_F(VerifyCli, AScheduleOrHorizonThatWouldSampleNothingIsNeverCertified) {
  std::ifstream in(kData + "paper_schedule.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string paper = text.str();
  const std::size_t at = paper.find("\nperiod_s: 4 ");
  ASSERT_NE(at, std::string::npos);
  for (const char* period : {"1e16", "1e19", "1e300"}) {
    std::string edited = paper;
    edited.replace(at, 13, std::string("\nperiod_s: ") + period + " ");
    const std::string file = Write("p.yaml", edited);
    const RunResult r = Verify(file);
    EXPECT_EQ(r.exit_code, 2) << period << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find("Assumption 3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("limit"), std::string::npos) << r.err;
  }
  // A horizon is cut to one common period when it covers one; a schedule
  // of period 0.7001 s has none with the 1 s gait, so all of 1e19 s would
  // be Assumption 3's to sample.
  std::string odd = kGoodSchedule;
  odd.replace(odd.find("period_s: 1"), 11, "period_s: 0.7001");
  const RunResult r = Verify(Write("odd.yaml", odd) + " --horizon 1e19");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--horizon"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("limit"), std::string::npos) << r.err;
}

// A gait period of 800 s (ms written as s) is refused, naming the limit.
TEST_F(VerifyCli, AGaitPeriodBeyondTheLimitIsRefused) {
  const std::string gait =
      Write("g.yaml",
            "period_s: 800\nswing_s: 200\nx_start_m: -0.1\nx_end_m: 0.1\nz_stance_m: -0.482\n"
            "height_m: 0.15\ny_m: -0.15\n");
  const RunResult r = Verify("--gait " + gait);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("period_s = 800"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("limit"), std::string::npos) << r.err;
}

// A long verify reports each verdict decided after its first second on
// stderr; stdout holds the JSON object alone, the same as with --quiet,
// which prints nothing on stderr. The long run: a schedule of period
// 0.7001 s has no period in common with the 1 s gait, so Assumption 3 is
// checked over the whole 4000 s asked for (about 2 s here), and is
// inconclusive, since that covers no common period.
TEST_F(VerifyCli, ALongRunShowsProgressOnStderrOnlyAndQuietSilencesIt) {
  std::string text = kGoodSchedule;
  text.replace(text.find("period_s: 1"), 11, "period_s: 0.7001");
  const std::string schedule = Write("odd.yaml", text);
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult r = Verify(schedule + " --horizon 4000 --json");
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 3) << r.err;
  nlohmann::json parsed;
  EXPECT_NO_THROW(parsed = nlohmann::json::parse(r.out)) << r.out;
  EXPECT_TRUE(parsed.contains("conditions")) << r.out;
  const std::regex line(R"(vic: verify: \S+ \S+ \((\d+) samples; ([0-9.]+) s elapsed\))");
  std::istringstream err(r.err);
  int lines = 0;
  for (std::string l; std::getline(err, l); ++lines) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(l, m, line)) << "not a progress line: " << l;
    EXPECT_GE(std::stod(m[2]), 1.0) << "progress before the first second: " << l;
  }
  // The last check ends within a second of the exit on any machine where
  // the run took 2 s or more: it printed.
  if (run_s >= 2.0) {
    EXPECT_GE(lines, 1) << "no progress in a run of " << run_s << " s";
  } else if (run_s < 1.0) {
    EXPECT_EQ(lines, 0);
  }

  const RunResult q = Verify(schedule + " --horizon 4000 --json --quiet");
  EXPECT_EQ(q.exit_code, 3) << q.err;
  EXPECT_EQ(q.err, "");
  EXPECT_EQ(q.out, r.out);
}

// A horizon of many common periods is checked over one: the margins repeat
// with it, and at t = 4000 s the time's own round-off would leave pieces of
// Assumption 3 and Theorem 1 undecided that one period decides.
TEST_F(VerifyCli, AHorizonOfManyPeriodsGivesOnePeriodsVerdicts) {
  const std::string schedule = Write("good.yaml", kGoodSchedule);
  const RunResult one = Verify(schedule + " --json --quiet");
  const RunResult many = Verify(schedule + " --horizon 4000 --json --quiet");
  ASSERT_EQ(one.exit_code, 0) << one.out << one.err;
  EXPECT_EQ(many.exit_code, 0) << many.out << many.err;
  const nlohmann::json a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(many.out);
  for (const char* id : {"A3.lower", "A3.upper", "T1"}) {
    const nlohmann::json* ca = FindCondition(a, id);
    const nlohmann::json* cb = FindCondition(b, id);
    ASSERT_TRUE(ca && cb) << id;
    EXPECT_EQ((*cb)["verdict"], (*ca)["verdict"]) << id;
    EXPECT_EQ((*cb)["horizon_s"], 1.0) << id;
  }
}

}  // namespace

// A gain table of `rows` rows over one period of 1 s (the closing row
// included), K11 K22 K33 = k[0..2] + 20 sin(2 pi t) on the first two axes,
// D33 constant (C4 on a soft third axis), the rest as kGoodSchedule; `edit(row, &K11, &K33)`
// changes a row.
std::string GoodTableCsv(int rows, const std::array<double, 3>& k,
                         const std::function<void(int, double*, double*)>& edit = nullptr) {
  std::ostringstream o;
  o << "# alpha: 2\n# period_s: 1\nt,H11,H22,H33,D11,D22,D33,K11,K22,K33\n";
  o.precision(17);
  for (int i = 0; i <= rows; ++i) {
    const int r = i % rows;  // the closing row repeats the first
    const double t = static_cast<double>(r) / rows, s = std::sin(2 * M_PI * t);
    const double h = 0.35 + 0.01 * s, d = 40 + 2 * std::cos(2 * M_PI * t);
    double k11 = k[0] + 20 * s, k33 = k[2];
    if (edit) edit(r, &k11, &k33);
    o << (i == rows ? 1.0 : t) << "," << h << "," << h << "," << h << "," << d << "," << d << ","
      << 40 << "," << k11 << "," << k[1] + 20 * s << "," << k33 << "\n";
  }
  return o.str();
}

TEST_F(VerifyCli, AGainTableIsCertifiedOnlyForItsRowsAndItsInterpolant) {
  // The control: a designed-looking table (K11 much larger than K33) is
  // certified, rows and interpolant alike.
  const std::array<double, 3> k = {25000, 400, 1};
  const RunResult good = Verify("--table " + Write("good.csv", GoodTableCsv(1000, k)));
  ASSERT_EQ(good.exit_code, 0) << good.out << good.err;
  EXPECT_NE(good.out.find("rows: every row satisfies"), std::string::npos) << good.out;
  struct Case {
    std::string name, csv, options = "";
  };
  std::vector<Case> cases;
  for (double k33 : {-0.5, -0.1, -0.01}) {
    // One row's K33 negative: a tolerance against the largest entry (25000
    // N/m) let the fit absorb it.
    cases.push_back(
        {"k33_" + std::to_string(k33), GoodTableCsv(1000, k, [k33](int r, double*, double* v) {
           if (r == 500) *v = k33;
         })});
  }
  // K11 alternating 200.5 and -0.5 N/m on 10 rows (11 with the closing row).
  std::string alternating = "# alpha: 2\n# period_s: 1\nt,H11,H22,H33,D11,D22,D33,K11,K22,K33\n";
  for (int i = 0; i <= 10; ++i) {
    alternating += std::to_string(i / 10.0) + ",0.35,0.35,0.35,40,40,40," +
                   (i % 2 ? "-0.5" : "200.5") + ",400,400\n";
  }
  cases.push_back({"alternating", alternating});
  // Two rows 0.001 s apart standing for a whole 1 s period.
  cases.push_back({"two_rows",
                   "# alpha: 2\n# period_s: 1\nt,H11,H22,H33,D11,D22,D33,K11,K22,K33\n"
                   "0,0.35,0.35,0.35,40,40,40,400,400,400\n"
                   "0.001,0.35,0.35,0.35,40,40,40,400,400,400\n"});
  // A 2 s period with rows only on [0, 1].
  std::string half = "# alpha: 2\n# period_s: 2\nt,H11,H22,H33,D11,D22,D33,K11,K22,K33\n";
  for (int i = 0; i <= 100; ++i)
    half += std::to_string(i / 100.0) + ",0.35,0.35,0.35,40,40,40,400,400,400\n";
  cases.push_back({"half_period", half});
  // A forced constant fit of a varying table: far outside its tolerance.
  cases.push_back({"harmonics_0", GoodTableCsv(1000, {8000, 8000, 8000}), " --harmonics 0"});
  for (const Case& c : cases) {
    const RunResult r = Verify("--table " + Write(c.name + ".csv", c.csv) + c.options);
    EXPECT_TRUE(r.exit_code == 1 || r.exit_code == 3) << c.name << "\n" << r.out << r.err;
    EXPECT_EQ(r.out.find("overall: certified"), std::string::npos) << c.name << "\n" << r.out;
  }
}

TEST_F(VerifyCli, AHorizonShorterThanAPeriodNeverPrintsCertified) {
  // K = 400 - 500 sin^2-like dip: K = -100 N/m at t = 0.5 s, outside [0, 0.1].
  const std::string file = Write("dip.yaml", R"(
period_s: 1
alpha: 2
H: {constant: [0.35, 0.35, 0.35]}
D: {constant: [40, 40, 40]}
K: {constant: [150, 150, 150], cos: [[250, 250, 250]]}
)");
  const RunResult full = Verify(file);
  EXPECT_EQ(full.exit_code, 1) << full.out;
  const RunResult r = Verify(file + " --horizon 0.1");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_EQ(r.out.find("overall: certified"), std::string::npos) << r.out;
}

TEST_F(VerifyCli, ACertificateAndTheFilesItNamesAreReadWithinLimits) {
  const auto start = std::chrono::steady_clock::now();
  RunResult r = Verify("--certificate /dev/zero");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("/dev/zero: is a character device"), std::string::npos) << r.err;
  r = Verify("--certificate " + dir_.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is a folder, expected a file"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("malformed JSON"), std::string::npos) << r.err;
  // 10 MB: refused by its size before it is parsed.
  r = Verify("--certificate " + Write("big.json", std::string(10 << 20, ' ') + "{}"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("larger than the limit of 4194304 bytes for a certificate"),
            std::string::npos)
      << r.err;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));

  // A certificate whose schedule is /dev/zero behind a symlink in its folder.
  const std::string problem = Write("reduced.yaml", vic::testing::kReducedProblem);
  const RunResult e = vic::testing::RunVic(
      "export " + kData + "paper_schedule.yaml --rate 10 --out " + (dir_ / "p").string() +
      " --problem " + problem + " --allow-uncertified");
  ASSERT_EQ(e.exit_code, 1) << e.out << e.err;
  std::filesystem::remove(dir_ / "p.h");
  std::filesystem::create_symlink("/dev/zero", dir_ / "p.h");
  r = Verify("--certificate " + (dir_ / "p_certificate.json").string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(
      r.out.find("DISAGREES  p.h: SHA-256: " + (dir_ / "p.h").string() + ": is a character device"),
      std::string::npos)
      << r.out;
}

TEST_F(VerifyCli, AnEmptyFileNameIsAnErrorNotTheDefault) {
  for (const char* args :
       {"''", "--table ''", "--leg ''", "--gait ''", "--certificate ''", "--plot ''"}) {
    const RunResult r = Verify(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find("an empty file name"), std::string::npos) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
  }
}

TEST_F(VerifyCli, AnExportedScheduleIsVerifiedOnTheLegAndGaitItWasCertifiedFor) {
  const std::string problem = Write("reduced.yaml", vic::testing::kReducedProblem);
  const RunResult d =
      vic::testing::RunVic("design " + problem + " --quiet --out " + (dir_ / "d").string());
  ASSERT_EQ(d.exit_code, 0) << d.out << d.err;
  const std::string schedule = (dir_ / "d" / "schedule.yaml").string();
  RunResult r = Verify(schedule);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("leg: 'test leg' (certified_for in " + schedule + ")"), std::string::npos)
      << r.out;
  r = Verify(schedule + " --problem " + problem);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("leg: 'test leg' (the design problem " + problem + ")"), std::string::npos)
      << r.out;
  // --leg still overrides; --problem with --leg is ambiguous.
  r = Verify(schedule + " --leg " + kData + "paper_leg.yaml");
  EXPECT_NE(r.out.find("leg: 'paper Table 1 leg'"), std::string::npos) << r.out << r.err;
  r = Verify(schedule + " --problem " + problem + " --leg " + kData + "paper_leg.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--problem"), std::string::npos) << r.err;
}

TEST_F(VerifyCli, AGroundScenarioThatNeverTouchesTheGroundIsWarnedAboutLoudly) {
  // The reduced problem with its ground 12 cm below the stance height: the
  // foot never reaches it.
  std::string far = vic::testing::kReducedProblem;
  far.replace(far.find("height_m: -0.479"), 16, "height_m: -0.600");
  const std::string problem = Write("far.yaml", far);
  const std::string schedule = Write("s.yaml", kGoodSchedule);
  for (const std::string& p : {problem, Write("near.yaml", vic::testing::kReducedProblem)}) {
    const RunResult r = vic::testing::RunVic("export " + schedule + " --rate 10 --out " +
                                             (dir_ / "x" / "p").string() + " --force --problem " +
                                             p + " --allow-uncertified");
    EXPECT_EQ(r.err.find("vic: WARNING: scenario 'ground' is a ground scenario whose foot never "
                         "touches the ground") != std::string::npos,
              p == problem)
        << p << "\n"
        << r.out << r.err;
  }
}
