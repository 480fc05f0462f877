#pragma once
// The leg's geometry and mass model (docs/theory.md sections 1 and 2): any serial
// chain of three revolute joints, described as a URDF describes it.
//
// Frames. Link i's frame is joint i's frame (as in URDF: a joint's child
// link has its frame at the joint). Joint i's frame is fixed in link i-1's
// frame (link 0 is the first joint's parent, frame_name) by a translation
// origin_xyz_m and a rotation origin_rpy_rad, then turned by theta_i about
// `axis`, a unit vector in joint i's own frame. The Cartesian frame C of
// every foot position, Jacobian, impedance and force has the axes of link 0
// and its origin at joint 1 (so joint[0].origin_xyz_m is zero; the position
// of joint 1 in link 0, which enters no dynamics, is frame_offset_m).
// Gravity is along -z of C. Joint angles theta_i are the URDF's: its names,
// signs and zeros.
//
// The paper's chain (docs/theory.md section 1) is the special case PaperChainLeg() builds:
// joint 1 about x at the origin, joint 2 about y at -l1 along y of link 1,
// joint 3 about y at -l2 along z of link 2, the foot at -l3 along z of
// link 3, every rpy zero. The dynamics detect it (chain.paper, set by
// UpdateChainShape) and take its closed-form fast path.

#include <array>
#include <limits>
#include <string>

#include "vic/types.h"

namespace vic {

/// Rigid-body mass properties of one link, in the link's own frame.
struct LinkInertia {
  /// Mass in kg, >= 0 (a massless link: a URDF link without <inertial>).
  double mass_kg = 0.0;
  /// Centre of mass in m, in the link frame (origin at the link's joint).
  Vector3d com_m = Vector3d::Zero();
  /// Inertia tensor about the centre of mass in kg m^2, in the link frame;
  /// symmetric positive semi-definite.
  Matrix3d inertia_kgm2 = Matrix3d::Zero();
};

/// One revolute joint, as a URDF <joint type="revolute"> states it.
struct JointModel {
  /// The URDF joint's name (hip_roll, hip_pitch, knee for a leg file's leg).
  std::string name;
  /// Position of joint i's frame in link i-1's frame, m (URDF origin xyz).
  /// Zero for joint 1 (the origin of frame C).
  Vector3d origin_xyz_m = Vector3d::Zero();
  /// Orientation of joint i's frame in link i-1's frame, rad (URDF origin
  /// rpy: fixed-axis roll, pitch, yaw; R = Rz(yaw) Ry(pitch) Rx(roll)).
  Vector3d origin_rpy_rad = Vector3d::Zero();
  /// Rotation axis, a unit vector in joint i's own frame (URDF axis xyz);
  /// theta_i > 0 turns link i about it by the right-hand rule.
  Vector3d axis = Vector3d::UnitX();
  /// Reflected rotor inertia about the axis, kg m^2 (gear ratio squared
  /// times the rotor's own), >= 0; added to M(i, i) in the plant and the
  /// controller's model alike, and so to M_e (docs/theory.md section 2).
  double armature_kgm2 = 0.0;
  /// Position limits, rad (URDF <limit lower upper>); infinite for none
  /// (a continuous joint). Reported and used to bound lambda(M_e) ranges;
  /// the simulator does not stop the joint at them.
  double lower_rad = -std::numeric_limits<double>::infinity();
  double upper_rad = std::numeric_limits<double>::infinity();
};

/// What UpdateChainShape() derives from the joints and the foot point.
struct ChainShape {
  /// True for the paper's chain (see the top of this file): the dynamics
  /// and the inverse kinematics take its closed-form path.
  bool paper = false;
  /// |o2 - o1|, |o3 - o2|, |foot - o3| in m: the paper's l1, l2, l3 exactly
  /// on its chain; the length scale of the singularity test on any chain.
  std::array<double, 3> segment_length_m{0.0, 0.0, 0.0};
  /// RpyToRotation(joint[i].origin_rpy_rad): joint i's frame in link i-1's
  /// before its turn theta_i.
  std::array<Matrix3d, 3> fixed_rotation{Matrix3d::Identity(), Matrix3d::Identity(),
                                         Matrix3d::Identity()};
  /// Joint i's frame in link i-1's at the angle theta_i, written as
  ///   fixed_rotation[i] Rot(axis, theta_i)
  ///     = turn_fixed[i] + cos(theta_i) turn_cos[i] + sin(theta_i) turn_sin[i]
  /// (Rodrigues' formula with the fixed rotation F folded in: F a a^T,
  /// F (I - a a^T) and F [a]x), so that the dynamics build each link's
  /// turn with two products per entry.
  std::array<Matrix3d, 3> turn_fixed{Matrix3d::Identity(), Matrix3d::Identity(),
                                     Matrix3d::Identity()};
  std::array<Matrix3d, 3> turn_cos{Matrix3d::Zero(), Matrix3d::Zero(), Matrix3d::Zero()};
  std::array<Matrix3d, 3> turn_sin{Matrix3d::Zero(), Matrix3d::Zero(), Matrix3d::Zero()};
  /// fixed_rotation[i] * axis: joint i's axis in link i-1's frame (unitless).
  std::array<Vector3d, 3> axis_in_parent{Vector3d::UnitX(), Vector3d::UnitX(), Vector3d::UnitX()};
  /// K (0, 1, 2 for x, y, z) when joint i's origin is not rotated and its
  /// axis is aligned_sign[i] e_K exactly, else -1: its turn is then a
  /// rotation about a coordinate axis, which the general chain's dynamics
  /// apply in fewer operations (an x-y-y chain: most legs' URDFs).
  std::array<int, 3> aligned_axis{-1, -1, -1};
  std::array<double, 3> aligned_sign{1.0, 1.0, 1.0};
  bool operator==(const ChainShape& o) const {
    return paper == o.paper && segment_length_m == o.segment_length_m &&
           fixed_rotation == o.fixed_rotation && turn_fixed == o.turn_fixed &&
           turn_cos == o.turn_cos && turn_sin == o.turn_sin && axis_in_parent == o.axis_in_parent &&
           aligned_axis == o.aligned_axis && aligned_sign == o.aligned_sign;
  }
};

/// Where a leg was read from, for the certificate: the URDF file (an
/// absolute path), the SHA-256 of its bytes and the foot link; all empty
/// for a leg not read from a URDF. Enters no dynamics.
struct LegSource {
  std::string urdf_path;
  std::string urdf_sha256;
  std::string foot_link;
};

/// A 3-DOF leg: kinematic chain, mass model and joint limits. Immutable
/// once built; the dynamics functions take it by const reference. After
/// editing `joint` or `foot_m`, call UpdateChainShape().
struct LegModel {
  std::string name = "leg";
  /// Name of the first joint's parent link, whose axes frame C has.
  std::string frame_name = "hip";
  /// Position of joint 1 in frame_name's link, m (reported only).
  Vector3d frame_offset_m = Vector3d::Zero();
  /// Joint i moves link i (i = 0, 1, 2: hip roll, hip pitch, knee on the
  /// paper's chain).
  std::array<JointModel, 3> joint{};
  std::array<LinkInertia, 3> link{};
  /// The foot point (contact point) in link 3's frame, m.
  Vector3d foot_m = Vector3d::Zero();
  /// Joint torque limits in N m (symmetric, |tau_i| <= limit); infinity = none.
  std::array<double, 3> torque_limit_Nm{std::numeric_limits<double>::infinity(),
                                        std::numeric_limits<double>::infinity(),
                                        std::numeric_limits<double>::infinity()};
  /// The posture whose branch the numerical inverse kinematics stays on,
  /// rad (the URDF's zero pose, moved inside the position limits, unless
  /// the leg's file gives one). The paper's chain takes the knee's sign
  /// from it (theta3 in (0, pi) unless reference theta3 < 0).
  Vector3d reference_posture_rad = Vector3d::Zero();
  /// Derived by UpdateChainShape(); IsValid() checks it is current.
  ChainShape chain;
  /// The URDF it came from, if any.
  LegSource source;

