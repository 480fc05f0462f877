// Tests of the leg YAML reader and writer (io/leg_yaml.h): every inertia
// form, attached bodies, the exact write/read round trip, and every bad
// input naming the file and the field and saying what was expected.

#include "vic/io/leg_yaml.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io_test_support.h"
#include "test_support.h"
#include "vic/io/input_error.h"
#include "vic/io/yaml_util.h"
#include "vic/leg_dynamics.h"

namespace vic::io {
namespace {

using vic::testing::Edit;
using vic::testing::ExpectInputError;
using vic::testing::ExpectSameLeg;
using vic::testing::kData;
using vic::testing::kValidLeg;
using vic::testing::LegFromText;
using vic::testing::ReadText;
using vic::testing::TempDir;
using vic::testing::WriteText;

TEST(LegYaml, PaperLegFileMatchesLibraryPaperLeg) {
  const LegModel file = LoadLegYaml(kData + "paper_leg.yaml");
  ExpectSameLeg(file, PaperLeg());
}

TEST(LegYaml, ReadsEveryInertiaFormAndTorqueLimits) {
  const LegModel leg = LegFromText(kValidLeg);
  EXPECT_EQ(leg.name, "test leg");
  EXPECT_EQ(leg.link[0].com_m, Vector3d(0.01, -0.05, 0.0));
  EXPECT_EQ(leg.link[0].inertia_kgm2(0, 1), 3.0e-4);
  EXPECT_EQ(leg.link[0].inertia_kgm2(1, 0), 3.0e-4);
  EXPECT_EQ(leg.link[0].inertia_kgm2(1, 2), 2.0e-4);
  EXPECT_EQ(leg.link[0].inertia_kgm2(2, 1), 2.0e-4);
  EXPECT_EQ(leg.link[1].inertia_kgm2(0, 1), 1.0e-5);
  EXPECT_EQ(leg.link[2].inertia_kgm2(0, 2), 1.0e-5);
  EXPECT_EQ(leg.link[2].inertia_kgm2(2, 0), 1.0e-5);
  EXPECT_EQ(leg.torque_limit_Nm[0], 30.0);
  EXPECT_TRUE(std::isinf(leg.torque_limit_Nm[2]));
}

TEST(LegYaml, OmittedCentreAndInertiaAreTheSlenderRod) {
  const LegModel leg = LegFromText(R"(links:
  hip: {length_m: 0.1, mass_kg: 1.2}
  thigh: {length_m: 0.25, mass_kg: 0.7}
  calf: {length_m: 0.3, mass_kg: 0.3}
)",
                                   "dir/my_leg.yaml");
  const LegModel rods = SlenderRodLeg({0.1, 0.25, 0.3}, {1.2, 0.7, 0.3});
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(leg.link[i].com_m, rods.link[i].com_m);
    EXPECT_EQ(leg.link[i].inertia_kgm2, rods.link[i].inertia_kgm2);
    EXPECT_TRUE(std::isinf(leg.torque_limit_Nm[i]));
  }
  // Unnamed leg in a file: named after the file.
  EXPECT_EQ(leg.name, "my_leg");
}

TEST(LegYaml, AttachedBodiesMergeByParallelAxisTheorem) {
  // Two halves of a uniform rod, each a rod of half the length: merged they
  // must be the whole rod (centre at l/2, inertia m l^2/12 across it).
  const double l = 0.3, m = 0.8;
  const double half_I = (m / 2) * (l / 2) * (l / 2) / 12.0;
  std::ostringstream text;
  text.precision(17);
  text << "links:\n"
       << "  hip: {length_m: 0.1, mass_kg: 1.0}\n"
       << "  thigh: {length_m: 0.2, mass_kg: 0.5}\n"
       << "  calf:\n    length_m: " << l << "\n    mass_kg: " << m / 2 << "\n"
       << "    com_m: [0, 0, " << -l / 4 << "]\n"
       << "    inertia_kgm2: [" << half_I << ", 0, 0, " << half_I << ", 0, 0]\n"
       << "    attached_bodies:\n"
       << "      - {name: lower half, mass_kg: " << m / 2 << ", com_m: [0, 0, " << -3 * l / 4
       << "], inertia_kgm2: [" << half_I << ", 0, 0, " << half_I << ", 0, 0]}\n";
  const LegModel leg = LegFromText(text.str());
  const Matrix3d rod = SlenderRodInertia(m, l, 2);
  // A few roundings of the parallel-axis sums, each of order 1e-16 relative.
  constexpr double kMergeTol = 1e-15;
  EXPECT_NEAR(leg.link[2].mass_kg, m, kMergeTol);
  EXPECT_NEAR((leg.link[2].com_m - Vector3d(0, 0, -l / 2)).norm(), 0.0, kMergeTol);
  EXPECT_NEAR((leg.link[2].inertia_kgm2 - rod).norm(), 0.0, kMergeTol * rod.norm());
}

