// Our plant against MuJoCo's (docs/mujoco.md): every shipped leg, written
// as MJCF and compiled by MuJoCo, has the same M, C thetad + G, foot and
// foot Jacobian as ours at 200 random states, to 1e-8 relative; so have
// Unitree's Go1 FR and FL legs read from its URDF by MuJoCo, with the
// URDF's inertials put in principal axes first (urdf_inertial.h), and the
// paper's leg as data/robots/paper/paper_leg.urdf.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "vic/io/input_error.h"
#include "vic/io/leg_yaml.h"
#include "vic/io/mjcf.h"
#include "vic/leg_model.h"
#include "vic/mujoco/mujoco_leg.h"
#include "vic/mujoco/plant_check.h"
#include "vic/mujoco/urdf_import.h"
#include "vic/mujoco/urdf_inertial.h"

namespace vic {
namespace {

constexpr double kRelTol = 1e-8;

mujoco::PlantComparison CheckLeg(const LegModel& leg, std::uint64_t seed) {
  mujoco::MujocoLeg mj = mujoco::MujocoLeg::FromXml(io::LegToMjcf(leg), leg.name);
  mujoco::StateSampling sampling;
  sampling.states = 200;
  sampling.seed = seed;
  return mujoco::ComparePlant(leg, mj, sampling);
}

void ExpectAgreement(const mujoco::PlantComparison& c) {
  EXPECT_EQ(c.states, 200);
  EXPECT_LE(c.inertia.relative, kRelTol);
  EXPECT_LE(c.bias.relative, kRelTol);
  EXPECT_LE(c.foot.relative, kRelTol);
  EXPECT_LE(c.jacobian.relative, kRelTol);
}

TEST(MujocoPlant, PaperLegAgrees) { ExpectAgreement(CheckLeg(PaperLeg(), 1)); }

TEST(MujocoPlant, Go1LegAgrees) {
  // Read from the URDF: off-diagonal inertias, centres of mass off the
  // link axes, merged rotors. FR has the paper's shape (hip link along -y);
  // FL, its hip link along +y, is a general chain.
  const LegModel fr = io::LoadLegYaml(std::string(VIC_SOURCE_DIR) + "/data/go1_leg.yaml");
  ExpectAgreement(CheckLeg(fr, 2));
  const LegModel fl =
      io::LoadLeg(std::string(VIC_SOURCE_DIR) + "/data/robots/go1/go1.urdf", "FL_foot");
  ASSERT_FALSE(fl.chain.paper);
  ExpectAgreement(CheckLeg(fl, 9));
}

// A general chain whose joint frames are turned (URDF rpy) and whose axes
// are not the frame axes: the MJCF's body quaternions and joint axes.
LegModel TurnedChainLeg() {
  LegModel leg = PaperLeg();
  leg.joint[1].origin_rpy_rad = Vector3d(0.3, -0.2, 0.5);
  leg.joint[2].origin_rpy_rad = Vector3d(-0.4, 0.15, 1.1);
  leg.joint[2].axis = Vector3d(0.2, 1.0, -0.3).normalized();
  leg.foot_m += Vector3d(0.02, -0.01, 0.0);
  UpdateChainShape(&leg);
  return leg;
}

TEST(MujocoPlant, TurnedGeneralChainAgrees) {
  const LegModel leg = TurnedChainLeg();
  ASSERT_FALSE(leg.chain.paper);
  ExpectAgreement(CheckLeg(leg, 6));
}

// Rotor inertia: MuJoCo's joint armature is our a_i on M's diagonal.
LegModel WithArmature(LegModel leg) {
  const double a[3] = {0.02, 0.015, 0.03};
  for (int i = 0; i < 3; ++i) leg.joint[i].armature_kgm2 = a[i];
  return leg;
}

TEST(MujocoPlant, ArmatureLegsAgree) {
  ExpectAgreement(CheckLeg(WithArmature(PaperLeg()), 7));
  ExpectAgreement(CheckLeg(
      WithArmature(io::LoadLegYaml(std::string(VIC_SOURCE_DIR) + "/data/go1_leg.yaml")), 8));
  // MuJoCo without the armature differs from our plant with it.
  const LegModel leg = WithArmature(PaperLeg());
  mujoco::MujocoLeg mj = mujoco::MujocoLeg::FromXml(io::LegToMjcf(PaperLeg()), "no armature");
  EXPECT_GT(mujoco::ComparePlant(leg, mj).inertia.relative, 1e-3);
}

// The rotation is R = Rz(yaw) Ry(pitch) Rx(roll): MuJoCo given the chain
// with the angles' order reversed sees another foot.
TEST(MujocoPlant, DetectsAWrongJointRotation) {
  const LegModel leg = TurnedChainLeg();
  LegModel wrong = leg;
  wrong.joint[1].origin_rpy_rad = Vector3d(0.5, -0.2, 0.3);
  UpdateChainShape(&wrong);
  mujoco::MujocoLeg mj = mujoco::MujocoLeg::FromXml(io::LegToMjcf(wrong), "wrong leg");
  EXPECT_GT(mujoco::ComparePlant(leg, mj).foot.relative, 1e-3);
}

TEST(MujocoPlant, ScaledMassLegAgrees) {
  ExpectAgreement(CheckLeg(ScaleMasses(PaperLeg(), {1.2, 0.8, 1.2}), 3));
}

// The check sees a wrong plant: MuJoCo given a calf 0.1 % heavier (and a
// thigh centre of mass moved by 0.1 mm) than ours differs far above the
// tolerance in M and in the bias, not in the kinematics.
TEST(MujocoPlant, DetectsAWrongMass) {
  const LegModel leg = PaperLeg();
  LegModel wrong = leg;
  wrong.link[2].mass_kg *= 1.001;
  mujoco::MujocoLeg mj = mujoco::MujocoLeg::FromXml(io::LegToMjcf(wrong), "wrong leg");
  const mujoco::PlantComparison c = mujoco::ComparePlant(leg, mj);
  EXPECT_GT(c.inertia.relative, 1e-5);
  EXPECT_GT(c.bias.relative, 1e-5);
  EXPECT_LE(c.foot.relative, kRelTol);
  EXPECT_LE(c.jacobian.relative, kRelTol);
}

TEST(MujocoPlant, DetectsAWrongLength) {
  const LegModel leg = PaperLeg();
  LegModel wrong = leg;
  wrong.joint[2].origin_xyz_m.z() -= 1e-4;  // a thigh 0.1 mm longer
  UpdateChainShape(&wrong);
  mujoco::MujocoLeg mj = mujoco::MujocoLeg::FromXml(io::LegToMjcf(wrong), "wrong leg");
  const mujoco::PlantComparison c = mujoco::ComparePlant(leg, mj);
  EXPECT_GT(c.foot.relative, 1e-5);
  EXPECT_GT(c.jacobian.relative, 1e-5);
}

TEST(MujocoPlant, MalformedModelIsAnInputError) {
  EXPECT_THROW(mujoco::MujocoLeg::FromXml("<mujoco><worldbody><body>", "broken.xml"),
               io::InputError);
  // A model without three joints is not a leg.
  EXPECT_THROW(mujoco::MujocoLeg::FromXml(
                   "<mujoco><worldbody><body><joint type=\"hinge\"/><inertial pos=\"0 0 0\" "
                   "mass=\"1\" diaginertia=\"1 1 1\"/><site name=\"foot\"/></body></worldbody>"
                   "</mujoco>",
                   "one_joint.xml"),
               io::InputError);
}

}  // namespace
}  // namespace vic

