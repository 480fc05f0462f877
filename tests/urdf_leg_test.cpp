// Tests of the URDF leg reader (io/vic/io/urdf_leg.h): Unitree Go1's
// published description against the leg written by hand from its figures,
// the mirrored front-left and front-right legs, a variant whose chain is
// not the paper's, the merged bodies, placeholder limits, the leg-file
// reference, and every kind of bad input, each named in its error.

#include "vic/io/urdf_leg.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>

#include "io_test_support.h"
#include "test_support.h"
#include "vic/io/leg_yaml.h"
#include "vic/leg_dynamics.h"

namespace vic {
namespace {

using io::LoadUrdfLeg;
using io::ReadUrdfLeg;
using io::UrdfLegOptions;
using io::UrdfLegReport;
using testing::ExpectInputError;

const std::string kGo1 = std::string(VIC_SOURCE_DIR) + "/data/robots/go1/go1.urdf";
const std::string kHandMadeGo1 = std::string(VIC_SOURCE_DIR) + "/tests/data/go1_leg_handmade.yaml";

// Round-off of the merge sums and of two different dynamics code paths:
// a few ulps of each entry; 1e-12 relative, as the issue asks.
constexpr double kSameRelTol = 1e-12;
constexpr int kSamples = 200;

UrdfLegOptions Foot(const std::string& link) {
  UrdfLegOptions o;
  o.foot_link = link;
  return o;
}

std::string Go1Text() { return testing::ReadText(kGo1); }

// `text` with the first `from` after `after` replaced by `to` (the test
// fails if either is missing, so an edit cannot silently do nothing).
std::string Edit(const std::string& text, const std::string& after, const std::string& from,
                 const std::string& to) {
  const std::size_t a = text.find(after);
  EXPECT_NE(a, std::string::npos) << after;
  const std::size_t f = text.find(from, a);
  EXPECT_NE(f, std::string::npos) << from;
  if (a == std::string::npos || f == std::string::npos) return text;
  return text.substr(0, f) + to + text.substr(f + from.size());
}

double RelativeError(const Matrix3d& a, const Matrix3d& b) { return (a - b).norm() / b.norm(); }

Vector3d RandomTheta(std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  return Vector3d(0.5 * u(*rng), u(*rng), u(*rng));
}

TEST(UrdfLeg, Go1FrontRightIsTheHandMadeLegUnderTheMirror) {
  UrdfLegReport report;
  const LegModel urdf = LoadUrdfLeg(kGo1, Foot("FR_foot"), &report);
  const LegModel hand = io::LoadLegYaml(kHandMadeGo1);
  // The merged masses the hand-made file states: hip + thigh rotor, thigh +
  // knee rotor, calf + foot.
  EXPECT_NEAR(urdf.link[0].mass_kg, 0.680, 1e-15);
  EXPECT_NEAR(urdf.link[1].mass_kg, 1.009, 1e-15);
  EXPECT_NEAR(urdf.link[2].mass_kg, 0.195862, 1e-15);
  EXPECT_TRUE(urdf.chain.paper) << "FR's chain has the paper's shape";
  EXPECT_EQ(urdf.torque_limit_Nm, hand.torque_limit_Nm);
  // The hand-made leg is mirrored x -> -x: its angles are (t1, -t2, -t3),
  // its M is P M P with P = diag(1, -1, -1), its foot x negated.
  const Matrix3d P = Vector3d(1.0, -1.0, -1.0).asDiagonal();
  const Matrix3d X = Vector3d(-1.0, 1.0, 1.0).asDiagonal();
  std::mt19937 rng(3);
  for (int n = 0; n < kSamples; ++n) {
    const Vector3d theta = RandomTheta(&rng);
    const Vector3d mirrored = P * theta;
    const Matrix3d M = JointInertia(urdf, theta);
    EXPECT_LE(RelativeError(P * M * P, JointInertia(hand, mirrored)), kSameRelTol)
        << theta.transpose();
    const Vector3d G = GravityTorque(urdf, theta), G_hand = GravityTorque(hand, mirrored);
    EXPECT_LE((P * G - G_hand).norm(), kSameRelTol * G_hand.norm()) << theta.transpose();
    EXPECT_LE((X * ForwardKinematics(urdf, theta) - ForwardKinematics(hand, mirrored)).norm(),
              kSameRelTol);
  }
}

// data/robots/paper/paper_leg.urdf is the paper's Table 1 leg: read from
// the URDF it is the library's PaperLeg() entry by entry (the slender-rod
// inertias are printed to 17 digits, so they read back to the last bit),
// its chain is the paper's shape (the fast path), and its joints are
// unlimited, as the paper's are.
TEST(UrdfLeg, PaperLegUrdfIsTheLibrarysPaperLeg) {
  UrdfLegReport report;
  const LegModel urdf = LoadUrdfLeg(
      std::string(VIC_SOURCE_DIR) + "/data/robots/paper/paper_leg.urdf", Foot("foot"), &report);
  const LegModel paper = PaperLeg();
  EXPECT_TRUE(urdf.chain.paper);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(urdf.joint[i].name, paper.joint[i].name) << "joint " << i + 1;
    EXPECT_EQ(urdf.joint[i].axis, paper.joint[i].axis) << "joint " << i + 1;
    EXPECT_EQ(urdf.joint[i].origin_xyz_m, paper.joint[i].origin_xyz_m) << "joint " << i + 1;
    EXPECT_EQ(urdf.chain.segment_length_m[i], paper.chain.segment_length_m[i]) << "link " << i;
    EXPECT_EQ(urdf.link[i].mass_kg, paper.link[i].mass_kg) << "link " << i;
    EXPECT_EQ(urdf.link[i].com_m, paper.link[i].com_m) << "link " << i;
    EXPECT_LE(RelativeError(urdf.link[i].inertia_kgm2, paper.link[i].inertia_kgm2), 1e-15)
        << "link " << i;
    EXPECT_FALSE(std::isfinite(urdf.torque_limit_Nm[i])) << "joint " << i + 1;
  }
  EXPECT_EQ(urdf.foot_m, paper.foot_m);
  std::mt19937 rng(11);
  for (int n = 0; n < kSamples; ++n) {
    const Vector3d theta = RandomTheta(&rng);
    EXPECT_LE(RelativeError(JointInertia(urdf, theta), JointInertia(paper, theta)), kSameRelTol)
        << theta.transpose();
    const Vector3d G = GravityTorque(urdf, theta), G_paper = GravityTorque(paper, theta);
    EXPECT_LE((G - G_paper).norm(), kSameRelTol * G_paper.norm()) << theta.transpose();
    EXPECT_LE((ForwardKinematics(urdf, theta) - ForwardKinematics(paper, theta)).norm(),
              kSameRelTol);
  }
}

TEST(UrdfLeg, Go1ReportNamesTheChainAndTheMergedBodies) {
  UrdfLegReport report;
  const LegModel leg = LoadUrdfLeg(kGo1, Foot("FR_foot"), &report);
  EXPECT_EQ(leg.frame_name, "trunk");
  EXPECT_EQ(leg.frame_offset_m, Vector3d(0.1881, -0.04675, 0.0));
  EXPECT_EQ(leg.joint[0].name, "FR_hip_joint");
  EXPECT_EQ(leg.joint[1].name, "FR_thigh_joint");
  EXPECT_EQ(leg.joint[2].name, "FR_calf_joint");
  EXPECT_EQ(leg.joint[2].lower_rad, -2.818);
  EXPECT_EQ(leg.joint[2].upper_rad, -0.888);
  EXPECT_EQ(leg.foot_m, Vector3d(0.0, 0.0, -0.213));
  const char* const merged[3][2] = {
      {"FR_hip", "FR_thigh_rotor"}, {"FR_thigh", "FR_calf_rotor"}, {"FR_calf", "FR_foot"}};
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(report.bodies[i].size(), 2u) << i;
    EXPECT_EQ(report.bodies[i][0].link, merged[i][0]);
    EXPECT_EQ(report.bodies[i][1].link, merged[i][1]);
  }
  EXPECT_TRUE(report.notes.empty());
  // The reference posture: the zero pose inside the limits (the calf's
  // zero is outside [-2.818, -0.888]).
  EXPECT_EQ(leg.reference_posture_rad, Vector3d(0.0, 0.0, -0.888));
}