// The Go1 leg as it was written by hand from the URDF's figures, mirrored
// x -> -x onto the paper chain's knee branch (kept to check the URDF
// reader against, urdf_leg_test.cpp).
const std::string kHandMadeGo1 = std::string(VIC_SOURCE_DIR) + "/tests/data/go1_leg_handmade.yaml";

TEST(LegYaml, Go1LegIsUnitreesFiguresWithRotorsAndFootMerged) {
  const LegModel leg = LoadLegYaml(kHandMadeGo1);
  std::string why;
  EXPECT_TRUE(leg.IsValid(&why)) << why;
  EXPECT_EQ(leg.chain.segment_length_m[0], 0.08);
  EXPECT_EQ(leg.chain.segment_length_m[1], 0.213);
  EXPECT_EQ(leg.chain.segment_length_m[2], 0.213);
  // hip + thigh rotor, thigh + knee rotor, calf + foot.
  constexpr double kSumTol = 1e-15;
  EXPECT_NEAR(leg.link[0].mass_kg, 0.591 + 0.089, kSumTol);
  EXPECT_NEAR(leg.link[1].mass_kg, 0.92 + 0.089, kSumTol);
  EXPECT_NEAR(leg.link[2].mass_kg, 0.135862 + 0.06, kSumTol);
  EXPECT_EQ(leg.torque_limit_Nm[0], 23.7);
  EXPECT_EQ(leg.torque_limit_Nm[2], 35.55);
  // The mirror x -> -x puts Go1's backward knee on our IK branch: a stance
  // pose of data/go1_ground.yaml gives a knee angle whose negative lies in
  // Go1's calf joint range [-2.818, -0.888] rad.
  Vector3d theta;
  ASSERT_TRUE(InverseKinematics(leg, Vector3d(0.0, -0.08, -0.32), &theta, &why)) << why;
  EXPECT_GT(-theta[2], -2.818);
  EXPECT_LT(-theta[2], -0.888);
}

TEST(LegYaml, WriteThenReadIsExact) {
  TempDir dir("leg_roundtrip");
  LegModel knee_back = PaperLeg();
  knee_back.reference_posture_rad = Vector3d(0.0, 0.8, -1.6);
  for (const LegModel& leg :
       {LegFromText(kValidLeg), LoadLegYaml(kHandMadeGo1), PaperLeg(), knee_back}) {
    const std::string path = dir / "leg.yaml";
    WriteLegYaml(path, leg, /*overwrite=*/true, "written by io_test\nsecond comment line");
    const std::string text = ReadText(path);
    EXPECT_EQ(text.rfind("# written by io_test\n# second comment line\n", 0), 0u) << text;
    ExpectSameLeg(LoadLegYaml(path), leg);
  }
}

TEST(LegYaml, WriterRefusesToOverwrite) {
  TempDir dir("leg_overwrite");
  const std::string path = dir / "leg.yaml";
  WriteText(path, "precious\n");
  ExpectInputError([&] { WriteLegYaml(path, PaperLeg(), false); }, {path, "exists"},
                   "existing leg file");
  // A FileExistsError, to which the command line adds its --force; the
  // library names no flag.
  try {
    WriteLegYaml(path, PaperLeg(), false);
  } catch (const vic::io::FileExistsError& e) {
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadText(path), "precious\n");
  WriteLegYaml(path, PaperLeg(), true);
  ExpectSameLeg(LoadLegYaml(path), PaperLeg());
}

TEST(LegYaml, MalformedYamlGivesLineAndColumn) {
  ExpectInputError(
      [] { LegFromText("links:\n  hip: {length_m: 0.1, mass_kg: [1, 2\n", "bad.yaml"); },
      {"bad.yaml", "malformed YAML", "line"}, "unclosed flow sequence");
  ExpectInputError([] { LegFromText("links:\n  hip: 1\n   thigh: 2\n", "bad.yaml"); },
                   {"bad.yaml", "malformed YAML", "line 3"}, "bad indentation");
}

