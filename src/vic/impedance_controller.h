#pragma once
// The variable impedance controller of SPEC 5 [23] and the nonlinear
// disturbance observer of SPEC 6 [9]-[16]. Both are written with the
// joint-space terms of one dynamics evaluation (DynamicsTerms), so that the
// operational-space matrices never have to be formed explicitly:
//
//   C_e qd_e + G_e = J^-T (C thetad + G - M J^-1 Jdot thetad),
//   tau = J^T tau_e = M J^-1 (v - Jdot thetad) + C thetad + G - J^T f_hat.
//
// Templated on the scalar (double, ceres::Jet); header-only, allocation-free.

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "vic/gait.h"
#include "vic/leg_dynamics.h"

namespace vic {

/// Gains of the target impedance at one time (SPEC 7): H in kg, D in N s/m, K in N/m.
template <typename T>
struct ImpedanceGains {
  Mat3<T> H, D, K;
};

/// The controller's tracking errors e = q_e - q_ed (m) and ed (m/s), frame H.
template <typename T>
struct TrackingError {
  Vec3<T> e, ed;
};

/// SPEC 5: joint torque tau (N m) that makes the model leg behave as
///   H edd + D ed + K e = f_ext
/// given the estimate f_hat (N, frame H) of the contact force. `model` is the
/// controller's own evaluation at the measured (theta, thetad). `error`, when
/// not null, receives e and ed.
template <typename T>
Vec3<T> ImpedanceControlTorque(const DynamicsTerms<T>& model, const GaitSample& desired,
                               const ImpedanceGains<T>& gains, const Vec3<T>& f_hat,
                               TrackingError<T>* error = nullptr) {
  const Vec3<T> e = model.foot_H - desired.position_H.template cast<T>();
  const Vec3<T> ed = model.foot_velocity_H - desired.velocity_H.template cast<T>();
  // v = qdd_ed + H^-1 (f_hat - D ed - K e): the commanded foot acceleration.
  const Vec3<T> v = desired.acceleration_H.template cast<T>() +
                    gains.H.ldlt().solve(f_hat - gains.D * ed - gains.K * e);
  const Eigen::PartialPivLU<Mat3<T>> J_lu(model.J);
  const Vec3<T> thetadd_cmd = J_lu.solve(v - model.Jdot_thetadot);
  if (error) {
    error->e = e;
    error->ed = ed;
  }
  return model.M * thetadd_cmd + model.coriolis + model.gravity - model.J.transpose() * f_hat;
}

/// The nonlinear disturbance observer of SPEC 6 with constant gain X (s/kg):
///   p = X^-1 qd_e,  L = X^-1 M_e^-1,  f_hat = z + p,
///   zdot = -L z + L (C_e qd_e + G_e - tau_e - p).
/// For a constant contact force the estimate error decays as
/// d/dt (f - f_hat) = -L (f - f_hat).
template <typename T>
struct DisturbanceObserver {
  Matrix3d X_inv;  ///< X^-1 in kg/s

  explicit DisturbanceObserver(const Matrix3d& X) : X_inv(X.inverse()) {}

  /// f_hat = z + X^-1 qd_e, in N.
  Vec3<T> Estimate(const Vec3<T>& z, const DynamicsTerms<T>& model) const {
    return z + X_inv.template cast<T>() * model.foot_velocity_H;
  }

  /// The initial state z(0) = -p(0), so that f_hat(0) = 0.
  Vec3<T> InitialState(const DynamicsTerms<T>& model) const {
    return -(X_inv.template cast<T>() * model.foot_velocity_H);
  }

  /// The pieces of zdot = L (w - z - p) that depend on the state:
  /// L and w = C_e qd_e + G_e - tau_e, for the joint torque tau (N m) actually applied.
  void Terms(const DynamicsTerms<T>& model, const Vec3<T>& tau, Mat3<T>* L, Vec3<T>* w) const {
    const Eigen::PartialPivLU<Mat3<T>> J_lu(model.J);
    const Eigen::LLT<Mat3<T>> M_llt(model.M);
    // M_e^-1 = J M^-1 J^T.
    const Mat3<T> Me_inv = model.J * M_llt.solve(model.J.transpose());
    *L = X_inv.template cast<T>() * Me_inv;
    // w = J^-T (C thetad + G - tau) - M_e J^-1... written via M_e Jdot thetad:
    // C_e qd_e = J^-T (C thetad - M J^-1 Jdot thetad).
    const Vec3<T> joint = model.coriolis + model.gravity - tau -
                          model.M * J_lu.solve(model.Jdot_thetadot);
    *w = J_lu.transpose().solve(joint);
  }

  /// zdot in N/s.
  Vec3<T> Rate(const Vec3<T>& z, const DynamicsTerms<T>& model, const Vec3<T>& tau) const {
    Mat3<T> L;
    Vec3<T> w;
    Terms(model, tau, &L, &w);
    return L * (w - z - X_inv.template cast<T>() * model.foot_velocity_H);
  }
};

}  // namespace vic
