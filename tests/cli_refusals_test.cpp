// What the `vic` commands refuse at once, with exit code 2 and a message
// that names the field: numbers too large to evaluate (they used to abort
// with exit 134 in the exact certifier), steps that would never end, fields
// that have no effect, and command-line values that used to be taken
// silently for something else. No input may make a command abort.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "reduced_design_problem.h"
#include "test_support.h"

namespace vic {
namespace {

using vic::testing::ReadText;
using vic::testing::RunVic;
using vic::testing::TempDir;
using vic::testing::WriteText;

// Runs `vic ARGS` and expects exit 2 with every one of `parts` in stderr.
void ExpectRefused(const std::string& args, const std::vector<std::string>& parts) {
  SCOPED_TRACE(args);
  const auto r = RunVic(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const std::string& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("VIC_DEMAND"), std::string::npos) << r.err;
}

// The paper's schedule with `from` replaced by `to`, written to `path`.
std::string PaperScheduleWith(const std::string& path, const std::string& from,
                              const std::string& to) {
  std::string text = ReadText(std::string(VIC_SOURCE_DIR) + "/data/paper_schedule.yaml");
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  WriteText(path, text);
  return path;
}

TEST(CliRefusals, HugeFiniteNumbersAreRefusedAtTheReaderNamingTheField) {
  TempDir dir("refuse_huge");
  const std::string k =
      PaperScheduleWith(dir / "k.yaml", "constant: [4, 4, 4]", "constant: [1e308, 1e308, 1e308]");
  const std::string d = PaperScheduleWith(dir / "d.yaml", "constant: [0.05, 0.05, 0.05]",
                                          "constant: [1e308, 1e308, 1e308]");
  const std::string a = PaperScheduleWith(dir / "a.yaml", "alpha: 2 ", "alpha: 1e200 ");
  const std::string p = PaperScheduleWith(dir / "p.yaml", "period_s: 4 ", "period_s: 1e-160 ");
  const std::string k300 = PaperScheduleWith(dir / "k300.yaml", "constant: [4, 4, 4]",
                                             "constant: [1e300, 1e300, 1e300]");
  ExpectRefused("verify " + k, {k, "schedule K", "limit"});
  ExpectRefused("verify " + d, {d, "schedule D", "limit"});
  ExpectRefused("verify " + a, {a, "alpha", "limit"});
  ExpectRefused("verify " + p, {p, "omega_rad_per_s", "limit"});
  ExpectRefused("verify --exact " + k300, {k300, "schedule K"});
  ExpectRefused("export " + k300 + " --allow-uncertified --out " + (dir / "x/gains"),
                {k300, "schedule K"});
  // A gain table with one cell of 1e308.
  ASSERT_EQ(RunVic("export " + std::string(VIC_SOURCE_DIR) +
                   "/data/paper_schedule.yaml --rate 10 --allow-uncertified --format csv --out " +
                   (dir / "t/g"))
                .exit_code,
            1);
  std::string table = ReadText(dir / "t/g.csv");
  const std::size_t row = table.find("\n0,");
  ASSERT_NE(row, std::string::npos);
  table.replace(table.rfind(",4", table.find('\n', row + 1)), 2, ",1e308");
  WriteText(dir / "huge.csv", table);
  ExpectRefused("verify --table " + (dir / "huge.csv"), {dir / "huge.csv", "column K33", "limit"});
}

// The reduced design problem with `from` replaced by `to`, written to `path`.
std::string ReducedProblemWith(const std::string& path, const std::string& from,
                               const std::string& to) {
  std::string text = vic::testing::kReducedProblem;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  WriteText(path, text);
  return path;
}

// search.design_dt_s is bounded like a scenario's step (1e-9 s ran for
// ever), and a bound that has no effect on the family is refused.
TEST(CliRefusals, ADesignStepOrBoundThatCannotWorkIsRefusedAtOnce) {
  TempDir dir("refuse_design");
  const std::string tiny =
      ReducedProblemWith(dir / "tiny.yaml", "search: {", "search: {design_dt_s: 1.0e-9, ");
  ExpectRefused("design " + tiny + " --quiet --out " + (dir / "a"),
                {tiny, "design_dt_s", "steps", "limit"});
  const std::string coupling =
      ReducedProblemWith(dir / "coupling.yaml", "family: {harmonics: 1}",
                         "family: {harmonics: 1}\nbounds: {max_relative_coupling: 0.3}");
  ExpectRefused("design " + coupling + " --quiet --out " + (dir / "b"),
                {coupling, "max_relative_coupling", "no effect", "diagonal"});
  EXPECT_EQ(dir.Files(), (std::vector<std::string>{"coupling.yaml", "tiny.yaml"}));
}

// MuJoCo validation this vic cannot give is refused before the search,
// naming the field: without MuJoCo in the build, validation.engines; with
// it, a scenario the MuJoCo engine cannot run (a continuous controller).
TEST(CliRefusals, MujocoValidationThatCannotRunIsRefusedBeforeTheSearch) {
  TempDir dir("refuse_mujoco");
  const std::string mujoco = ReducedProblemWith(dir / "mujoco.yaml", "search: {",
                                                "validation: {engines: [vic, mujoco]}\nsearch: {");
#ifdef VIC_TEST_WITH_MUJOCO
  std::string text = ReadText(mujoco);
  text.replace(text.find("rate_Hz: 500"), 12, "rate_Hz: 0");
  WriteText(dir / "continuous.yaml", text);
  ExpectRefused("design " + (dir / "continuous.yaml") + " --quiet --out " + (dir / "a"),
                {dir / "continuous.yaml", "scenarios[0] ('ground')", "rate_Hz = 0",
                 "validation.engines lists mujoco"});
  EXPECT_EQ(dir.Files(), (std::vector<std::string>{"continuous.yaml", "mujoco.yaml"}));
#else
  ExpectRefused("design " + mujoco + " --quiet --out " + (dir / "a"),
                {mujoco, "validation.engines", "without MuJoCo"});
  EXPECT_EQ(dir.Files(), (std::vector<std::string>{"mujoco.yaml"}));
#endif
}

// Values the command line used to take silently for something else.
TEST(CliRefusals, CommandLineValuesAreNeverTakenForSomethingElse) {
  TempDir dir("refuse_cli");
  ExpectRefused("simulate --no-plots --duration 0.01 --out ''", {"vic: error:", "--out", "empty"});
  ExpectRefused("design --seed 99999999999999999999 --quiet --out " + (dir / "x"),
                {"vic: error:", "--seed", "out of the range"});
  ExpectRefused("model --thetadot=0,0,0", {"vic: error:", "--theta is required", "--help"});
  ExpectRefused("desgin", {"vic: error:", "unknown command 'desgin'", "did you mean 'design'"});
  ExpectRefused("verfiy", {"vic: error:", "did you mean 'verify'"});
  // `--out .` is the working folder, with the default name (not "..csv").
  const auto r = RunVic("simulate --no-plots --duration 0.01 --out .", dir.str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.Files(), std::vector<std::string>{"paper_free.csv"});
  // A file name beyond what the system allows: said so, naming the file.
  const std::string long_name = dir / (std::string(300, 'n') + ".png");
  ExpectRefused("verify --plot " + long_name, {long_name, "at most 255"});
  ExpectRefused("model --theta=0,0.6,1.2 --thetadot=1e300,0,0", {"--thetadot", "overflow"});
}

TEST(CliRefusals, InputFilesSayWhatIsWrongAndNamesPrintSafely) {
  TempDir dir("refuse_files");
  WriteText(dir / "deep.yaml", "a: " + std::string(3000, '[') + std::string(3000, ']') + "\n");
  ExpectRefused("verify " + (dir / "deep.yaml"), {dir / "deep.yaml", "nested too deeply"});
  // A negative or indefinite observer gain diverges: refused, field named.
  const std::string data = std::string(VIC_SOURCE_DIR) + "/data/";
  for (const std::string x : {"-0.01", "[0.01, -0.02, 0.01]"}) {
    std::string scenario = ReadText(data + "paper_free.yaml");
    const std::string from = "observer_gain_X_s_per_kg: 0.01";
    ASSERT_NE(scenario.find(from), std::string::npos);
    scenario.replace(scenario.find(from), from.size(), "observer_gain_X_s_per_kg: " + x);
    WriteText(dir / "x.yaml", scenario);  // beside its leg and gait
    WriteText(dir / "paper_leg.yaml", ReadText(data + "paper_leg.yaml"));
    WriteText(dir / "paper_gait.yaml", ReadText(data + "paper_gait.yaml"));
    ExpectRefused("simulate " + (dir / "x.yaml") + " --no-plots --out " + (dir / "run"),
                  {"observer_gain_X_s_per_kg", "positive definite"});
  }
  // Terminal escapes in a leg's name are printed escaped, never raw.
  std::string leg = ReadText(data + "paper_leg.yaml");
  leg.replace(leg.find("name: paper Table 1 leg"), 23, "name: \"\\e[2J\\e[31mred leg\"");
  WriteText(dir / "leg.yaml", leg);
  const auto r = RunVic("model --leg " + (dir / "leg.yaml") + " --theta=0,0.6,1.2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << "a raw escape on the terminal";
  EXPECT_NE(r.out.find("\\x1b[31mred leg"), std::string::npos) << r.out;
}
}  // namespace
}  // namespace vic