namespace vic {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string kGo1Urdf = std::string(VIC_SOURCE_DIR) + "/data/robots/go1/go1.urdf";

// The mass of body b and of the bodies welded to it (no joint between).
double WeldedMass(const mjModel* m, int b) {
  double mass = 0.0;
  for (int c = 0; c < m->nbody; ++c) {
    int a = c;
    while (a != b && a > 0 && m->body_jntnum[a] == 0) a = m->body_parentid[a];
    if (a == b) mass += m->body_mass[c];
  }
  return mass;
}

// One Go1 leg from Unitree's URDF, read by MuJoCo, against our leg file of
// it: H is the leg's hip frame turned by `frame_H_from_world`, the foot
// FOOT_foot's origin, 0.213 m along -z of the calf (welded to it).
mujoco::PlantComparison CompareGo1Leg(const LegModel& leg, const std::string& prefix,
                                      const Matrix3d& frame_H_from_world,
                                      const Vector3d& joint_sign, std::uint64_t seed) {
  const mujoco::MujocoModel robot = mujoco::LoadUrdf(kGo1Urdf);
  const mjModel* m = robot.model();
  // The bodies welded together: hip and the thigh rotor, thigh and the
  // knee rotor, calf and the foot, as the leg file merges them.
  EXPECT_NEAR(WeldedMass(m, mj_name2id(m, mjOBJ_BODY, (prefix + "_hip").c_str())), 0.680, 1e-12);
  EXPECT_NEAR(WeldedMass(m, mj_name2id(m, mjOBJ_BODY, (prefix + "_thigh").c_str())), 1.009, 1e-12);
  EXPECT_NEAR(WeldedMass(m, mj_name2id(m, mjOBJ_BODY, (prefix + "_calf").c_str())), 0.195862,
              1e-12);
  mujoco::ChainInModel chain = mujoco::FindChain(
      m, "go1.urdf", {prefix + "_hip_joint", prefix + "_thigh_joint", prefix + "_calf_joint"},
      prefix + "_calf", Vector3d(0.0, 0.0, -0.213));
  chain.frame_H_from_world = frame_H_from_world;
  chain.joint_sign = joint_sign;
  mujoco::StateSampling sampling;
  sampling.states = 200;
  sampling.seed = seed;
  const mujoco::PlantComparison c = mujoco::ComparePlant(leg, m, robot.data(), chain, sampling);
  EXPECT_EQ(c.states, 200);
  std::printf("Go1 %s from the URDF: M %.3e, C thetad + G %.3e, foot %.3e, J %.3e\n",
              prefix.c_str(), c.inertia.relative, c.bias.relative, c.foot.relative,
              c.jacobian.relative);
  return c;
}

// data/go1_leg.yaml is the FR leg in the URDF's own conventions: frame C
// has the trunk's axes (MuJoCo's world) and the URDF's joint angles.
TEST(MujocoPlant, Go1LegFileAgreesWithMujocosReadingOfTheUrdfFR) {
  const LegModel leg = io::LoadLegYaml(std::string(VIC_SOURCE_DIR) + "/data/go1_leg.yaml");
  ExpectAgreement(CompareGo1Leg(leg, "FR", Matrix3d::Identity(), Vector3d::Ones(), 4));
}

// FL read by our URDF reader against MuJoCo's reading; the FR leg in
// FL's place differs (FL is FR mirrored, its calf not).
TEST(MujocoPlant, Go1UrdfLegAgreesWithMujocosReadingOfTheUrdfFL) {
  const LegModel leg = io::LoadLeg(kGo1Urdf, "FL_foot");
  ExpectAgreement(CompareGo1Leg(leg, "FL", Matrix3d::Identity(), Vector3d::Ones(), 5));
  const LegModel as_fr = io::LoadLegYaml(std::string(VIC_SOURCE_DIR) + "/data/go1_leg.yaml");
  EXPECT_GT(CompareGo1Leg(as_fr, "FL", Matrix3d::Identity(), Vector3d::Ones(), 5).worst(), 1e-5);
}

// data/robots/paper/paper_leg.urdf read by MuJoCo is the library's paper
// leg (not our reading of the file: PaperLeg() itself); the calf's foot
// point 0.382 m along -z.
TEST(MujocoPlant, PaperLegUrdfAgreesWithMujocosReadingOfIt) {
  const mujoco::MujocoModel robot =
      mujoco::LoadUrdf(std::string(VIC_SOURCE_DIR) + "/data/robots/paper/paper_leg.urdf");
  const mujoco::ChainInModel chain =
      mujoco::FindChain(robot.model(), "paper_leg.urdf", {"hip_roll", "hip_pitch", "knee"}, "calf",
                        Vector3d(0.0, 0.0, -0.382));
  mujoco::StateSampling sampling;
  sampling.states = 200;
  sampling.seed = 6;
  ExpectAgreement(mujoco::ComparePlant(PaperLeg(), robot.model(), robot.data(), chain, sampling));
}

// Relative round-off of the path an inertia tensor takes through the
// principal-axes rewrite: an eigendecomposition, the rotation to roll-pitch-
// yaw and back (atan2, sin, cos), 17 printed digits. Each costs a few units
// of double precision and how many depends on the compiler's contractions
// (clang's sanitizer build lands near 6 eps); a wrong tensor, axis order or
// sign is off by O(1).
constexpr double kPrincipalAxesRoundOff = 32 * std::numeric_limits<double>::epsilon();

// The principal axes of our own keep each link's tensor, mass and centre
// of mass: the rewritten <inertial> is the same body to round-off.
TEST(MujocoPlant, PrincipalAxesKeepEveryInertial) {
  const std::string urdf = ReadText(kGo1Urdf);
  const std::vector<mujoco::UrdfInertial> before = mujoco::ReadUrdfInertials(urdf, "go1.urdf");
  const std::vector<mujoco::UrdfInertial> after =
      mujoco::ReadUrdfInertials(mujoco::UrdfInPrincipalAxes(urdf, "go1.urdf"), "go1.urdf");
  ASSERT_EQ(before.size(), after.size());
  ASSERT_GT(before.size(), 12u);
  int rewritten = 0;
  for (size_t i = 0; i < before.size(); ++i) {
    const Matrix3d& I = after[i].inertia_kgm2;
    EXPECT_EQ(after[i].mass_kg, before[i].mass_kg);
    EXPECT_EQ(after[i].xyz_m, before[i].xyz_m);
    EXPECT_TRUE(I.isDiagonal(0.0)) << "inertial " << i;
    const Matrix3d link = before[i].InLinkFrame();
    EXPECT_LE((after[i].InLinkFrame() - link).norm(), kPrincipalAxesRoundOff * link.norm())
        << "inertial " << i;
    if (before[i].inertia_kgm2.isDiagonal(0.0)) {
      EXPECT_EQ(after[i].rpy_rad, before[i].rpy_rad);  // left as it was
    } else {
      // Rewritten: the principal moments in ascending order.
      EXPECT_LE(I(0, 0), I(1, 1)) << "inertial " << i;
      EXPECT_LE(I(1, 1), I(2, 2)) << "inertial " << i;
      ++rewritten;
    }
  }
  EXPECT_GT(rewritten, 12);
  // Deterministic: the same text twice, and a tensor in principal axes
  // already is left as it is.
  EXPECT_EQ(mujoco::UrdfInPrincipalAxes(urdf, "a"), mujoco::UrdfInPrincipalAxes(urdf, "b"));
  const std::string principal = mujoco::UrdfInPrincipalAxes(urdf, "go1.urdf");
  EXPECT_EQ(mujoco::UrdfInPrincipalAxes(principal, "go1.urdf"), principal);
}

// The forms an <inertial> takes: no <origin> (one is added), <inertia>
// before <origin>, and principal axes whose rpy is at gimbal lock (the
// smallest moment's axis along z: pitch pi/2).
TEST(MujocoPlant, PrincipalAxesOfEveryFormOfInertial) {
  const std::string urdf =
      "<robot name=\"r\"><link name=\"a\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"2\" ixy=\"0.3\" ixz=\"-0.2\" iyy=\"3\" iyz=\"0.1\" izz=\"4\"/>"
      "</inertial></link><link name=\"b\"><inertial><inertia ixx=\"2\" ixy=\"-0.4\" "
      "ixz=\"0.05\" iyy=\"1\" iyz=\"0.3\" izz=\"3\"/><mass value='2'/>"
      "<origin rpy=\"0.3 -1.2 2.5\" xyz=\"0.1 0.2 0.3\"/></inertial></link>"
      "<link name=\"c\"><inertial><origin xyz=\"0 0 0\"/><mass value=\"1\"/>"
      "<inertia ixx=\"3\" ixy=\"0.5\" ixz=\"0\" iyy=\"2\" iyz=\"0\" izz=\"1\"/>"
      "</inertial></link></robot>";
  const std::vector<mujoco::UrdfInertial> before = mujoco::ReadUrdfInertials(urdf, "r.urdf");
  const std::string principal = mujoco::UrdfInPrincipalAxes(urdf, "r.urdf");
  const std::vector<mujoco::UrdfInertial> after = mujoco::ReadUrdfInertials(principal, "r.urdf");
  ASSERT_EQ(before.size(), 3u);
  ASSERT_EQ(after.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(after[i].inertia_kgm2.isDiagonal(0.0)) << "inertial " << i;
    EXPECT_EQ(after[i].mass_kg, before[i].mass_kg);
    EXPECT_EQ(after[i].xyz_m, before[i].xyz_m);
    const Matrix3d link = before[i].InLinkFrame();
    EXPECT_LE((after[i].InLinkFrame() - link).norm(), kPrincipalAxesRoundOff * link.norm())
        << "inertial " << i;
  }
  EXPECT_NEAR(std::abs(after[2].rpy_rad[1]), M_PI / 2, 1e-12);
  EXPECT_EQ(after[1].mass_kg, 2.0);
  // The other elements are kept: the document still parses in MuJoCo.
  EXPECT_NE(principal.find("<link name=\"c\">"), std::string::npos);
}

TEST(MujocoPlant, PrincipalAxesOfABadInertialAreAnInputError) {
  const std::string no_inertia =
      "<robot><link name=\"l\"><inertial><mass value=\"1\"/>"
      "</inertial></link></robot>";
  EXPECT_THROW(mujoco::UrdfInPrincipalAxes(no_inertia, "r.urdf"), io::InputError);
  const std::string bad_number =
      "<robot><link name=\"l\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"x\" "
      "ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link></robot>";
  try {
    mujoco::UrdfInPrincipalAxes(bad_number, "r.urdf");
    ADD_FAILURE() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r.urdf: inertial 1 inertia ixy"), std::string::npos)
        << e.what();
  }
}

// Each Go1 leg body's tensor as MuJoCo stores it (principal moments and
// axes), against the URDF's, relative, the worst over the FR bodies.
double WorstStoredTensor(const mjModel* m, const std::string& urdf) {
  double worst = 0.0;
  for (const char* name : {"FR_hip", "FR_thigh", "FR_calf", "FR_thigh_rotor", "FR_calf_rotor"}) {
    const int b = mj_name2id(m, mjOBJ_BODY, name);
    const Eigen::Quaterniond q(m->body_iquat[4 * b], m->body_iquat[4 * b + 1],
                               m->body_iquat[4 * b + 2], m->body_iquat[4 * b + 3]);
    const Matrix3d R = q.toRotationMatrix();
    const Matrix3d I =
        R * Eigen::Map<const Vector3d>(m->body_inertia + 3 * b).asDiagonal() * R.transpose();
    const size_t link = urdf.find(std::string("<link name=\"") + name + "\"");
    const Matrix3d ours = mujoco::ReadUrdfInertials(urdf.substr(link), "go1.urdf")[0].InLinkFrame();
    worst = std::max(worst, (I - ours).norm() / ours.norm());
  }
  return worst;
}

// Why the principal axes are ours: MuJoCo 2.2.2 given the full tensors
// keeps them to about a millionth; given ours, to round-off.
TEST(MujocoPlant, MujocoKeepsOurPrincipalAxesNotItsOwn) {
  const std::string urdf = ReadText(kGo1Urdf);
  const mujoco::MujocoModel ours = mujoco::LoadUrdf(kGo1Urdf);
  const size_t robot = urdf.find('>', urdf.find("<robot"));
  const std::string full = urdf.substr(0, robot + 1) + "<mujoco>" + mujoco::kUrdfCompilerElement +
                           "</mujoco>" + urdf.substr(robot + 1);
  const mujoco::MujocoModel theirs = mujoco::MujocoModel::FromXml(full, "go1.urdf");
  const double with_ours = WorstStoredTensor(ours.model(), urdf);
  const double with_theirs = WorstStoredTensor(theirs.model(), urdf);
  std::printf("Go1 FR tensors as MuJoCo stores them: %.3e (our principal axes), %.3e (its own)\n",
              with_ours, with_theirs);
  EXPECT_LE(with_ours, 1e-15);
  EXPECT_GT(with_theirs, 1e-8);
}

// MuJoCo is told not to infer masses: a URDF link without <inertial>
// stays massless, and a moving massless body is an error MuJoCo names.
TEST(MujocoPlant, UrdfLinkWithoutInertialIsNotGivenAMass) {
  const std::string urdf =
      "<robot name=\"r\"><link name=\"base\"/>"
      "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"l\"/>"
      "<axis xyz=\"1 0 0\"/><limit effort=\"1\" lower=\"-1\" upper=\"1\" velocity=\"1\"/></joint>"
      "<link name=\"l\"><collision><geometry><box size=\"1 1 1\"/></geometry></collision></link>"
      "</robot>";
  EXPECT_THROW(mujoco::MujocoModel::FromXml(mujoco::UrdfForMujoco(urdf, "r.urdf"), "r.urdf"),
               io::InputError);
  // Without the compiler element MuJoCo gives the box a mass of its own.
  const mujoco::MujocoModel inferred = mujoco::MujocoModel::FromXml(urdf, "r.urdf");
  EXPECT_GT(inferred.model()->body_mass[1], 0.0);
}

}  // namespace
}  // namespace vic
