#pragma once
// Definitions of the templated leg functions declared in leg_dynamics.h.
// Scalar-generic: `using std::sin` so that ceres::Jet finds its own overloads
// by argument-dependent lookup; constants enter as double, which Jet accepts.

#include <cmath>

#include <Eigen/Geometry>

#include "vic/leg_dynamics.h"

namespace vic {
namespace internal {

/// The leg's frames at one configuration theta, all in frame H.
template <typename T>
struct LegFrames {
  Mat3<T> R[3];   // orientation of link i's frame
  Vec3<T> axis[3];  // joint i's axis
  Vec3<T> origin[3];  // joint i's position (link i's frame origin)
  Vec3<T> com[3];     // link i's centre of mass
  Vec3<T> foot;
};

template <typename T>
void ComputeFrames(const LegModel& leg, const Vec3<T>& theta, LegFrames<T>* f) {
  using std::cos;
  using std::sin;
  const T c1 = cos(theta[0]), s1 = sin(theta[0]);
  const T c2 = cos(theta[1]), s2 = sin(theta[1]);
  const T c23 = cos(theta[1] + theta[2]), s23 = sin(theta[1] + theta[2]);
  // R1 = Rx(theta1); R2 = R1 Ry(theta2); R3 = R1 Ry(theta2 + theta3).
  Mat3<T>& R1 = f->R[0];
  R1 << T(1.0), T(0.0), T(0.0), T(0.0), c1, -s1, T(0.0), s1, c1;
  Mat3<T> Ry2, Ry23;
  Ry2 << c2, T(0.0), s2, T(0.0), T(1.0), T(0.0), -s2, T(0.0), c2;
  Ry23 << c23, T(0.0), s23, T(0.0), T(1.0), T(0.0), -s23, T(0.0), c23;
  f->R[1] = R1 * Ry2;
  f->R[2] = R1 * Ry23;
  f->axis[0] = Vec3<T>(T(1.0), T(0.0), T(0.0));
  f->axis[1] = R1.col(1);
  f->axis[2] = R1.col(1);
  f->origin[0].setZero();
  f->origin[1] = -leg.length_m[0] * R1.col(1);
  f->origin[2] = f->origin[1] - leg.length_m[1] * f->R[1].col(2);
  f->foot = f->origin[2] - leg.length_m[2] * f->R[2].col(2);
  for (int i = 0; i < 3; ++i) {
    f->com[i] = f->origin[i] + f->R[i] * leg.link[i].com_m.template cast<T>();
  }
}

/// Linear-velocity Jacobian column of joint j for a point p: a_j x (p - o_j).
template <typename T>
Vec3<T> PointJacobianColumn(const LegFrames<T>& f, int j, const Vec3<T>& p) {
  return f.axis[j].cross(p - f.origin[j]);
}

template <typename T>
Mat3<T> InertiaFromFrames(const LegModel& leg, const LegFrames<T>& f) {
  Mat3<T> M = Mat3<T>::Zero();
  for (int i = 0; i < 3; ++i) {
    const double m = leg.link[i].mass_kg;
    Mat3<T> Jv = Mat3<T>::Zero();
    Mat3<T> Jw = Mat3<T>::Zero();
    for (int j = 0; j <= i; ++j) {
      Jv.col(j) = PointJacobianColumn(f, j, f.com[i]);
      Jw.col(j) = f.axis[j];
    }
    const Mat3<T> I_H = f.R[i] * leg.link[i].inertia_kgm2.template cast<T>() * f.R[i].transpose();
    M.noalias() += m * (Jv.transpose() * Jv);
    M.noalias() += Jw.transpose() * I_H * Jw;
  }
  // Symmetric by construction; make it exactly so against round-off.
  return T(0.5) * (M + M.transpose());
}

template <typename T>
Vec3<T> GravityFromFrames(const LegModel& leg, const LegFrames<T>& f) {
  // G_j = dP/dtheta_j = sum_i m_i g dz_ci/dtheta_j.
  Vec3<T> G = Vec3<T>::Zero();
  for (int i = 0; i < 3; ++i) {
    const double mg = leg.link[i].mass_kg * kGravity_m_per_s2;
    for (int j = 0; j <= i; ++j) G[j] += mg * PointJacobianColumn(f, j, f.com[i])[2];
  }
  return G;
}

/// Recursive Newton-Euler in frame H without gravity: returns
/// M thetadd + C thetad and, if requested, the foot's acceleration J thetadd + Jdot thetad.
template <typename T>
Vec3<T> NewtonEuler(const LegModel& leg, const LegFrames<T>& f, const Vec3<T>& thetad,
                    const Vec3<T>& thetadd, Vec3<T>* foot_acceleration) {
  Vec3<T> w[3], wd[3], ao[3], F[3], N[3];
  // Outward pass: angular velocity and acceleration, origin accelerations.
  w[0] = f.axis[0] * thetad[0];
  wd[0] = f.axis[0] * thetadd[0];
  ao[0].setZero();
  for (int i = 1; i < 3; ++i) {
    const Vec3<T> spin = f.axis[i] * thetad[i];
    w[i] = w[i - 1] + spin;
    wd[i] = wd[i - 1] + f.axis[i] * thetadd[i] + w[i - 1].cross(spin);
    const Vec3<T> r = f.origin[i] - f.origin[i - 1];
    ao[i] = ao[i - 1] + wd[i - 1].cross(r) + w[i - 1].cross(w[i - 1].cross(r));
  }
  for (int i = 0; i < 3; ++i) {
    const Vec3<T> rc = f.com[i] - f.origin[i];
    const Vec3<T> ac = ao[i] + wd[i].cross(rc) + w[i].cross(w[i].cross(rc));
    const Mat3<T> I_H = f.R[i] * leg.link[i].inertia_kgm2.template cast<T>() * f.R[i].transpose();
    F[i] = leg.link[i].mass_kg * ac;
    N[i] = I_H * wd[i] + w[i].cross(I_H * w[i]);
  }
  if (foot_acceleration) {
    const Vec3<T> r = f.foot - f.origin[2];
    *foot_acceleration = ao[2] + wd[2].cross(r) + w[2].cross(w[2].cross(r));
  }
  // Inward pass: force and moment (about the joint) each link transmits.
  Vec3<T> tau;
  Vec3<T> force = Vec3<T>::Zero(), moment = Vec3<T>::Zero();
  for (int i = 2; i >= 0; --i) {
    const Vec3<T> rc = f.com[i] - f.origin[i];
    Vec3<T> n = N[i] + rc.cross(F[i]) + moment;
    if (i < 2) n += (f.origin[i + 1] - f.origin[i]).cross(force);
    force = F[i] + force;
    moment = n;
    tau[i] = f.axis[i].dot(n);
  }
  return tau;
}

}  // namespace internal

template <typename T>
Vec3<T> ForwardKinematics(const LegModel& leg, const Vec3<T>& theta) {
  internal::LegFrames<T> f;
  internal::ComputeFrames(leg, theta, &f);
  return f.foot;
}

template <typename T>
Mat3<T> FootJacobian(const LegModel& leg, const Vec3<T>& theta) {
  internal::LegFrames<T> f;
  internal::ComputeFrames(leg, theta, &f);
  Mat3<T> J;
  for (int j = 0; j < 3; ++j) J.col(j) = internal::PointJacobianColumn(f, j, f.foot);
  return J;
}

template <typename T>
Mat3<T> FootJacobianDot(const LegModel& leg, const Vec3<T>& theta, const Vec3<T>& thetad) {
  internal::LegFrames<T> f;
  internal::ComputeFrames(leg, theta, &f);
  Mat3<T> J;
  for (int j = 0; j < 3; ++j) J.col(j) = internal::PointJacobianColumn(f, j, f.foot);
  const Vec3<T> v_foot = J * thetad;
  // d/dt [a_j x (p - o_j)] = adot_j x (p - o_j) + a_j x (v_p - v_oj).
  const Vec3<T> w1 = f.axis[0] * thetad[0];
  const Vec3<T> w2 = w1 + f.axis[1] * thetad[1];
  const Vec3<T> adot[3] = {Vec3<T>::Zero(), w1.cross(f.axis[1]), w1.cross(f.axis[2])};
  const Vec3<T> v_origin[3] = {Vec3<T>::Zero(), w1.cross(f.origin[1]),
                               w1.cross(f.origin[1]) + w2.cross(f.origin[2] - f.origin[1])};
  Mat3<T> Jdot;
  for (int j = 0; j < 3; ++j) {
    Jdot.col(j) = adot[j].cross(f.foot - f.origin[j]) + f.axis[j].cross(v_foot - v_origin[j]);
  }
  return Jdot;
}

template <typename T>
Mat3<T> JointInertia(const LegModel& leg, const Vec3<T>& theta) {
  internal::LegFrames<T> f;
  internal::ComputeFrames(leg, theta, &f);
  return internal::InertiaFromFrames(leg, f);
}

template <typename T>
Vec3<T> GravityTorque(const LegModel& leg, const Vec3<T>& theta) {
  internal::LegFrames<T> f;
  internal::ComputeFrames(leg, theta, &f);
  return internal::GravityFromFrames(leg, f);
}

template <typename T>
void EvaluateDynamics(const LegModel& leg, const Vec3<T>& theta, const Vec3<T>& thetad,
                      DynamicsTerms<T>* out) {
  internal::LegFrames<T> f;
  internal::ComputeFrames(leg, theta, &f);
  out->M = internal::InertiaFromFrames(leg, f);
  out->gravity = internal::GravityFromFrames(leg, f);
  out->coriolis = internal::NewtonEuler(leg, f, thetad, Vec3<T>::Zero().eval(),
                                        &out->Jdot_thetadot);
  out->foot_H = f.foot;
  for (int j = 0; j < 3; ++j) out->J.col(j) = internal::PointJacobianColumn(f, j, f.foot);
  out->foot_velocity_H = out->J * thetad;
}

template <typename T>
Vec3<T> InverseDynamics(const LegModel& leg, const Vec3<T>& theta, const Vec3<T>& thetad,
                        const Vec3<T>& thetadd) {
  internal::LegFrames<T> f;
  internal::ComputeFrames(leg, theta, &f);
  return internal::NewtonEuler(leg, f, thetad, thetadd, static_cast<Vec3<T>*>(nullptr)) +
         internal::GravityFromFrames(leg, f);
}

template <typename T>
T PotentialEnergy(const LegModel& leg, const Vec3<T>& theta) {
  internal::LegFrames<T> f;
  internal::ComputeFrames(leg, theta, &f);
  T P = T(0.0);
  for (int i = 0; i < 3; ++i) P += leg.link[i].mass_kg * kGravity_m_per_s2 * f.com[i][2];
  return P;
}

template <typename T>
T KineticEnergy(const LegModel& leg, const Vec3<T>& theta, const Vec3<T>& thetad) {
  return T(0.5) * thetad.dot(JointInertia(leg, theta) * thetad);
}

}  // namespace vic
