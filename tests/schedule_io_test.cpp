// Tests of the schedule YAML and gain-table CSV formats: exact round trips,
// the data/ examples equal the paper's Table 1, and every kind of bad input
// is an InputError that names the file, the field and what was expected;
// writers never replace a file unless told to.

#include "vic/io/schedule_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "vic/gain_table.h"
#include "vic/io/input_error.h"
#include "vic/leg_dynamics.h"
#include "vic/limits.h"
#include "vic/schedule.h"

namespace vic::io {
namespace {

const std::string kData = std::string(VIC_SOURCE_DIR) + "/data/";

Matrix3d RandomSymmetric(std::mt19937* rng, double scale, bool diagonal) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Matrix3d A = Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      if (!diagonal || i == j) A(i, j) = A(j, i) = u(*rng);
    }
  }
  return A;
}

ImpedanceSchedule RandomSchedule(unsigned seed) {
  std::mt19937 rng(seed);
  ImpedanceSchedule s;
  s.omega_rad_per_s = 2.0 * M_PI / 0.7;
  s.alpha = 1.0 / 3.0;
  FourierMatrixSeries<double>* m[3] = {&s.H, &s.D, &s.K};
  for (int j = 0; j < 3; ++j) {
    const bool diagonal = j == 1;  // D diagonal, H and K full
    m[j]->constant = RandomSymmetric(&rng, 10.0, diagonal);
    for (int k = 0; k < j + 1; ++k) {
      m[j]->cos_coeff.push_back(RandomSymmetric(&rng, 1.0, diagonal));
      m[j]->sin_coeff.push_back(RandomSymmetric(&rng, 1.0, diagonal));
    }
  }
  return s;
}

void ExpectIdentical(const ImpedanceSchedule& a, const ImpedanceSchedule& b) {
  EXPECT_EQ(a.omega_rad_per_s, b.omega_rad_per_s);
  EXPECT_EQ(a.alpha, b.alpha);
  const FourierMatrixSeries<double>* x[3] = {&a.H, &a.D, &a.K};
  const FourierMatrixSeries<double>* y[3] = {&b.H, &b.D, &b.K};
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(x[j]->constant, y[j]->constant);
    ASSERT_EQ(x[j]->harmonics(), y[j]->harmonics());
    for (int k = 0; k < x[j]->harmonics(); ++k) {
      EXPECT_EQ(x[j]->cos_coeff[k], y[j]->cos_coeff[k]);
      EXPECT_EQ(x[j]->sin_coeff[k], y[j]->sin_coeff[k]);
    }
  }
}

// Expects InputError from `f` whose file, field and message contain the given texts.
template <typename F>
void ExpectInputError(F f, const std::string& file, const std::string& field,
                      const std::string& message_part) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one at " << field << ": " << message_part;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
  }
}

ImpedanceSchedule ParseYaml(const std::string& text) {
  return ReadSchedule(YamlNode::LoadString(text, "x.yaml"));
}

const char* const kValidYaml = R"(
period_s: 2
alpha: 2
H: {constant: [1, 1, 1]}
D: {constant: [[2, 0.1, 0], [0.1, 2, 0], [0, 0, 2]], cos: [[0.1, 0.1, 0.1]]}
K: {constant: [3, 3, 3], sin: [[1, 1, 1], [[0.5, 0.1, 0], [0.1, 0.5, 0], [0, 0, 0.5]]]}
)";

TEST(ScheduleIo, YamlRoundTripIsExact) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const ImpedanceSchedule s = RandomSchedule(seed);
    ExpectIdentical(ParseYaml(ScheduleToYaml(s, "a test\nschedule")), s);
  }
  ExpectIdentical(ParseYaml(ScheduleToYaml(PaperSchedule())), PaperSchedule());
}

