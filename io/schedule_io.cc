#include "vic/io/schedule_io.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "schedule_text.h"
#include "vic/io/input_error.h"
#include "vic/io/input_file.h"
#include "vic/io/leg_yaml.h"
#include "vic/io/scenario_yaml.h"
#include "vic/limits.h"
#include "vic/numerics.h"
#include "vic/output/write_file.h"

namespace vic::io {
namespace internal {

const char* const kMatrixNames[3] = {"H", "D", "K"};

bool AllDiagonal(const FourierMatrixSeries<double>& a) {
  bool d = IsDiagonal(a.constant);
  for (int k = 0; k < a.harmonics(); ++k) {
    d = d && IsDiagonal(a.cos_coeff[k]) && IsDiagonal(a.sin_coeff[k]);
  }
  return d;
}

void WriteComment(std::ostream& o, const std::string& comment) {
  if (comment.empty()) return;
  std::istringstream lines(comment);
  std::string line;
  while (std::getline(lines, line)) o << "# " << line << "\n";
}

}  // namespace internal

namespace {

// Asymmetry tolerated in a full coefficient of a schedule file, entry by
// entry, relative to its largest entry: hand-written files are exact,
// exported ones carry at most print round-off (17 digits). Stricter than the
// library's kSymmetryRelTol, so the reader names the offending entry before
// IsValidSchedule could object.
constexpr double kFileSymmetryRelTol = 1e-12;

using internal::AllDiagonal;
using internal::kMatrixNames;
using internal::WriteComment;

const char* const kMatrixUnits[3] = {"kg", "N s/m", "N/m"};

// ---------------------------------------------------------------------------
// YAML

const char* const kCoefficientExpected =
    "expected a list of 3 numbers (diagonal) or a 3x3 list of rows (full symmetric)";

Matrix3d ReadCoefficient(const YamlNode& node, const std::string& unit, const std::string& suffix) {
  if (node.IsSequence() && node.node().size() == 3) {
    const std::vector<YamlNode> e = node.Elements();
    const bool numbers = e[0].IsScalar() && e[1].IsScalar() && e[2].IsScalar();
    const bool rows = e[0].IsSequence() && e[1].IsSequence() && e[2].IsSequence();
    if (numbers)
      return Vector3d(e[0].Number(unit), e[1].Number(unit), e[2].Number(unit)).asDiagonal();
    if (rows) {
      const Matrix3d M = node.Matrix3(unit);
      const double tol = kFileSymmetryRelTol * M.cwiseAbs().maxCoeff();
      for (int i = 0; i < 3; ++i) {
        for (int j = i + 1; j < 3; ++j) {
          if (std::abs(M(i, j) - M(j, i)) > tol) {
            std::ostringstream m;
            m << "expected a symmetric matrix" << suffix << ", but row " << i + 1 << " column "
              << j + 1 << " = " << FormatYamlNumber(M(i, j)) << " and row " << j + 1 << " column "
              << i + 1 << " = " << FormatYamlNumber(M(j, i));
            node.Fail(m.str());
          }
        }
      }
      return 0.5 * (M + M.transpose());
    }
  }
  const std::string got = node.IsScalar() ? "a single value " + node.Describe() : node.Describe();
  node.Fail(std::string(kCoefficientExpected) + suffix + ", got " + got);
}

std::vector<Matrix3d> ReadCoefficientList(const YamlNode& node, const std::string& unit) {
  // The common slip: one coefficient where a list of them is expected.
  if (node.IsSequence() && node.node().size() == 3) {
    bool all_numbers = true;
    for (std::size_t i = 0; i < node.node().size(); ++i) {
      all_numbers = all_numbers && node.node()[i].IsScalar();
    }
    if (all_numbers) {
      node.Fail(
          "expected a list of coefficients, one per harmonic (e.g. [[0.01, 0.01, 0.01]] "
          "for harmonic 1 only), got a list of numbers");
    }
  }
  if (node.IsSequence() &&
      node.node().size() > static_cast<std::size_t>(limits::kMaxScheduleHarmonics)) {
    node.Fail(std::to_string(node.node().size()) + " harmonics, beyond the limit of " +
              std::to_string(limits::kMaxScheduleHarmonics) +
              " (each evaluation of a condition is a pass over them; src/vic/limits.h)");
  }
  std::vector<Matrix3d> out;
  const std::vector<YamlNode> e = node.Elements();
  for (std::size_t i = 0; i < e.size(); ++i) {
    out.push_back(ReadCoefficient(e[i], unit, " (harmonic " + std::to_string(i + 1) + ")"));
  }
  return out;
}

FourierMatrixSeries<double> ReadSeries(const YamlNode& node, const std::string& unit) {
  node.CheckKeys({"constant", "cos", "sin"});
  FourierMatrixSeries<double> a;
  a.constant = ReadCoefficient(node.Required("constant"), unit, "");
  if (const auto c = node.Optional("cos")) a.cos_coeff = ReadCoefficientList(*c, unit);
  if (const auto s = node.Optional("sin")) a.sin_coeff = ReadCoefficientList(*s, unit);
  const std::size_t n = std::max(a.cos_coeff.size(), a.sin_coeff.size());
  a.cos_coeff.resize(n, Matrix3d::Zero());
  a.sin_coeff.resize(n, Matrix3d::Zero());
  return a;
}

std::string FlowCoefficient(const Matrix3d& A, bool diagonal) {
  std::ostringstream o;
  if (diagonal) {
    o << "[" << FormatYamlNumber(A(0, 0)) << ", " << FormatYamlNumber(A(1, 1)) << ", "
      << FormatYamlNumber(A(2, 2)) << "]";
    return o.str();
  }
  o << "[";
  for (int i = 0; i < 3; ++i) {
    o << (i ? ", " : "") << "[" << FormatYamlNumber(A(i, 0)) << ", " << FormatYamlNumber(A(i, 1))
      << ", " << FormatYamlNumber(A(i, 2)) << "]";
  }
  o << "]";
  return o.str();
}

}  // namespace

namespace {

// The fields of a schedule map; the caller checks the keys.
ImpedanceSchedule ReadScheduleFields(const YamlNode& node) {
  ImpedanceSchedule s;
  const auto period = node.Optional("period_s");
  const auto omega = node.Optional("omega_rad_per_s");
  if (period && omega) {
    omega->Fail("give either period_s or omega_rad_per_s, not both");
  } else if (period) {
    s.omega_rad_per_s = 2.0 * M_PI / period->Positive("s");
  } else if (omega) {
    s.omega_rad_per_s = omega->Positive("rad/s");
  } else {
    node.Fail("missing the base frequency: give period_s (s) or omega_rad_per_s (rad/s)");
  }
  const YamlNode alpha = node.Required("alpha");
  s.alpha = alpha.Number("1/s");
  if (std::abs(s.alpha) > limits::kMaxAlpha_per_s) {
    alpha.Fail("alpha = " + FormatYamlNumber(s.alpha) + " 1/s, beyond the limit of " +
               FormatYamlNumber(limits::kMaxAlpha_per_s) + " in magnitude (src/vic/limits.h)");
  }
  s.H = ReadSeries(node.Required("H"), kMatrixUnits[0]);
  s.D = ReadSeries(node.Required("D"), kMatrixUnits[1]);
  s.K = ReadSeries(node.Required("K"), kMatrixUnits[2]);
  std::string error;
  if (!IsValidSchedule(s, &error)) node.Fail(error);
  return s;
}

// Written before each line of an inline block.
std::string Indented(const std::string& text, const std::string& indent) {
  std::string out;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    out += indent + text.substr(begin, end - begin) + "\n";
    begin = end + 1;
  }
  return out;
}

}  // namespace

