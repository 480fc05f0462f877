#include "vic/leg_model.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "vic/numerics.h"

namespace vic {
namespace {

// Smallest eigenvalue accepted as "positive semi-definite", relative to the
// largest: tolerates the round-off of rod inertias (exact zero along the rod).
constexpr double kPsdRelTol = 1e-12;

// The principal moments of a rigid body satisfy I_a + I_b >= I_c (each is
// an integral of a sum of two squared coordinates); a tensor that breaks it
// by more than this, relative to I_c, is physically impossible. URDF figures
// carry 6 or more significant digits.
constexpr double kTriangleRelTol = 1e-6;

// A joint axis whose norm is off 1 by more than this is not a unit vector
// (the URDF reader normalises; a hand-built model must too).
constexpr double kUnitAxisTol = 1e-12;

// The foot nearer than this to joint 1's axis, relative to the leg's
// length, is on it: joint 1 could not move the foot (det J = 0 everywhere
// along that pose's family).
constexpr double kFootOnAxisRelTol = 1e-9;

const char* kLinkNames[3] = {"hip", "thigh", "calf"};

}  // namespace

Matrix3d RpyToRotation(const Vector3d& rpy_rad) {
  return (Eigen::AngleAxisd(rpy_rad.z(), Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_rad.y(), Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_rad.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

ChainShape ComputeChainShape(const LegModel& leg) {
  ChainShape s;
  const JointModel* j = leg.joint.data();
  const bool rpy_zero = j[0].origin_rpy_rad.isZero(0.0) && j[1].origin_rpy_rad.isZero(0.0) &&
                        j[2].origin_rpy_rad.isZero(0.0);
  const double l1 = -j[1].origin_xyz_m.y(), l2 = -j[2].origin_xyz_m.z(), l3 = -leg.foot_m.z();
  s.paper = rpy_zero && j[0].origin_xyz_m.isZero(0.0) && j[0].axis == Vector3d::UnitX() &&
            j[1].axis == Vector3d::UnitY() && j[2].axis == Vector3d::UnitY() &&
            j[1].origin_xyz_m.x() == 0.0 && j[1].origin_xyz_m.z() == 0.0 && l1 > 0.0 &&
            j[2].origin_xyz_m.x() == 0.0 && j[2].origin_xyz_m.y() == 0.0 && l2 > 0.0 &&
            leg.foot_m.x() == 0.0 && leg.foot_m.y() == 0.0 && l3 > 0.0 && std::isfinite(l1) &&
            std::isfinite(l2) && std::isfinite(l3);
  if (s.paper) {
    s.segment_length_m = {l1, l2, l3};
  } else {
    // Joint 2 sits at origin_xyz of joint 2 in link 1, whose frame is
    // joint 1's: the distances do not depend on theta.
    s.segment_length_m = {j[1].origin_xyz_m.norm(), j[2].origin_xyz_m.norm(), leg.foot_m.norm()};
  }
  for (int i = 0; i < 3; ++i) {
    const Matrix3d& F = s.fixed_rotation[i] = RpyToRotation(j[i].origin_rpy_rad);
    const Vector3d& a = j[i].axis;
    Matrix3d cross;
    cross << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
    s.axis_in_parent[i] = F * a;
    s.turn_fixed[i] = s.axis_in_parent[i] * a.transpose();
    s.turn_cos[i] = F - s.turn_fixed[i];
    s.turn_sin[i] = F * cross;
    for (int axis = 0; axis < 3; ++axis) {
      if (j[i].origin_rpy_rad.isZero(0.0) && std::abs(a[axis]) == 1.0 && a[(axis + 1) % 3] == 0.0 &&
          a[(axis + 2) % 3] == 0.0) {
        s.aligned_axis[i] = axis;
        s.aligned_sign[i] = a[axis];
      }
    }
  }
  return s;
}

void UpdateChainShape(LegModel* leg) { leg->chain = ComputeChainShape(*leg); }

LegModel PaperChainLeg(const std::array<double, 3>& length_m) {
  LegModel leg;
  const char* names[3] = {"hip_roll", "hip_pitch", "knee"};
  for (int i = 0; i < 3; ++i) leg.joint[i].name = names[i];
  leg.joint[0].axis = Vector3d::UnitX();
  leg.joint[1].axis = Vector3d::UnitY();
  leg.joint[2].axis = Vector3d::UnitY();
  leg.joint[1].origin_xyz_m = Vector3d(0.0, -length_m[0], 0.0);
  leg.joint[2].origin_xyz_m = Vector3d(0.0, 0.0, -length_m[1]);
  leg.foot_m = Vector3d(0.0, 0.0, -length_m[2]);
  UpdateChainShape(&leg);
  return leg;
}

bool LegModel::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  for (int i = 0; i < 3; ++i) {
    const JointModel& jt = joint[i];
    const std::string where = "joint " + std::to_string(i + 1) + " ('" + jt.name + "')";
    std::ostringstream value;
    if (!jt.origin_xyz_m.allFinite() || !jt.origin_rpy_rad.allFinite()) {
      return fail(where + ": origin has a non-finite entry");
    }
    if (i == 0 && !jt.origin_xyz_m.isZero(0.0)) {
      return fail(where + ": origin_xyz_m must be zero (frame C has its origin at joint 1)");
    }
    if (!jt.axis.allFinite() || std::abs(jt.axis.norm() - 1.0) > kUnitAxisTol) {
      value << where << ": axis = [" << jt.axis.transpose() << "], expected a unit vector";
      return fail(value.str());
    }
    if (!(std::isfinite(jt.armature_kgm2) && jt.armature_kgm2 >= 0.0)) {
      value << where << ": armature_kgm2 = " << jt.armature_kgm2
            << ", expected a finite rotor inertia >= 0 kg m^2";
      return fail(value.str());
    }
    if (!(jt.lower_rad <= jt.upper_rad) || std::isnan(jt.lower_rad)) {
      value << where << ": position limits [" << jt.lower_rad << ", " << jt.upper_rad
            << "] rad, expected lower <= upper";
      return fail(value.str());
    }
  }
  if (!foot_m.allFinite()) return fail("foot_m has a non-finite entry");
  // After the finiteness checks: a NaN would make any two shapes differ.
  if (!(chain == ComputeChainShape(*this))) {
    return fail("leg '" + name +
                "': its chain shape is stale (UpdateChainShape was not called after editing "
                "joint or foot_m)");
  }
  const std::array<double, 3>& l = chain.segment_length_m;
  for (int i = 0; i < 3; ++i) {
    // Named as in the leg file (links.thigh.length_m), so a message points
    // at the key to fix; on a general chain the hip segment may be 0.
    const bool needed = chain.paper || i > 0;
    if (!(std::isfinite(l[i]) && (needed ? l[i] > 0.0 : l[i] >= 0.0))) {
      std::ostringstream value;
      value << "links." << kLinkNames[i] << ".length_m = " << l[i]
            << ", expected a finite length > 0 m";
      return fail(value.str());
    }
  }
  {
    // Frame C at the zero pose: joint 1's axis is R1 a1 through the origin.
    const Matrix3d R1 = RpyToRotation(joint[0].origin_rpy_rad);
    const Matrix3d R2 = R1 * RpyToRotation(joint[1].origin_rpy_rad);
    const Matrix3d R3 = R2 * RpyToRotation(joint[2].origin_rpy_rad);
    const Vector3d foot = R1 * joint[1].origin_xyz_m + R2 * joint[2].origin_xyz_m + R3 * foot_m;
    const Vector3d a1 = R1 * joint[0].axis;
    if (a1.cross(foot).norm() <= kFootOnAxisRelTol * (l[0] + l[1] + l[2])) {
      return fail("the foot is on joint 1's axis at the zero pose: joint 1 cannot move it");
    }
  }
  double moved_mass = 0.0;
  for (int i = 2; i >= 0; --i) {
    const std::string where = std::string("links.") + kLinkNames[i];
    std::ostringstream value;
    const LinkInertia& b = link[i];
    if (!(std::isfinite(b.mass_kg) && b.mass_kg >= 0.0)) {
      value << where << ".mass_kg = " << b.mass_kg << ", expected a finite mass >= 0 kg";
      return fail(value.str());
    }
    moved_mass += b.mass_kg;
    if (!(moved_mass > 0.0 || joint[i].armature_kgm2 > 0.0)) {
      value << where << ".mass_kg = " << b.mass_kg << ": joint " << (i + 1)
            << " moves no mass and no rotor inertia, so M is singular; expected a mass > 0 kg";
      return fail(value.str());
    }
    std::string why;
    if (!IsPhysicalBody(b, &why)) return fail(where + "." + why);
  }
  for (int i = 0; i < 3; ++i) {
    if (!(torque_limit_Nm[i] > 0.0)) {
      std::ostringstream value;
      value << "torque_limit_Nm[" << i << "] (joint " << (i + 1) << ") = " << torque_limit_Nm[i]
            << ", expected > 0 N m (or omit it for no limit)";
      return fail(value.str());
    }
  }
  if (!reference_posture_rad.allFinite()) {
    return fail("reference_posture_rad has a non-finite entry");
  }
  return true;
}

bool IsPhysicalBody(const LinkInertia& b, std::string* error) {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  std::ostringstream value;
  if (!(std::isfinite(b.mass_kg) && b.mass_kg >= 0.0)) {
    value << "mass_kg = " << b.mass_kg << ", expected a finite mass >= 0 kg";
    return fail(value.str());
  }
  if (!b.com_m.allFinite()) return fail("com_m has a non-finite entry");
  const Matrix3d& I = b.inertia_kgm2;
  if (!I.allFinite()) {
    return fail("inertia_kgm2 has a non-finite entry (out of the range of a double?)");
  }
  if (!IsSymmetric(I)) return fail("inertia_kgm2 is not symmetric");
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Matrix3d>(I).eigenvalues();
  if (eig.minCoeff() < -kPsdRelTol * std::max(eig.maxCoeff(), 0.0) - 1e-300) {
    value << "inertia_kgm2 has eigenvalue " << eig.minCoeff()
          << " kg m^2, expected a positive semi-definite tensor";
    return fail(value.str());
  }
  if (eig(0) + eig(1) < eig(2) * (1.0 - kTriangleRelTol)) {
    value << "inertia_kgm2 has principal moments " << eig(0) << ", " << eig(1) << ", " << eig(2)
          << " kg m^2: " << eig(0) << " + " << eig(1) << " < " << eig(2)
          << ", which no rigid body has (I_a + I_b >= I_c)";
    return fail(value.str());
  }
  return true;
}

void MergeRigidBody(const LinkInertia& body, LinkInertia* link) {
  const double m_a = link->mass_kg, m_b = body.mass_kg, m = m_a + m_b;
  const Vector3d& c_b = body.com_m;
  // Two massless bodies stay massless (and their inertia 0 or what was given).
  const Vector3d c = m > 0.0 ? Vector3d((m_a * link->com_m + m_b * c_b) / m) : link->com_m;
  auto shift = [](double mass, const Vector3d& d) -> Matrix3d {
    return mass * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose());
  };
  link->inertia_kgm2 =
      link->inertia_kgm2 + shift(m_a, link->com_m - c) + body.inertia_kgm2 + shift(m_b, c_b - c);
  link->com_m = c;
  link->mass_kg = m;
}

Matrix3d SlenderRodInertia(double mass_kg, double length_m, int axis) {
  const double perpendicular = mass_kg * length_m * length_m / 12.0;
  Matrix3d I = perpendicular * Matrix3d::Identity();
  I(axis, axis) = 0.0;
  return I;
}

LegModel SlenderRodLeg(const std::array<double, 3>& length_m,
                       const std::array<double, 3>& mass_kg) {
  LegModel leg = PaperChainLeg(length_m);
  leg.name = "slender-rod leg";
  // Hip link along -y of its frame, thigh and calf along -z (docs/theory.md section 1).
  const Vector3d direction[3] = {-Vector3d::UnitY(), -Vector3d::UnitZ(), -Vector3d::UnitZ()};
  const int axis[3] = {1, 2, 2};
  for (int i = 0; i < 3; ++i) {
    leg.link[i].mass_kg = mass_kg[i];
    leg.link[i].com_m = 0.5 * length_m[i] * direction[i];
    leg.link[i].inertia_kgm2 = SlenderRodInertia(mass_kg[i], length_m[i], axis[i]);
  }
  return leg;
}

LegModel PaperLeg() {
  // Keep in step with data/paper_leg.yaml (a test checks they agree).
  LegModel leg = SlenderRodLeg({0.15, 0.35, 0.382}, {0.1, 0.3, 0.4});
  leg.name = "paper Table 1 leg";
  return leg;
}

LegModel ScaleMasses(const LegModel& leg, const std::array<double, 3>& scale) {
  LegModel out = leg;
  for (int i = 0; i < 3; ++i) {
    out.link[i].mass_kg *= scale[i];
    out.link[i].inertia_kgm2 *= scale[i];
  }
  return out;
}

bool SameChain(const LegModel& a, const LegModel& b) {
  for (int i = 0; i < 3; ++i) {
    const JointModel &x = a.joint[i], &y = b.joint[i];
    if (x.origin_xyz_m != y.origin_xyz_m || x.origin_rpy_rad != y.origin_rpy_rad ||
        x.axis != y.axis) {
      return false;
    }
  }
  return a.foot_m == b.foot_m && a.frame_name == b.frame_name;
}

double LegMass(const LegModel& leg) {
  return leg.link[0].mass_kg + leg.link[1].mass_kg + leg.link[2].mass_kg;
}

}  // namespace vic
