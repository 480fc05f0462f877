#pragma once
// Kinematics and rigid-body dynamics of the 3-DOF leg (docs/theory.md sections 1-2).
//
//   M(theta) thetadd + C(theta, thetad) thetad + G(theta) = tau + J^T f_ext
//
// All vectors are in the hip frame H (x forward, y left, z up); angles in rad,
// torques in N m, forces in N. The templated functions run on double and on
// automatic-differentiation scalars (ceres::Jet); their definitions live in
// leg_dynamics_impl.h, instantiated in leg_dynamics.cc for double and
// ceres::Jet<double, 3>. Include the _impl header to use another scalar.
//
// Hot path: EvaluateDynamics() computes in one pass everything a simulation
// step needs (M, C thetad + G, foot, J, Jdot thetad); it does not allocate.

#include <string>

#include "vic/leg_model.h"
#include "vic/numerics.h"
#include "vic/types.h"

namespace vic {

/// What one dynamics evaluation at (theta, thetad) gives; all in frame H.
template <typename T>
struct DynamicsTerms {
  Mat3<T> M;                ///< joint-space inertia, kg m^2 (symmetric PD)
  Vec3<T> coriolis;         ///< C(theta, thetad) thetad, N m
  Vec3<T> gravity;          ///< G(theta) = dP/dtheta, N m
  Vec3<T> foot_H;           ///< foot position q_e, m
  Vec3<T> foot_velocity_H;  ///< qd_e = J thetad, m/s
  Mat3<T> J;                ///< d q_e / d theta, m/rad
  Vec3<T> Jdot_thetadot;    ///< Jdot thetad, the foot's velocity-product acceleration, m/s^2
  /// p_z = sum_i m_i a_ci,z at thetadd = 0: the rate of the leg's vertical
  /// momentum that the joint rates alone make, N (the hip on a slider,
  /// docs/theory.md section 4). With b = G / g it completes d/dt (b^T thetad)
  /// = b^T thetadd + p_z.
  T vertical_momentum_rate = T(0.0);
};

namespace internal {
/// The terms of the general chain's dynamics that depend on the leg alone
/// (general_chain_dynamics_impl.h): link 0's share of M_00 (kg m^2), the
/// links' own-axis inertias u1 . I1 u1 and u2 . I2 u2 (kg m^2), m0 v00
/// (kg m) and u0 x (u0 x p1) (m).
struct GeneralChainConstants {
  double m00_link0 = 0.0, m11_link1 = 0.0, m22_link2 = 0.0;
  Vector3d m0_v00 = Vector3d::Zero(), u0_u0_p1 = Vector3d::Zero();
  Vector3d m0_u0_u0_c0 = Vector3d::Zero();  ///< m0 u0 x (u0 x c0), kg m: link 0's centripetal term
};
}  // namespace internal

/// A leg ready for many dynamics evaluations (one simulation): the terms
/// that depend on the leg alone, computed once. Refers to `leg`, which must
/// outlive it unchanged. EvaluateDynamics on it gives the same bits as on
/// the leg itself.
class PreparedLeg {
 public:
  explicit PreparedLeg(const LegModel& leg);
  const LegModel& leg() const { return *leg_; }
  const internal::GeneralChainConstants& constants() const { return constants_; }