  /// Checks the chain (finite origins, unit axes, the foot off joint 1's
  /// axis), masses >= 0 with a positive total, inertia tensors symmetric
  /// PSD with the triangle inequality, armature >= 0, limits ordered,
  /// torque limits > 0. On failure returns false and, if `error` is not
  /// null, says which field and why.
  bool IsValid(std::string* error) const;
};

/// Checks one rigid body: a finite mass >= 0, a finite centre of mass and
/// a finite, symmetric, positive semi-definite inertia tensor whose
/// principal moments satisfy I_a + I_b >= I_c. On failure returns false
/// and, if `error` is not null, says which field (mass_kg, com_m,
/// inertia_kgm2) and why.
bool IsPhysicalBody(const LinkInertia& body, std::string* error);

/// Adds the rigid body `body` (its centre of mass and inertia in link's
/// frame) to `link`: the merged centre of mass and, by the parallel-axis
/// theorem, the merged inertia about it.
void MergeRigidBody(const LinkInertia& body, LinkInertia* link);

/// Sets leg->chain from leg->joint and leg->foot_m.
void UpdateChainShape(LegModel* leg);

/// The chain shape of `leg`'s joints and foot (what UpdateChainShape stores).
ChainShape ComputeChainShape(const LegModel& leg);

/// Rotation matrix of URDF fixed-axis roll-pitch-yaw angles (rad):
/// Rz(yaw) Ry(pitch) Rx(roll).
Matrix3d RpyToRotation(const Vector3d& rpy_rad);

/// The paper's chain with link lengths l1 (hip, along -y), l2 (thigh) and
/// l3 (calf, along -z), in m; joints named hip_roll, hip_pitch, knee; no
/// mass (fill in `link`).
LegModel PaperChainLeg(const std::array<double, 3>& length_m);

/// The inertia of a uniform slender rod of mass m and length l about its
/// centre, m l^2/12 about the two axes perpendicular to `axis` (0, 1, 2 = x, y, z)
/// and 0 along it (docs/theory.md section 2 default).
Matrix3d SlenderRodInertia(double mass_kg, double length_m, int axis);

/// A paper-chain leg of uniform slender rods: centres of mass at
/// mid-length, rod inertias.
LegModel SlenderRodLeg(const std::array<double, 3>& length_m, const std::array<double, 3>& mass_kg);

/// The paper's Table 1 leg (slender rods). See data/paper_leg.yaml for the
/// values and where they come from.
LegModel PaperLeg();

/// A copy of `leg` whose link masses (and with them the inertia tensors) are
/// scaled by `scale[i]`: the controller's model with mass errors. Armature
/// is not scaled (it is the motors', not the links').
LegModel ScaleMasses(const LegModel& leg, const std::array<double, 3>& scale);

/// True when a and b have the same chain (joints, foot, frame), whatever
/// their mass models: a controller's model must share the plant's chain.
bool SameChain(const LegModel& a, const LegModel& b);

/// The leg's own mass: every link's (merged bodies included), kg.
double LegMass(const LegModel& leg);

}  // namespace vic