TEST(ScheduleIo, ReadsDiagonalFullAndPaddedHarmonics) {
  const ImpedanceSchedule s = ParseYaml(kValidYaml);
  EXPECT_DOUBLE_EQ(s.omega_rad_per_s, M_PI);
  EXPECT_EQ(s.H.harmonics(), 0);
  EXPECT_EQ(s.D.harmonics(), 1);
  EXPECT_EQ(s.D.sin_coeff[0], Matrix3d::Zero());  // padded
  EXPECT_EQ(s.D.constant(0, 1), 0.1);
  EXPECT_EQ(s.K.harmonics(), 2);
  EXPECT_EQ(s.K.cos_coeff[1], Matrix3d::Zero());
  EXPECT_EQ(s.K.sin_coeff[1](1, 0), 0.1);
}

TEST(ScheduleIo, PaperScheduleFileIsTable1) {
  ExpectIdentical(LoadScheduleYaml(kData + "paper_schedule.yaml"), PaperSchedule());
}

TEST(ScheduleIo, YamlErrorsNameFileFieldAndExpectation) {
  auto parse = [](const std::string& text) { return [text] { ParseYaml(text); }; };
  ExpectInputError(parse("period_s: 2\nalpha: 2\nH: {constant: [1,1,1], cos: ['abc']}\n"
                         "D: {constant: [1,1,1]}\nK: {constant: [1,1,1]}\n"),
                   "x.yaml", "H.cos[0]",
                   "expected a list of 3 numbers (diagonal) or a 3x3 list of rows (full "
                   "symmetric) (harmonic 1), got a single value 'abc'");
  ExpectInputError(parse("period_s: 2\nalpha: 2\nH: {constant: [1,1,1], cos: [0.1, 0.1, 0.1]}\n"
                         "D: {constant: [1,1,1]}\nK: {constant: [1,1,1]}\n"),
                   "x.yaml", "H.cos", "one per harmonic");
  ExpectInputError(parse("period_s: 2\nalpha: 2\nH: {constant: [1,1]}\n"
                         "D: {constant: [1,1,1]}\nK: {constant: [1,1,1]}\n"),
                   "x.yaml", "H.constant", "got a list of 2");
  ExpectInputError(parse("period_s: 2\nalpha: 2\nH: {constant: [1,1,1]}\n"
                         "D: {constant: [[1,2,0],[0,1,0],[0,0,1]]}\nK: {constant: [1,1,1]}\n"),
                   "x.yaml", "D.constant", "expected a symmetric matrix");
  ExpectInputError(parse("period_s: 2\nalpah: 2\nH: {constant: [1,1,1]}\n"
                         "D: {constant: [1,1,1]}\nK: {constant: [1,1,1]}\n"),
                   "x.yaml", "alpah", "unknown field 'alpah'");
  ExpectInputError(parse("period_s: 2\nomega_rad_per_s: 3\nalpha: 2\nH: {constant: [1,1,1]}\n"
                         "D: {constant: [1,1,1]}\nK: {constant: [1,1,1]}\n"),
                   "x.yaml", "omega_rad_per_s", "not both");
  ExpectInputError(parse("alpha: 2\nH: {constant: [1,1,1]}\nD: {constant: [1,1,1]}\n"
                         "K: {constant: [1,1,1]}\n"),
                   "x.yaml", "", "give period_s");
  ExpectInputError(parse("period_s: -1\nalpha: 2\nH: {constant: [1,1,1]}\n"
                         "D: {constant: [1,1,1]}\nK: {constant: [1,1,1]}\n"),
                   "x.yaml", "period_s", "expected a number > 0 in s");
  ExpectInputError(parse("period_s: 2\nalpha: 2\nH: {constant: [1,1,1]}\n"
                         "D: {constant: [1,.nan,1]}\nK: {constant: [1,1,1]}\n"),
                   "x.yaml", "D.constant[1]", "expected a finite number in N s/m");
  ExpectInputError(parse("period_s: 2\nalpha: 2\nH: {constant: [1,1,1]}\nD: {constant: [1,1,1]}\n"),
                   "x.yaml", "K", "missing");
  ExpectInputError(parse("period_s: 2\nalpha: 2\nH: {constant: [1,1,1], sine: []}\n"
                         "D: {constant: [1,1,1]}\nK: {constant: [1,1,1]}\n"),
                   "x.yaml", "H.sine", "unknown field");
  // A number beyond its limit is named at its own line, not the file's top.
  ExpectInputError(
      parse("period_s: 2\nalpha: 1e9\nH: {constant: [1,1,1]}\n"
            "D: {constant: [1,1,1]}\nK: {constant: [1,1,1]}\n"),
      "x.yaml", "alpha",
      "beyond the limit of 1000000 in magnitude (src/vic/limits.h) (line 2, column 8)");
  ExpectInputError([] { LoadScheduleYaml("/nonexistent/s.yaml"); }, "/nonexistent/s.yaml", "",
                   "no such file");
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vic_schedule_io_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string Read(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::filesystem::path dir_;
};

using ScheduleIoFiles = TempDir;

TEST_F(ScheduleIoFiles, WriterRefusesToOverwriteUnlessForced) {
  const std::string path = Path("s.yaml");
  WriteScheduleYaml(path, PaperSchedule(), false);
  ExpectIdentical(LoadScheduleYaml(path), PaperSchedule());
  const std::string before = Read(path);
  ExpectInputError([&] { WriteScheduleYaml(path, RandomSchedule(1), false); }, path, "output", "");
  EXPECT_EQ(Read(path), before);  // untouched
  WriteScheduleYaml(path, RandomSchedule(1), true);
  ExpectIdentical(LoadScheduleYaml(path), RandomSchedule(1));
  // No temporary files are left beside it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST_F(ScheduleIoFiles, GainTableCsvRoundTripThroughTheFit) {
  const ImpedanceSchedule s = RandomSchedule(3);  // H, K full, D diagonal
  const std::string path = Path("t.csv");
  WriteGainTableCsv(path, s, 64, 17, false);
  const GainTableFile file = LoadGainTableCsv(path, std::nullopt);
  EXPECT_EQ(file.rows_read, 65);
  EXPECT_TRUE(file.closing_row_dropped);
  EXPECT_TRUE(file.period_from_header);
  EXPECT_TRUE(file.alpha_from_header);
  EXPECT_TRUE(file.full[0]);
  EXPECT_FALSE(file.full[1]);
  EXPECT_TRUE(file.full[2]);
  EXPECT_EQ(file.table.alpha, s.alpha);
  EXPECT_DOUBLE_EQ(file.table.period_s, s.period_s());
  GainTableFit fit;
  ASSERT_TRUE(FitGainTable(file.table, GainTableFitOptions{}, &fit, nullptr));
  EXPECT_EQ(fit.harmonics, 3);  // K has 3 harmonics
  // 17 digits and a well-conditioned fit: round-off only.
  EXPECT_LE((fit.schedule.K.sin_coeff[2] - s.K.sin_coeff[2]).norm(), 1e-13);
  EXPECT_LE((fit.schedule.H.constant - s.H.constant).norm(), 1e-13);
  // --alpha overrides the header.
  EXPECT_EQ(LoadGainTableCsv(path, 7.0).table.alpha, 7.0);
  EXPECT_FALSE(LoadGainTableCsv(path, 7.0).alpha_from_header);
}

TEST(ScheduleIo, PaperGainTableFileMatchesTheSchedule) {
  const GainTableFile f = LoadGainTableCsv(kData + "paper_gain_table.csv", std::nullopt);
  ASSERT_EQ(f.table.time_s.size(), 4000u);
  EXPECT_EQ(f.table.period_s, 4.0);
  EXPECT_EQ(f.table.alpha, 2.0);
  const ImpedanceSchedule p = PaperSchedule();
  for (std::size_t i = 0; i < f.table.time_s.size(); i += 97) {
    const double t = f.table.time_s[i];
    // 10 significant digits.
    EXPECT_NEAR(f.table.K[i](1, 1), p.K.Evaluate(p.omega_rad_per_s, t)(1, 1), 5e-10 * 4.0);
    EXPECT_NEAR(f.table.H[i](2, 2), p.H.Evaluate(p.omega_rad_per_s, t)(2, 2), 5e-10 * 3.5e-4);
    EXPECT_EQ(f.table.D[i](0, 1), 0.0);
  }
}

TEST(ScheduleIo, CsvErrorsNameFileLineAndColumn) {
  const std::string header = "t,H11,H22,H33,D11,D22,D33,K11,K22,K33\n";
  const std::string row0 = "0,1,1,1,2,2,2,3,3,3\n";
  auto parse = [](const std::string& text, std::optional<double> alpha = 2.0) {
    return [text, alpha] { ParseGainTableCsv(text, "g.csv", alpha); };
  };
  ExpectInputError(
      parse("# alpha: 2\n" + header + row0 + "0.5,1,1,1,2,x,2,3,3,3\n" + "1,1,1,1,2,2,2,3,3,3\n"),
      "g.csv", "line 4, column D22", "expected a finite number, got 'x'");
  ExpectInputError(parse(header + row0 + "0.5,1,1,1,2,2,2,3,3\n"), "g.csv", "line 3",
                   "expected 10 comma-separated values");
  ExpectInputError(parse("t,H11,H22,H33,D11,D22,D33,K11,K21,K22,K33\n"), "g.csv",
                   "line 1, column 9", "give the upper triangle (K12)");
  ExpectInputError(parse("t,H11,H22,D11,D22,D33,K11,K22,K33\n"), "g.csv", "line 1",
                   "columns of H: expected H11,H22,H33 (diagonal)");
  ExpectInputError(parse("t,H11,H22,H33,D11,D22,D33,K11,K22,K33,X1\n"), "g.csv",
                   "line 1, column 11", "unknown column 'X1'");
  ExpectInputError(parse("H11,H22,H33,D11,D22,D33,K11,K22,K33\n"), "g.csv", "line 1",
                   "no time column");
  ExpectInputError(parse(header + row0 + "0.5,1,1,1,2,2,2,3,3,3\n0.5,1,1,1,2,2,2,3,3,3\n"), "g.csv",
                   "line 4, column t", "times must strictly increase");
  // Not closed and no period header.
  ExpectInputError(parse(header + row0 + "0.5,1,1,1,2,2,2,3,3,3\n1,1,1,1,2,2,2,4,3,3\n"), "g.csv",
                   "line 4", "must repeat the first row");
  // Beyond the stated period.
  ExpectInputError(parse("# period_s: 1\n" + header + row0 + "1.5,1,1,1,2,2,2,3,3,3\n"), "g.csv",
                   "line 4, column t", "beyond t0 + period_s");
  ExpectInputError(parse("# period_s: abc\n" + header + row0), "g.csv", "line 1: period_s",
                   "expected a number > 0 in s, got 'abc'");
  ExpectInputError(parse(header + row0 + "1,1,1,1,2,2,2,3,3,3\n", std::nullopt), "g.csv", "alpha",
                   "not given: add a '# alpha: A' line (A in 1/s)");
  try {  // the reader says what the file lacks; only the command line names its flag
    parse(header + row0 + "1,1,1,1,2,2,2,3,3,3\n", std::nullopt)();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
  ExpectInputError(parse("# just a comment\n"), "g.csv", "", "no header row");
  ExpectInputError([] { LoadGainTableCsv("/nonexistent/g.csv", 1.0); }, "/nonexistent/g.csv", "",
                   "no such file");
}

TEST(ScheduleIo, CsvWithPeriodHeaderNeedsNoClosingRow) {
  const std::string text =
      "# alpha: 1.5\n# period_s: 1\n# alpha is in 1/s (a comment, not a header)\n"
      "t,H11,H12,H13,H22,H23,H33,D11,D22,D33,K11,K22,K33\n"
      "0,1,0.1,0,1,0,1,2,2,2,3,3,3\n"
      "0.5,1,0.2,0,1,0,1,2,2,2,3,3,3\n";
  const GainTableFile f = ParseGainTableCsv(text, "g.csv", std::nullopt);
  EXPECT_EQ(f.table.time_s.size(), 2u);
  EXPECT_FALSE(f.closing_row_dropped);
  EXPECT_EQ(f.table.alpha, 1.5);
  EXPECT_EQ(f.table.H[1](1, 0), 0.2);
  EXPECT_TRUE(f.full[0]);
}

// A leg the leg file format cannot hold (rotor inertia here; a general
// chain likewise) is not carried at all, rather than carried without what
// makes it that leg.
TEST_F(ScheduleIoFiles, ALegTheLegFileCannotHoldIsNotCarried) {
  LegModel leg = PaperLeg();
  leg.joint[2].armature_kgm2 = 0.01;
  const std::string path = Path("s.yaml");
  std::ofstream(path) << ScheduleToYaml(PaperSchedule()) + CertifiedForYaml(leg, GaitParameters{});
  const ScheduleFile f = LoadScheduleFile(path);
  EXPECT_FALSE(f.leg);
  EXPECT_FALSE(f.gait);
}

// A leg whose knee bends back (a URDF leg of the paper's shape, its
// reference posture's theta3 < 0) is carried with its branch: read back, its
// inverse kinematics bends the knee back, as the leg certified did.
TEST_F(ScheduleIoFiles, AKneeBackLegIsCarriedWithItsBranch) {
  LegModel leg = PaperLeg();
  leg.reference_posture_rad = Vector3d(0.0, 0.0, -0.3);
  const std::string path = Path("s.yaml");
  std::ofstream(path) << ScheduleToYaml(PaperSchedule()) + CertifiedForYaml(leg, GaitParameters{});
  const ScheduleFile f = LoadScheduleFile(path);
  ASSERT_TRUE(f.leg);
  EXPECT_EQ(f.leg->reference_posture_rad, leg.reference_posture_rad);
  Vector3d theta;
  ASSERT_TRUE(InverseKinematics(*f.leg, Vector3d(0.0, -0.15, -0.45), &theta, nullptr));
  EXPECT_LT(theta(2), 0.0);
}

TEST_F(ScheduleIoFiles, AScheduleCarriesTheLegAndGaitItWasCertifiedFor) {
  LegModel leg = SlenderRodLeg({0.15, 0.35, 0.45}, {0.1, 0.3, 0.4});
  leg.name = "long leg";
  GaitParameters gait;
  gait.period_s = 0.8;
  gait.swing_s = 0.3;
  gait.stance = StanceMode::kHold;
  const std::string path = Path("s.yaml");
  std::ofstream(path) << ScheduleToYaml(PaperSchedule()) + CertifiedForYaml(leg, gait);
  const ScheduleFile f = LoadScheduleFile(path);
  ASSERT_TRUE(f.leg && f.gait);
  EXPECT_EQ(f.leg->name, "long leg");
  EXPECT_EQ(f.leg->chain.segment_length_m[2], 0.45);
  EXPECT_EQ(f.gait->period_s, 0.8);
  EXPECT_EQ(f.gait->swing_s, 0.3);
  EXPECT_EQ(f.gait->stance, StanceMode::kHold);
  EXPECT_EQ(LoadScheduleYaml(path).omega_rad_per_s, PaperSchedule().omega_rad_per_s);
  // A plain schedule file carries nothing.
  std::ofstream(path) << ScheduleToYaml(PaperSchedule());
  EXPECT_FALSE(LoadScheduleFile(path).leg);
}

TEST(ScheduleIo, CsvWithAByteOrderMarkReadsAsWithout) {
  // A spreadsheet's UTF-8 export starts with EF BB BF, before the header
  // line or the first comment: not part of the first column's name.
  for (const std::string first : {"t,H11,H22,H33,D11,D22,D33,K11,K22,K33\n", "# alpha: 2\n"}) {
    const std::string plain = first +
                              (first[0] == '#' ? "t,H11,H22,H33,D11,D22,D33,K11,K22,K33\n" : "") +
                              "0,1,1,1,2,2,2,3,3,3\n0.5,1,1,1,2,2,2,4,4,4\n1,1,1,1,2,2,2,3,3,3\n";
    const GainTableFile a = ParseGainTableCsv(plain, "g.csv", 2.0);
    const GainTableFile b = ParseGainTableCsv("\xEF\xBB\xBF" + plain, "g.csv", 2.0);
    EXPECT_EQ(a.table.time_s, b.table.time_s) << first;
    ASSERT_EQ(b.table.K.size(), 2u) << first;
    EXPECT_EQ(b.table.K[1](2, 2), 4.0) << first;
  }
}

// Input the reader used to accept silently (issue 9): a header key given
// twice took the last value, a misspelt key (`# period: 4`) was a comment,
// and 1e-400 was "expected a finite number" without the reason.
TEST(ScheduleIo, CsvHeaderKeysOnceEachAndTyposNamed) {
  const std::string header = "t,H11,H22,H33,D11,D22,D33,K11,K22,K33\n";
  const std::string rows = "0,1,1,1,2,2,2,3,3,3\n0.5,1,1,1,2,2,2,3,3,3\n";
  auto parse = [](const std::string& text) {
    return [text] { ParseGainTableCsv(text, "g.csv", std::nullopt); };
  };
  ExpectInputError(parse("# alpha: 2\n# alpha: 3\n# period_s: 1\n" + header + rows), "g.csv",
                   "line 2: alpha", "given twice (first at line 1)");
  ExpectInputError(parse("# alpha: 2\n# period_s: 1\n# period_s: 1\n" + header + rows), "g.csv",
                   "line 3: period_s", "given twice (first at line 2)");
  ExpectInputError(parse("# alpha: 2\n# period: 1\n" + header + rows), "g.csv", "line 2: period",
                   "did you mean 'period_s'?");
  ExpectInputError(parse("# alpa: 2\n# period_s: 1\n" + header + rows), "g.csv", "line 1: alpa",
                   "did you mean 'alpha'?");
  // Stated behaviour: any other `# word: text` is a comment (an exported
  // table's "# CERTIFIED: ..." line among them).
  const GainTableFile f = ParseGainTableCsv(
      "# alpha: 2\n# period_s: 1\n# note: hand-made\n# CERTIFIED: yes\n" + header + rows, "g.csv",
      std::nullopt);
  EXPECT_EQ(f.table.alpha, 2.0);
  EXPECT_EQ(f.table.period_s, 1.0);
}

TEST(ScheduleIo, CsvNumbersADoubleCannotHoldSaySo) {
  const std::string head = "# alpha: 2\n# period_s: 1\nt,H11,H22,H33,D11,D22,D33,K11,K22,K33\n";
  auto parse = [](const std::string& text) {
    return [text] { ParseGainTableCsv(text, "g.csv", std::nullopt); };
  };
  ExpectInputError(parse(head + "0,1e-400,1,1,2,2,2,3,3,3\n"), "g.csv", "line 4, column H11",
                   "underflows a double");
  ExpectInputError(parse(head + "0,1,1,1,2,2,2,1e400,3,3\n"), "g.csv", "line 4, column K11",
                   "out of the range of a double");
  ExpectInputError(parse("# alpha: 1e-400\n" + head), "g.csv", "line 1: alpha",
                   "underflows a double");
}

TEST(ScheduleIo, CsvRowsBeyondTheLimitAreRefusedWhileReading) {
  std::string text = "# alpha: 2\n# period_s: 1e9\nt,H11,H22,H33,D11,D22,D33,K11,K22,K33\n";
  for (int i = 0; i <= limits::kMaxGainTableRows; ++i) {
    text += std::to_string(i) + ",1,1,1,2,2,2,3,3,3\n";
  }
  ExpectInputError([&] { ParseGainTableCsv(text, "g.csv", std::nullopt); }, "g.csv",
                   "line " + std::to_string(limits::kMaxGainTableRows + 4),
                   "the limit of a gain table");
}

TEST(ScheduleIo, YamlHarmonicsBeyondTheLimitAreRefused) {
  std::string text =
      "period_s: 1\nalpha: 2\nH: {constant: [1, 1, 1]}\nD: {constant: [1, 1, 1]}\n"
      "K:\n  constant: [1, 1, 1]\n  sin:\n";
  for (int k = 0; k <= limits::kMaxScheduleHarmonics; ++k) text += "    - [0, 0, 0]\n";
  ExpectInputError([&] { ParseYaml(text); }, "x.yaml", "K.sin",
                   "beyond the limit of " + std::to_string(limits::kMaxScheduleHarmonics));
}

}  // namespace
}  // namespace vic::io