 private:
  const LegModel* leg_;
  internal::GeneralChainConstants constants_;
};

/// Foot position q_e(theta) in m, frame H (docs/theory.md section 1).
template <typename T>
Vec3<T> ForwardKinematics(const LegModel& leg, const Vec3<T>& theta);

/// Foot Jacobian J = d q_e / d theta, in m/rad.
template <typename T>
Mat3<T> FootJacobian(const LegModel& leg, const Vec3<T>& theta);

/// Jdot = dJ/dt along the motion (theta, thetad), in m/(rad s).
template <typename T>
Mat3<T> FootJacobianDot(const LegModel& leg, const Vec3<T>& theta, const Vec3<T>& thetad);

/// Joint-space inertia M(theta) in kg m^2 (docs/theory.md section 2, from the bodies' Jacobians).
template <typename T>
Mat3<T> JointInertia(const LegModel& leg, const Vec3<T>& theta);

/// Gravity torque G(theta) = dP/dtheta in N m.
template <typename T>
Vec3<T> GravityTorque(const LegModel& leg, const Vec3<T>& theta);

/// M, C thetad, G, foot, J and Jdot thetad in one pass (recursive
/// Newton-Euler for C thetad in frame H). The hot path of every simulation.
template <typename T>
void EvaluateDynamics(const LegModel& leg, const Vec3<T>& theta, const Vec3<T>& thetad,
                      DynamicsTerms<T>* out);

/// The same on a prepared leg (the simulation's hot path).
template <typename T>
void EvaluateDynamics(const PreparedLeg& leg, const Vec3<T>& theta, const Vec3<T>& thetad,
                      DynamicsTerms<T>* out);

/// Inverse dynamics tau = M thetadd + C thetad + G (recursive Newton-Euler).
template <typename T>
Vec3<T> InverseDynamics(const LegModel& leg, const Vec3<T>& theta, const Vec3<T>& thetad,
                        const Vec3<T>& thetadd);

/// Potential energy P(theta) = sum m_i g z_ci in J (zero at the hip height).
template <typename T>
T PotentialEnergy(const LegModel& leg, const Vec3<T>& theta);

/// Kinetic energy 1/2 thetad^T M thetad in J.
template <typename T>
T KineticEnergy(const LegModel& leg, const Vec3<T>& theta, const Vec3<T>& thetad);

/// The Coriolis/centrifugal matrix C(theta, thetad) from the Christoffel
/// symbols of M (docs/theory.md section 2), so that Mdot - 2C is skew-symmetric. The partial
/// derivatives of M are exact (forward-mode automatic differentiation).
Matrix3d CoriolisMatrix(const LegModel& leg, const Vector3d& theta, const Vector3d& thetad);

/// Mdot = sum_k dM/dtheta_k thetad_k, exact.
Matrix3d InertiaRate(const LegModel& leg, const Vector3d& theta, const Vector3d& thetad);

/// Operational-space dynamics of docs/theory.md section 2 [7], [8]:
///   M_e qdd_e + C_e qd_e + G_e = tau_e + tau_out.
struct OperationalSpaceTerms {
  Matrix3d Me;  ///< J^-T M J^-1, kg
  Matrix3d Ce;  ///< J^-T (C - M J^-1 Jdot) J^-1, kg/s
  Vector3d Ge;  ///< J^-T G, N
};

/// Computes M_e, C_e, G_e at (theta, thetad). Returns false (and says why in
/// `error` when not null) where J is singular to working precision.
bool OperationalSpace(const LegModel& leg, const Vector3d& theta, const Vector3d& thetad,
                      OperationalSpaceTerms* out, std::string* error);

/// Mdot_e = d/dt M_e along the motion, in kg/s (for Theorem 1 of docs/theory.md section 6).
/// J must be regular at theta (check with OperationalSpace or
/// InverseKinematics first): at a singular pose the result is not finite.
Matrix3d OperationalInertiaRate(const LegModel& leg, const Vector3d& theta, const Vector3d& thetad);

/// The eigenvalues of M_e (kg) over a grid of `steps`^3 poses spanning the
/// joint position limits ([-pi, pi] for a joint without), leaving out the
/// poses near a singular one (|det J| < kRangeDetFraction l2 l3 (l2 + l3)),
/// where M_e's largest eigenvalue grows without bound.
struct OperationalInertiaRange {
  double min_kg = 0.0;  ///< smallest eigenvalue of M_e seen
  double max_kg = 0.0;  ///< largest
  int poses = 0;        ///< poses evaluated
  int skipped = 0;      ///< poses left out as near-singular
};
inline constexpr double kRangeDetFraction = 0.05;
OperationalInertiaRange OperationalInertiaOverLimits(const LegModel& leg, int steps);

/// Inverse kinematics: the joint angles that put the foot at `foot_H` (m,
/// frame C), on the branch of leg.reference_posture_rad.
///  - The paper's chain (docs/theory.md section 1), closed form: the foot below the hip in the
///    link-1 frame, the knee theta3 in (0, pi), or in (-pi, 0) when the
///    reference posture's theta3 < 0.
///  - Any other chain, damped Gauss-Newton continued along the straight
///    line from the reference posture's foot to the target, so that the
///    answer is the one reached from the reference without crossing a
///    singular pose.
/// Returns false for a target out of reach, too near a singular pose, or
/// (numerically) reached only across a singularity, with the target and the
/// reason in `error` (when not null); `theta` is then left unchanged.
bool InverseKinematics(const LegModel& leg, const Vector3d& foot_H, Vector3d* theta,
                       std::string* error);

}  // namespace vic