ImpedanceSchedule ReadSchedule(const YamlNode& node) {
  node.CheckKeys({"period_s", "omega_rad_per_s", "alpha", "H", "D", "K"});
  return ReadScheduleFields(node);
}

ScheduleFile LoadScheduleFile(const std::string& path) {
  const YamlNode root = YamlNode::LoadFile(path);
  root.CheckKeys({"period_s", "omega_rad_per_s", "alpha", "H", "D", "K", "certified_for"});
  ScheduleFile f;
  f.schedule = ReadScheduleFields(root);
  if (const auto c = root.Optional("certified_for")) {
    c->CheckKeys({"leg", "gait"});
    f.leg = ReadLeg(c->Required("leg"));
    f.gait = ReadGait(c->Required("gait"));
  }
  return f;
}

ImpedanceSchedule LoadScheduleYaml(const std::string& path) {
  return LoadScheduleFile(path).schedule;
}

std::string CertifiedForYaml(const LegModel& leg, const GaitParameters& g) {
  std::ostringstream o;
  // The leg file format holds the paper's chain without rotor inertia; any
  // other leg (a general chain from a URDF, or armature) cannot be written
  // inline yet, and a leg written without what makes it is worse than none.
  bool armature = false;
  for (const JointModel& j : leg.joint) armature = armature || j.armature_kgm2 != 0.0;
  if (!leg.chain.paper || armature) {
    o << "# This schedule does not carry the leg it was certified for ('" << leg.name
      << "': a general chain or rotor inertia, which the leg file format does not hold):\n"
         "# check it with `vic verify --problem FILE` or `--leg`, `--gait`.\n";
    return o.str();
  }
  o << "# The leg and gait this schedule was certified for: `vic verify` and `vic export`\n"
       "# check it on them unless told otherwise.\n"
       "certified_for:\n  leg:\n"
    << Indented(LegToYaml(leg), "    ") << "  gait: {period_s: " << FormatYamlNumber(g.period_s)
    << ", swing_s: " << FormatYamlNumber(g.swing_s)
    << ", x_start_m: " << FormatYamlNumber(g.x_start_m)
    << ", x_end_m: " << FormatYamlNumber(g.x_end_m)
    << ", z_stance_m: " << FormatYamlNumber(g.z_stance_m)
    << ", height_m: " << FormatYamlNumber(g.height_m) << ", y_m: " << FormatYamlNumber(g.y_m)
    << ", stance: " << (g.stance == StanceMode::kHold ? "hold" : "return") << "}\n";
  return o.str();
}