TEST(UrdfLeg, Go1FrontLeftAndFrontRightAreAMirroredPair) {
  const LegModel fr = LoadUrdfLeg(kGo1, Foot("FR_foot"));
  LegModel fl = LoadUrdfLeg(kGo1, Foot("FL_foot"));
  EXPECT_TRUE(fr.chain.paper);
  EXPECT_FALSE(fl.chain.paper) << "FL's thigh joint is at +y: the general chain";
  EXPECT_EQ(fl.chain.aligned_axis, (std::array<int, 3>{0, 1, 1}))
      << "axes x, y, y and unrotated joint frames: the general chain's turns about coordinate axes";
  // Unitree's file mirrors every body but the calf, which both legs share
  // as written (centre of mass at y = +0.001408 m in both): mirror FL's
  // merged calf (the foot on it is symmetric) to make the pair exact.
  LinkInertia& calf = fl.link[2];
  EXPECT_EQ(calf.com_m.y(), fr.link[2].com_m.y());
  calf.com_m.y() = -calf.com_m.y();
  const Matrix3d Sy = Vector3d(1.0, -1.0, 1.0).asDiagonal();
  calf.inertia_kgm2 = Sy * calf.inertia_kgm2 * Sy;
  // Mirror y -> -y: the roll angle changes sign, the pitch angles do not.
  const Matrix3d S = Vector3d(-1.0, 1.0, 1.0).asDiagonal();
  const Matrix3d Y = Vector3d(1.0, -1.0, 1.0).asDiagonal();
  std::mt19937 rng(5);
  for (int n = 0; n < kSamples; ++n) {
    const Vector3d theta = RandomTheta(&rng), thetad = RandomTheta(&rng);
    DynamicsTerms<double> l, r;
    EvaluateDynamics(fl, theta, thetad, &l);
    EvaluateDynamics(fr, Vector3d(S * theta), Vector3d(S * thetad), &r);
    EXPECT_LE(RelativeError(l.M, S * r.M * S), kSameRelTol) << theta.transpose();
    EXPECT_LE((l.coriolis + l.gravity - S * (r.coriolis + r.gravity)).norm(),
              kSameRelTol * (r.coriolis + r.gravity).norm());
    EXPECT_LE((l.foot_H - Y * r.foot_H).norm(), kSameRelTol);
    EXPECT_LE(RelativeError(l.J, Y * r.J * S), kSameRelTol);
  }
}

