#include "vic/leg_dynamics.h"

#include <ceres/jet.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "vic/leg_dynamics_impl.h"

namespace vic {

#define VIC_INSTANTIATE_LEG_DYNAMICS(T)                                                 \
  template Vec3<T> ForwardKinematics<T>(const LegModel&, const Vec3<T>&);               \
  template Mat3<T> FootJacobian<T>(const LegModel&, const Vec3<T>&);                    \
  template Mat3<T> FootJacobianDot<T>(const LegModel&, const Vec3<T>&, const Vec3<T>&); \
  template Mat3<T> JointInertia<T>(const LegModel&, const Vec3<T>&);                    \
  template Vec3<T> GravityTorque<T>(const LegModel&, const Vec3<T>&);                   \
  template void EvaluateDynamics<T>(const LegModel&, const Vec3<T>&, const Vec3<T>&,    \
                                    DynamicsTerms<T>*);                                 \
  template void EvaluateDynamics<T>(const PreparedLeg&, const Vec3<T>&, const Vec3<T>&, \
                                    DynamicsTerms<T>*);                                 \
  template Vec3<T> InverseDynamics<T>(const LegModel&, const Vec3<T>&, const Vec3<T>&,  \
                                      const Vec3<T>&);                                  \
  template T PotentialEnergy<T>(const LegModel&, const Vec3<T>&);                       \
  template T KineticEnergy<T>(const LegModel&, const Vec3<T>&, const Vec3<T>&);

VIC_INSTANTIATE_LEG_DYNAMICS(double)
using Jet3 = ceres::Jet<double, 3>;
VIC_INSTANTIATE_LEG_DYNAMICS(Jet3)

PreparedLeg::PreparedLeg(const LegModel& leg)
    : leg_(&leg), constants_(internal::ComputeGeneralChainConstants(leg)) {}

bool OperationalSpace(const LegModel& leg, const Vector3d& theta, const Vector3d& thetad,
                      OperationalSpaceTerms* out, std::string* error) {
  const Matrix3d J = FootJacobian(leg, theta);
  const Eigen::FullPivLU<Matrix3d> lu(J);
  if (IsFootJacobianSingular(J.determinant(), leg)) {
    if (error) {
      std::ostringstream s;
      s << "the foot Jacobian is singular at theta = [" << theta.transpose()
        << "] rad (det J = " << J.determinant() << ")";
      *error = s.str();
    }
    return false;
  }
  const Matrix3d Jinv = lu.inverse();
  const Matrix3d M = JointInertia(leg, theta);
  const Matrix3d C = CoriolisMatrix(leg, theta, thetad);
  const Matrix3d Jdot = FootJacobianDot(leg, theta, thetad);
  out->Me = Jinv.transpose() * M * Jinv;
  out->Me = 0.5 * (out->Me + out->Me.transpose()).eval();
  out->Ce = Jinv.transpose() * (C - M * Jinv * Jdot) * Jinv;
  out->Ge = Jinv.transpose() * GravityTorque(leg, theta);
  return true;
}

Matrix3d OperationalInertiaRate(const LegModel& leg, const Vector3d& theta,
                                const Vector3d& thetad) {
  const Matrix3d A = FootJacobian(leg, theta).inverse();
  const Matrix3d Adot = -A * FootJacobianDot(leg, theta, thetad) * A;
  const Matrix3d M = JointInertia(leg, theta);
  const Matrix3d Mdot = InertiaRate(leg, theta, thetad);
  const Matrix3d R = Adot.transpose() * M * A + A.transpose() * Mdot * A + A.transpose() * M * Adot;
  return 0.5 * (R + R.transpose());
}

OperationalInertiaRange OperationalInertiaOverLimits(const LegModel& leg, int steps) {
  OperationalInertiaRange r;
  r.min_kg = std::numeric_limits<double>::infinity();
  r.max_kg = 0.0;
  double lo[3], hi[3];
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::isfinite(leg.joint[i].lower_rad) ? leg.joint[i].lower_rad : -M_PI;
    hi[i] = std::isfinite(leg.joint[i].upper_rad) ? leg.joint[i].upper_rad : M_PI;
  }
  const double l2 = leg.chain.segment_length_m[1], l3 = leg.chain.segment_length_m[2];
  const double det_floor = kRangeDetFraction * l2 * l3 * (l2 + l3);
  auto at = [&](int i, int k) {
    return steps < 2 ? lo[i] : lo[i] + (hi[i] - lo[i]) * k / (steps - 1);
  };
  for (int a = 0; a < steps; ++a) {
    for (int b = 0; b < steps; ++b) {
      for (int c = 0; c < steps; ++c) {
        const Vector3d theta(at(0, a), at(1, b), at(2, c));
        const Matrix3d J = FootJacobian(leg, theta);
        if (!(std::abs(J.determinant()) >= det_floor)) {
          ++r.skipped;
          continue;
        }
        const Matrix3d A = J.inverse();
        const Matrix3d Me = A.transpose() * JointInertia(leg, theta) * A;
        const Vector3d lambda =
            Eigen::SelfAdjointEigenSolver<Matrix3d>(0.5 * (Me + Me.transpose())).eigenvalues();
        r.min_kg = std::min(r.min_kg, lambda[0]);
        r.max_kg = std::max(r.max_kg, lambda[2]);
        ++r.poses;
      }
    }
  }
  return r;
}

}  // namespace vic