std::string ScheduleToYaml(const ImpedanceSchedule& s, const std::string& comment) {
  std::ostringstream o;
  WriteComment(o, comment);
  o << "# VIC impedance schedule (docs/theory.md section 7):\n"
       "#   A(t) = A0 + sum_k ( Ac_k cos(k w t) + As_k sin(k w t) )\n"
       "# for A = H (kg), D (N s/m), K (N/m). A coefficient is [a, b, c] (diagonal) or a 3x3\n"
       "# list of rows (full symmetric); cos/sin list harmonics k = 1, 2, ...\n";
  o << "omega_rad_per_s: " << FormatYamlNumber(s.omega_rad_per_s) << "  # period "
    << FormatYamlNumber(s.period_s()) << " s\n";
  o << "alpha: " << FormatYamlNumber(s.alpha) << "  # 1/s\n";
  const FourierMatrixSeries<double>* series[3] = {&s.H, &s.D, &s.K};
  for (int j = 0; j < 3; ++j) {
    const FourierMatrixSeries<double>& a = *series[j];
    const bool diagonal = AllDiagonal(a);
    o << kMatrixNames[j] << ":  # " << kMatrixUnits[j] << (diagonal ? "" : ", full") << "\n";
    o << "  constant: " << FlowCoefficient(a.constant, diagonal) << "\n";
    if (a.harmonics() == 0) continue;
    o << "  cos:\n";
    for (const Matrix3d& c : a.cos_coeff) o << "    - " << FlowCoefficient(c, diagonal) << "\n";
    o << "  sin:\n";
    for (const Matrix3d& c : a.sin_coeff) o << "    - " << FlowCoefficient(c, diagonal) << "\n";
  }
  return o.str();
}

void WriteScheduleYaml(const std::string& path, const ImpedanceSchedule& s, bool overwrite,
                       const std::string& comment) {
  output::WriteFile(path, ScheduleToYaml(s, comment), overwrite);
}

}  // namespace vic::io