TEST(LegYaml, MissingFileAndEmptyDocument) {
  ExpectInputError([] { LoadLegYaml("/nonexistent/leg.yaml"); },
                   {"/nonexistent/leg.yaml", "no such file"}, "missing file");
  ExpectInputError([] { LegFromText("", "empty.yaml"); }, {"empty.yaml", "empty document"},
                   "empty file");
  ExpectInputError([] { LegFromText("- 1\n- 2\n", "list.yaml"); },
                   {"list.yaml", "expected a mapping"}, "a list at the root");
}

TEST(LegYaml, MissingFieldNamesItsPath) {
  ExpectInputError([] { LegFromText(Edit(kValidLeg, "    mass_kg: 0.3\n", ""), "leg.yaml"); },
                   {"leg.yaml", "links.calf.mass_kg", "missing field"}, "calf mass missing");
  ExpectInputError([] { LegFromText(Edit(kValidLeg, "    length_m: 0.25\n", ""), "leg.yaml"); },
                   {"leg.yaml", "links.thigh.length_m", "missing field"}, "thigh length missing");
  ExpectInputError([] { LegFromText("name: x\n", "leg.yaml"); },
                   {"leg.yaml", "links", "missing field"}, "no links");
  ExpectInputError([] { LegFromText(Edit(kValidLeg, "mass_kg: 0.3", "mass_kg:"), "leg.yaml"); },
                   {"links.calf.mass_kg", "missing value"}, "null mass");
}

TEST(LegYaml, NonPositiveValuesAreRejectedWithUnits) {
  ExpectInputError(
      [] { LegFromText(Edit(kValidLeg, "mass_kg: 0.3", "mass_kg: -1"), "leg.yaml"); },
      {"leg.yaml", "links.calf.mass_kg", "expected a number > 0 in kg", "got -1 (line 14"},
      "negative mass");
  ExpectInputError([] { LegFromText(Edit(kValidLeg, "mass_kg: 1.2", "mass_kg: 0"), "leg.yaml"); },
                   {"links.hip.mass_kg", "> 0 in kg", "got 0 ("}, "zero mass");
  ExpectInputError(
      [] { LegFromText(Edit(kValidLeg, "length_m: 0.25", "length_m: -0.25"), "leg.yaml"); },
      {"links.thigh.length_m", "> 0 in m"}, "negative length");
  ExpectInputError(
      [] { LegFromText(Edit(kValidLeg, "[30, 30, .inf]", "[30, 0, .inf]"), "leg.yaml"); },
      {"torque_limit_Nm[1]", "> 0 in N m"}, "zero torque limit");
  ExpectInputError(
      [] { LegFromText(Edit(kValidLeg, "mass_kg: 0.3", "mass_kg: .nan"), "leg.yaml"); },
      {"links.calf.mass_kg", "> 0 in kg"}, "NaN mass");
}

TEST(LegYaml, UnknownKeysAreRejectedWithSuggestion) {
  ExpectInputError(
      [] { LegFromText(Edit(kValidLeg, "mass_kg: 0.3", "mas_kg: 0.3"), "leg.yaml"); },
      {"leg.yaml", "links.calf.mas_kg", "unknown field 'mas_kg'", "did you mean 'mass_kg'?"},
      "misspelt mass");
  ExpectInputError([] { LegFromText(Edit(kValidLeg, "mass_kg: 0.3", "mass: 0.3"), "leg.yaml"); },
                   {"links.calf.mass", "did you mean 'mass_kg'?"}, "unit suffix left off");
  ExpectInputError([] { LegFromText(Edit(kValidLeg, "  calf:", "  shin:"), "leg.yaml"); },
                   {"links.shin", "unknown field 'shin'", "hip, thigh, calf"}, "unknown link");
  ExpectInputError(
      [] {
        LegFromText(Edit(kValidLeg, "torque_limit_Nm:", "gearing: 6\ntorque_limit_Nm:"), "l.yaml");
      },
      {"gearing", "unknown field", "allowed here: name, links, torque_limit_Nm"},
      "unknown top-level key, no close match");
  ExpectInputError(
      [] {
        LegFromText(Edit(kValidLeg, "    mass_kg: 0.3\n", "    mass_kg: 0.3\n    mass_kg: 0.4\n"),
                    "l.yaml");
      },
      {"links.calf.mass_kg", "field given twice"}, "duplicate key");
}