// The test-only variant: the thigh joint 0.02 m ahead of the roll axis and
// the foot 0.03 m forward of the calf's axis.
std::string OffsetGo1Text() {
  std::string t = Edit(Go1Text(), "<joint name=\"FR_thigh_joint\"", "xyz=\"0 -0.08 0\"",
                       "xyz=\"0.02 -0.08 0\"");
  return Edit(t, "<joint name=\"FR_foot_fixed\"", "xyz=\"0 0 -0.213\"", "xyz=\"0.03 0 -0.213\"");
}

TEST(UrdfLeg, OffsetVariantIsAGeneralChainWithTheOffsets) {
  UrdfLegOptions options = Foot("FR_foot");
  options.reference_posture_rad = Vector3d(0.0, 0.9, -1.8);
  const LegModel leg = ReadUrdfLeg(OffsetGo1Text(), "offset.urdf", options);
  EXPECT_FALSE(leg.chain.paper);
  EXPECT_EQ(leg.joint[1].origin_xyz_m, Vector3d(0.02, -0.08, 0.0));
  EXPECT_EQ(leg.foot_m, Vector3d(0.03, 0.0, -0.213));
  EXPECT_LE(
      (ForwardKinematics(leg, Vector3d(Vector3d::Zero())) - Vector3d(0.05, -0.08, -0.426)).norm(),
      1e-15);
  // The foot Jacobian moves with the offsets: at the zero pose, the calf
  // turning about y moves the foot 0.213 m forward and 0.03 m down per rad.
  const Matrix3d J = FootJacobian(leg, Vector3d(Vector3d::Zero()));
  EXPECT_LE((J.col(2) - Vector3d(-0.213, 0.0, -0.03)).norm(), 1e-15);
  // Inverse kinematics keeps the reference posture's branch.
  const Vector3d theta(0.1, 0.8, -1.6);
  Vector3d ik;
  std::string why;
  ASSERT_TRUE(InverseKinematics(leg, ForwardKinematics(leg, theta), &ik, &why)) << why;
  EXPECT_LE((ik - theta).norm(), 1e-9);
}

TEST(UrdfLeg, ContactOffsetArmatureAndReferenceAreTaken) {
  UrdfLegOptions options = Foot("FR_foot");
  options.contact_offset_m = Vector3d(0.0, 0.0, -0.02);
  options.armature_kgm2 = {0.004, 0.004, 0.009};
  const LegModel leg = LoadUrdfLeg(kGo1, options);
  EXPECT_LE((leg.foot_m - Vector3d(0.0, 0.0, -0.233)).norm(), 1e-16);
  const LegModel bare = LoadUrdfLeg(kGo1, Foot("FR_foot"));
  const Vector3d theta(0.1, 0.9, -1.8);
  const Matrix3d dM = JointInertia(leg, theta) - JointInertia(bare, theta);
  // The foot point moved, the masses did not: M is the same but for the
  // armature on its diagonal.
  EXPECT_LE((dM - Vector3d(0.004, 0.004, 0.009).asDiagonal().toDenseMatrix()).norm(), 1e-15);
}