TEST(LegYaml, WrongTypesSayWhatWasExpected) {
  ExpectInputError(
      [] { LegFromText(Edit(kValidLeg, "mass_kg: 0.3", "mass_kg: heavy"), "leg.yaml"); },
      {"links.calf.mass_kg", "expected a number > 0 in kg", "got 'heavy'"}, "text for a number");
  ExpectInputError(
      [] { LegFromText(Edit(kValidLeg, "mass_kg: 0.3", "mass_kg: [0.3]"), "leg.yaml"); },
      {"links.calf.mass_kg", "got a list of 1"}, "list for a number");
  ExpectInputError(
      [] {
        LegFromText(Edit(kValidLeg, "com_m: [0.01, -0.05, 0.0]", "com_m: [0.01, -0.05]"), "l.yaml");
      },
      {"links.hip.com_m", "expected a list of 3 numbers in m", "got a list of 2"}, "short vector");
  ExpectInputError(
      [] {
        LegFromText(Edit(kValidLeg, "com_m: [0.01, -0.05, 0.0]", "com_m: [0.01, x, 0.0]"),
                    "l.yaml");
      },
      {"links.hip.com_m[1]", "expected a finite number in m", "got 'x'"}, "text in a vector");
  ExpectInputError(
      [] {
        LegFromText(Edit(kValidLeg, "[2.0e-3, 3.0e-4, -1.0e-4, 1.5e-3, 2.0e-4, 1.0e-3]", "[1, 2]"),
                    "l.yaml");
      },
      {"links.hip.inertia_kgm2", "6 numbers", "3x3"}, "inertia of 2 numbers");
  ExpectInputError([] { LegFromText("name: a\nlinks: 3\n", "l.yaml"); },
                   {"l.yaml: links:", "expected a mapping", "got 3 ("}, "links is a scalar");
}

TEST(LegYaml, InertiaMustBeSymmetricPositiveSemiDefinite) {
  ExpectInputError(
      [] {
        LegFromText(
            Edit(kValidLeg, "[[4.0e-3, 1.0e-5, 0], [1.0e-5,", "[[4.0e-3, 1.0e-5, 0], [2.0e-5,"),
            "l.yaml");
      },
      {"links.thigh.inertia_kgm2", "symmetric"}, "asymmetric 3x3");
  ExpectInputError([] { LegFromText(Edit(kValidLeg, "ixx: 2.0e-3", "ixx: -2.0e-3"), "l.yaml"); },
                   {"links.calf.inertia_kgm2", "positive semi-definite", "eigenvalue"},
                   "indefinite inertia");
  // An attached body is checked on its own: a PSD link must not mask it.
  ExpectInputError(
      [] {
        LegFromText(Edit(kValidLeg, "    mass_kg: 0.3\n",
                         "    mass_kg: 0.3\n    attached_bodies:\n      - {mass_kg: 0.1, "
                         "com_m: [0, 0, -0.3], inertia_kgm2: [-1e-6, 0, 0, 1e-6, 0, 1e-6]}\n"),
                    "l.yaml");
      },
      {"links.calf.attached_bodies[0].inertia_kgm2", "positive semi-definite"},
      "indefinite attached body");
}

// Physically impossible or out-of-range input (issue 9): principal moments
// breaking I_a + I_b >= I_c were accepted, and a length of 1e200 m was
// reported as "inertia_kgm2 has a non-finite entry".
TEST(LegYaml, InertiaMustBeOneARigidBodyCanHave) {
  ExpectInputError([] { LegFromText(Edit(kValidLeg, "izz: 1.0e-5}", "izz: 5.0e-3}"), "l.yaml"); },
                   {"l.yaml", "links.calf.inertia_kgm2", "I_a + I_b >= I_c", "line"},
                   "triangle inequality");
  LegModel leg = LegFromText(kValidLeg);
  leg.link[2].inertia_kgm2 = Vector3d(1e-3, 1e-3, 3e-3).asDiagonal();
  std::string why;
  EXPECT_FALSE(leg.IsValid(&why));
  EXPECT_NE(why.find("links.calf.inertia_kgm2"), std::string::npos) << why;
  EXPECT_NE(why.find("no rigid body"), std::string::npos) << why;
  // A slender rod (0, I, I) is the boundary case and holds.
  EXPECT_TRUE(PaperLeg().IsValid(&why)) << why;
}

TEST(LegYaml, AnOverflowingLengthIsOutOfRangeAtItsField) {
  ExpectInputError(
      [] {
        LegFromText(Edit(kValidLeg, "    length_m: 0.3\n", "    length_m: 1e200\n"), "l.yaml");
      },
      {"l.yaml", "links.calf.length_m", "out of range", "overflows"}, "length 1e200");
}

}  // namespace
}  // namespace vic::io