TEST(UrdfLeg, LegFileReferenceResolvesBesideTheFile) {
  testing::TempDir dir("urdf_ref");
  const std::string robots = dir / "robots";
  std::filesystem::create_directories(robots);
  testing::WriteText(robots + "/go1.urdf", Go1Text());
  testing::WriteText(dir / "leg.yaml",
                     "urdf: robots/go1.urdf\nfoot_link: FL_foot\n"
                     "gear_ratio: [6, 6, 9]\nrotor_inertia_kgm2: [1.0e-4, 1.0e-4, 1.0e-4]\n"
                     "reference_posture_rad: [0, 0.9, -1.8]\n");
  const LegModel leg = io::LoadLegYaml(dir / "leg.yaml");
  EXPECT_EQ(leg.joint[0].name, "FL_hip_joint");
  EXPECT_NEAR(leg.joint[0].armature_kgm2, 36e-4, 1e-18);
  EXPECT_NEAR(leg.joint[2].armature_kgm2, 81e-4, 1e-18);
  EXPECT_EQ(leg.reference_posture_rad, Vector3d(0.0, 0.9, -1.8));
  // The shipped Go1 leg file, and the command line's form.
  EXPECT_EQ(io::LoadLegYaml(testing::kData + "go1_leg.yaml").joint[2].name, "FR_calf_joint");
  EXPECT_EQ(io::LoadLeg(kGo1, "FL_foot").joint[2].name, "FL_calf_joint");
  // A reference to no file names the field and where it looked.
  testing::WriteText(dir / "bad.yaml", "urdf: nowhere.urdf\nfoot_link: FL_foot\n");
  ExpectInputError([&] { io::LoadLegYaml(dir / "bad.yaml"); },
                   {"bad.yaml", "urdf", "no such file", "nowhere.urdf"}, "missing URDF");
}

TEST(UrdfLeg, PlaceholderLimitsAreReportedNotUsed) {
  std::string t = Edit(Go1Text(), "<joint name=\"FR_calf_joint\"",
                       "effort=\"35.55\" lower=\"-2.818\" upper=\"-0.888\"",
                       "effort=\"1000\" lower=\"-10\" upper=\"10\"");
  UrdfLegReport report;
  const LegModel leg = ReadUrdfLeg(t, "solo_like.urdf", Foot("FR_foot"), &report);
  EXPECT_TRUE(std::isinf(leg.torque_limit_Nm[2]));
  EXPECT_TRUE(std::isinf(leg.joint[2].upper_rad));
  ASSERT_EQ(report.notes.size(), 2u);
  for (const std::string& note : report.notes) {
    EXPECT_NE(note.find("FR_calf_joint"), std::string::npos) << note;
    EXPECT_NE(note.find("placeholder"), std::string::npos) << note;
  }
}

// A continuous joint's <limit> carries effort and velocity (URDF ignores
// lower and upper there): the effort is its torque limit, and the joint
// keeps no position range.
TEST(UrdfLeg, AContinuousJointsEffortIsItsTorqueLimit) {
  const std::string t =
      Edit(Go1Text(), "<joint name=\"FR_calf_joint\"", "type=\"revolute\"", "type=\"continuous\"");
  UrdfLegReport report;
  const LegModel leg = ReadUrdfLeg(t, "continuous_knee.urdf", Foot("FR_foot"), &report);
  EXPECT_EQ(leg.torque_limit_Nm[2], 35.55);
  EXPECT_EQ(report.effort_Nm[2], 35.55);
  EXPECT_TRUE(std::isinf(leg.joint[2].lower_rad));
  EXPECT_TRUE(std::isinf(leg.joint[2].upper_rad));
  EXPECT_TRUE(report.notes.empty()) << report.notes.front();
  // Without a <limit>, a continuous joint has no torque limit, and no note.
  const std::string bare = Edit(t, "<joint name=\"FR_calf_joint\"",
                                "<limit effort=\"35.55\" lower=\"-2.818\" upper=\"-0.888\" "
                                "velocity=\"20.06\"/>",
                                "");
  const LegModel unlimited = ReadUrdfLeg(bare, "bare_knee.urdf", Foot("FR_foot"), &report);
  EXPECT_TRUE(std::isinf(unlimited.torque_limit_Nm[2]));
}

TEST(UrdfLeg, LinkWithoutInertialIsMassless) {
  std::string t = Go1Text();
  const std::size_t link = t.find("<link name=\"FR_foot\">");
  const std::size_t a = t.find("<inertial>", link), b = t.find("</inertial>", link);
  ASSERT_LT(a, b);
  t.erase(a, b + std::string("</inertial>").size() - a);
  UrdfLegReport report;
  const LegModel leg = ReadUrdfLeg(t, "no_foot_mass.urdf", Foot("FR_foot"), &report);
  EXPECT_NEAR(leg.link[2].mass_kg, 0.135862, 1e-15);
  ASSERT_EQ(report.bodies[2].size(), 2u);
  EXPECT_FALSE(report.bodies[2][1].has_inertial);
}

// ---------------------------------------------------------------------------
// Bad input: each error names the file, the URDF element and what was
// expected.

void ExpectUrdfError(const std::string& text, const std::string& foot,
                     const std::vector<std::string>& words, const std::string& what) {
  std::vector<std::string> all = words;
  all.push_back("bad.urdf");
  ExpectInputError([&] { ReadUrdfLeg(text, "bad.urdf", Foot(foot)); }, all, what);
}

TEST(UrdfLeg, RejectsMalformedUrdf) {
  ExpectUrdfError("<robot name=\"r\"><link name=\"a\"></robot>", "a", {"malformed URDF"},
                  "unclosed tag");
  ExpectUrdfError("not xml at all", "a", {"malformed URDF"}, "not XML");
}

TEST(UrdfLeg, RejectsMissingFootLink) {
  ExpectUrdfError(Go1Text(), "FR_toe", {"link 'FR_toe'", "no such link", "FR_foot"},
                  "missing foot");
}

TEST(UrdfLeg, RejectsTwoOrFourJoints) {
  ExpectUrdfError(Go1Text(), "FR_thigh", {"2 revolute", "expected exactly 3"}, "two joints");
  const std::string four = Edit(Go1Text(), "<joint name=\"FR_foot_fixed\"", "type=\"fixed\">",
                                "type=\"continuous\"><axis xyz=\"0 1 0\"/>");
  ExpectUrdfError(four, "FR_foot", {"4 revolute", "FR_foot_fixed", "expected exactly 3"},
                  "four joints");
}

TEST(UrdfLeg, RejectsPrismaticAndFloatingJoints) {
  for (const std::string type : {"prismatic", "floating"}) {
    const std::string limit = type == "prismatic" ? "<limit effort=\"1\" lower=\"0\" upper=\"1\" "
                                                    "velocity=\"1\"/><axis xyz=\"0 0 1\"/>"
                                                  : "";
    const std::string t = Edit(Go1Text(), "<joint name=\"FR_foot_fixed\"", "type=\"fixed\">",
                               "type=\"" + type + "\">" + limit);
    ExpectUrdfError(t, "FR_foot", {"joint 'FR_foot_fixed'", "is " + type, "expected revolute"},
                    type);
  }
}

TEST(UrdfLeg, RejectsZeroAxis) {
  const std::string t = Edit(Go1Text(), "<joint name=\"FR_calf_joint\"", "<axis xyz=\"0 1 0\"/>",
                             "<axis xyz=\"0 0 0\"/>");
  ExpectUrdfError(t, "FR_foot", {"FR_calf_joint", "axis", "non-zero"}, "zero axis");
}

TEST(UrdfLeg, RejectsImpossibleInertia) {
  // izz far above ixx + iyy: no rigid body has it.
  const std::string t =
      Edit(Go1Text(), "<link name=\"FR_calf\">", "izz=\"2.4787446e-05\"", "izz=\"0.01\"");
  ExpectUrdfError(t, "FR_foot", {"link 'FR_calf'", "I_a + I_b >= I_c"}, "triangle inequality");
  const std::string negative =
      Edit(Go1Text(), "<link name=\"FR_calf\">", "ixx=\"0.001088793059\"", "ixx=\"-0.001\"");
  ExpectUrdfError(negative, "FR_foot", {"link 'FR_calf'", "inertia"}, "negative moment");
}

TEST(UrdfLeg, RejectsFootOnTheFirstJointsAxis) {
  // Thigh joint on the roll axis, calf and foot along it: the foot on x.
  std::string t =
      Edit(Go1Text(), "<joint name=\"FR_thigh_joint\"", "xyz=\"0 -0.08 0\"", "xyz=\"0 0 0\"");
  t = Edit(t, "<joint name=\"FR_calf_joint\"", "xyz=\"0 0 -0.213\"", "xyz=\"0.213 0 0\"");
  t = Edit(t, "<joint name=\"FR_foot_fixed\"", "xyz=\"0 0 -0.213\"", "xyz=\"0.213 0 0\"");
  ExpectUrdfError(t, "FR_foot", {"FR_foot", "joint 1's axis"}, "foot on the roll axis");
}

}  // namespace
}  // namespace vic
