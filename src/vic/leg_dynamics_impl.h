#pragma once
// Definitions of the templated leg functions declared in leg_dynamics.h.
// Scalar-generic: `using std::sin` so that ceres::Jet finds its own overloads
// by argument-dependent lookup; constants enter as double, which Jet accepts.

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <type_traits>
#include <utility>

#include "vic/general_chain_dynamics_impl.h"
#include "vic/leg_dynamics.h"
#include "vic/sincos.h"

namespace vic {
namespace internal {

/// True for a ceres::Jet-like scalar (a value `a` and derivative lanes `v`).
template <typename T, typename = void>
struct HasJetLanes : std::false_type {};
template <typename T>
struct HasJetLanes<T, std::void_t<decltype(std::declval<T>().a), decltype(std::declval<T>().v)>>
    : std::true_type {};

/// sin and cos of the three joint angles in one SinCos3() call; on a Jet
/// the derivative lanes follow as in ceres::sin and ceres::cos (cos a v and
/// -sin a v). Any other scalar (an interval type, interval.h) uses its own
/// sin and cos, found by argument-dependent lookup.
template <typename T>
void SinCosOf(const Vec3<T>& theta, T s[3], T c[3]) {
  if constexpr (std::is_same_v<T, double>) {
    // Straight into s and c, with no copy: small enough for GCC to inline.
    const double a[3] = {theta[0], theta[1], theta[2]};
    SinCos3(a, s, c);
  } else if constexpr (HasJetLanes<T>::value) {
    const double a[3] = {ScalarValue(theta[0]), ScalarValue(theta[1]), ScalarValue(theta[2])};
    double sv[3], cv[3];
    SinCos3(a, sv, cv);
    for (int i = 0; i < 3; ++i) {
      s[i] = theta[i];
      s[i].a = sv[i];
      s[i].v = cv[i] * theta[i].v;
      c[i] = theta[i];
      c[i].a = cv[i];
      c[i].v = -sv[i] * theta[i].v;
    }
  } else {
    using std::cos;
    using std::sin;
    for (int i = 0; i < 3; ++i) {
      s[i] = sin(theta[i]);
      c[i] = cos(theta[i]);
    }
  }
}

/// The leg's frames at one configuration theta, all in frame H.
template <typename T>
struct LegFrames {
  Mat3<T> R[3];       // orientation of link i's frame
  Vec3<T> axis[3];    // joint i's axis
  Vec3<T> origin[3];  // joint i's position (link i's frame origin)
  Vec3<T> com[3];     // link i's centre of mass
  Vec3<T> foot;
};

/// Rotation of angle theta (sine s, cosine c) about the unit axis a
/// (Rodrigues: I + s [a]x + (1 - c) [a]x^2).
template <typename T>
Mat3<T> AxisRotation(const Vector3d& a, const T& s, const T& c) {
  const T v = T(1.0) - c;
  Mat3<T> R;
  R(0, 0) = c + v * (a.x() * a.x());
  R(1, 1) = c + v * (a.y() * a.y());
  R(2, 2) = c + v * (a.z() * a.z());
  R(0, 1) = v * (a.x() * a.y()) - s * a.z();
  R(1, 0) = v * (a.x() * a.y()) + s * a.z();
  R(0, 2) = v * (a.x() * a.z()) + s * a.y();
  R(2, 0) = v * (a.x() * a.z()) - s * a.y();
  R(1, 2) = v * (a.y() * a.z()) - s * a.x();
  R(2, 1) = v * (a.y() * a.z()) + s * a.x();
  return R;
}

/// The paper chain's frames (docs/theory.md section 1) in closed form.
template <typename T>
void ComputePaperFrames(const LegModel& leg, const Vec3<T>& theta, LegFrames<T>* f) {
  using std::cos;
  using std::sin;
  const std::array<double, 3>& l = leg.chain.segment_length_m;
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
  f->origin[1] = -l[0] * R1.col(1);
  f->origin[2] = f->origin[1] - l[1] * f->R[1].col(2);
  f->foot = f->origin[2] - l[2] * f->R[2].col(2);
}

/// Any chain's frames (leg_model.h): joint i's frame is link i-1's turned
/// by the fixed origin rotation, then by theta_i about its axis.
template <typename T>
void ComputeGeneralFrames(const LegModel& leg, const Vec3<T>& theta, LegFrames<T>* f) {
  T sn[3], cs[3];
  SinCosOf(theta, sn, cs);
  for (int i = 0; i < 3; ++i) {
    const JointModel& jt = leg.joint[i];
    const Mat3<T> fixed = leg.chain.fixed_rotation[i].template cast<T>();
    const Mat3<T> B = i == 0 ? fixed : Mat3<T>(f->R[i - 1] * fixed);
    if (i == 0) {
      f->origin[0].setZero();
    } else {
      f->origin[i] = f->origin[i - 1] + f->R[i - 1] * jt.origin_xyz_m.template cast<T>();
    }
    f->axis[i] = B * jt.axis.template cast<T>();
    f->R[i] = B * AxisRotation(jt.axis, sn[i], cs[i]);
  }
  f->foot = f->origin[2] + f->R[2] * leg.foot_m.template cast<T>();
}

template <typename T>
void ComputeFrames(const LegModel& leg, const Vec3<T>& theta, LegFrames<T>* f) {
  if (leg.chain.paper) {
    ComputePaperFrames(leg, theta, f);
  } else {
    ComputeGeneralFrames(leg, theta, f);
  }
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
    M(i, i) += leg.joint[i].armature_kgm2;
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
  // Axis 3 turns with w2; on the paper chain it is parallel to axis 2, so
  // w2 x a3 = w1 x a3 (written so, for the bits of the closed form).
  const Vec3<T> adot2 = leg.chain.paper ? w1.cross(f.axis[2]) : w2.cross(f.axis[2]);
  const Vec3<T> adot[3] = {Vec3<T>::Zero(), w1.cross(f.axis[1]), adot2};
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

namespace internal {

/// EvaluateDynamics() on the paper's chain. A body of its own, apart from
/// the general chain's dispatch: with both in one body GCC no longer
/// inlined SinCosOf() and the paper step was 8 % slower than before the
/// general chain existed (bench/sim_bench.cpp, builds run alternately).
template <typename T>
void EvaluatePaperDynamics(const LegModel& leg, const Vec3<T>& theta, const Vec3<T>& thetad,
                           DynamicsTerms<T>* out) {
  T sn[3], cs[3];
  SinCosOf(theta, sn, cs);
  // The hot path, written out by hand (the generic functions above are its
  // reference in the tests). Everything is computed in frame P, the hip
  // link's frame (H turned by theta1 about x): there the joint axes are
  // a1 = x, a2 = a3 = y, so every Jacobian column is a cross product with a
  // unit axis, and M does not depend on theta1 at all. The Newton-Euler
  // recursion holds in any frame fixed at this instant, so C thetad is also
  // computed in P; vectors go back to H through R1 at the end.
  using std::cos;
  using std::sin;
  const double l1 = leg.chain.segment_length_m[0], l2 = leg.chain.segment_length_m[1],
               l3 = leg.chain.segment_length_m[2];
  const double m1 = leg.link[0].mass_kg, m2 = leg.link[1].mass_kg, m3 = leg.link[2].mass_kg;
  const T &s1 = sn[0], &c1 = cs[0], &s2 = sn[1], &c2 = cs[1], &s3 = sn[2], &c3 = cs[2];
  const T s23 = s2 * c3 + c2 * s3, c23 = c2 * c3 - s2 * s3;
  const T zero(0.0);
  // Ry(a) v, for the thigh (a = theta2) and calf (a = theta2 + theta3) frames.
  auto rot_y = [](const T& c, const T& s, const Vector3d& v) {
    return Vec3<T>(c * v[0] + s * v[2], T(v[1]), -s * v[0] + c * v[2]);
  };
  // Ry(a) I Ry(a)^T written out: a turn about y keeps I_yy, turns (I_xy, I_zy)
  // as a vector and the x-z block as a 2x2 tensor (a third of the flops of
  // two 3x3 products).
  auto turn_inertia = [](const T& c, const T& s, const Matrix3d& I) {
    const double xx = I(0, 0), xz = I(0, 2), zz = I(2, 2), xy = I(0, 1), zy = I(2, 1);
    const T cc = c * c, ss = s * s, cs = c * s;
    Mat3<T> R;
    R(0, 0) = cc * xx + T(2.0) * cs * xz + ss * zz;
    R(2, 2) = ss * xx - T(2.0) * cs * xz + cc * zz;
    R(0, 2) = R(2, 0) = cs * (zz - xx) + (cc - ss) * xz;
    R(0, 1) = R(1, 0) = c * xy + s * zy;
    R(2, 1) = R(1, 2) = -s * xy + c * zy;
    R(1, 1) = T(I(1, 1));
    return R;
  };

  // Joint origins, foot and centres of mass in P (o1 = 0).
  const Vec3<T> o2(zero, T(-l1), zero);
  const Vec3<T> o3(-l2 * s2, T(-l1), -l2 * c2);
  const Vec3<T> foot = o3 + Vec3<T>(-l3 * s23, zero, -l3 * c23);
  const Vec3<T> p1 = leg.link[0].com_m.template cast<T>();
  const Vec3<T> r2 = rot_y(c2, s2, leg.link[1].com_m);    // p2 - o2
  const Vec3<T> r3 = rot_y(c23, s23, leg.link[2].com_m);  // p3 - o3
  const Vec3<T> p2 = o2 + r2, p3 = o3 + r3;
  const Mat3<T> I1 = leg.link[0].inertia_kgm2.template cast<T>();
  const Mat3<T> I2 = turn_inertia(c2, s2, leg.link[1].inertia_kgm2);
  const Mat3<T> I3 = turn_inertia(c23, s23, leg.link[2].inertia_kgm2);

  // Centre-of-mass Jacobian columns, a_j x (p_i - o_j), have a zero entry
  // each (x x v = (0, -v_z, v_y), y x v = (v_z, 0, -v_x)); IEEE arithmetic
  // may not drop a product with a literal zero, so the dot products below
  // are written out on the non-zero entries.
  auto xx_dot = [](const Vec3<T>& a, const Vec3<T>& b) { return a[1] * b[1] + a[2] * b[2]; };
  auto xy_dot = [](const Vec3<T>& a, const Vec3<T>& b) { return -a[1] * b[0]; };
  auto yy_dot = [](const Vec3<T>& a, const Vec3<T>& b) { return a[0] * b[0] + a[2] * b[2]; };
  const Vec3<T> q2c = p3 - o2;  // calf centre of mass from the hip pitch joint

  // M = sum m Jv^T Jv + Jw^T I Jw, with Jw = [x], [x y], [x y y] (docs/theory.md section 2).
  Mat3<T>& M = out->M;
  M(0, 0) = m1 * xx_dot(p1, p1) + m2 * xx_dot(p2, p2) + m3 * xx_dot(p3, p3) + I1(0, 0) + I2(0, 0) +
            I3(0, 0);
  M(0, 1) = m2 * xy_dot(p2, r2) + m3 * xy_dot(p3, q2c) + I2(0, 1) + I3(0, 1);
  M(0, 2) = m3 * xy_dot(p3, r3) + I3(0, 1);
  M(1, 1) = m2 * yy_dot(r2, r2) + m3 * yy_dot(q2c, q2c) + I2(1, 1) + I3(1, 1);
  M(1, 2) = m3 * yy_dot(q2c, r3) + I3(1, 1);
  M(2, 2) = m3 * yy_dot(r3, r3) + I3(1, 1);
  // Rotor inertia on the diagonal (docs/theory.md section 2); + 0.0 when
  // there is none, which leaves every bit of M as it was.
  M(0, 0) += leg.joint[0].armature_kgm2;
  M(1, 1) += leg.joint[1].armature_kgm2;
  M(2, 2) += leg.joint[2].armature_kgm2;
  M(1, 0) = M(0, 1);
  M(2, 0) = M(0, 2);
  M(2, 1) = M(1, 2);

  // G_j = g sum_i m_i (a_j x (p_i - o_j)) . z_H, with z_H = (0, s1, c1) in P:
  // (x x v) . z_H = v_y c1 - v_z s1 and (y x v) . z_H = -v_x c1.
  const double g = kGravity_m_per_s2;
  auto x_up = [&](const Vec3<T>& v) { return v[1] * c1 - v[2] * s1; };
  out->gravity = Vec3<T>(g * (m1 * x_up(p1) + m2 * x_up(p2) + m3 * x_up(p3)),
                         -g * c1 * (m2 * r2[0] + m3 * q2c[0]), -g * c1 * m3 * r3[0]);

  // Newton-Euler with thetadd = 0 and no gravity, for C thetad and Jdot
  // thetad. In P: w1 = (q1, 0, 0), w2 = (q1, q2, 0), w3 = (q1, q2 + q3, 0),
  // wdot2 = (0, 0, q1 q2), wdot3 = (0, 0, q1 (q2 + q3)); the products with
  // their zero entries are left out.
  const T& q1 = thetad[0];
  const T q2 = thetad[1];
  const T q23 = thetad[1] + thetad[2];
  const T wz2 = q1 * q2, wz3 = q1 * q23;
  // (a, b, 0) x v and (0, 0, c) x v.
  auto w_cross = [](const T& a, const T& b, const Vec3<T>& v) {
    return Vec3<T>(b * v[2], -a * v[2], a * v[1] - b * v[0]);
  };
  auto z_cross = [&](const T& c, const Vec3<T>& v) { return Vec3<T>(-c * v[1], c * v[0], zero); };
  // Centripetal plus tangential acceleration of a point at r from the joint.
  auto accel = [&](const T& a, const T& b, const T& c, const Vec3<T>& r) {
    return Vec3<T>(z_cross(c, r) + w_cross(a, b, w_cross(a, b, r)));
  };
  const Vec3<T> d23 = o3 - o2, d3f = foot - o3;
  const Vec3<T> a_o2(zero, l1 * q1 * q1, zero);  // w1 x (w1 x o2), o2 = (0, -l1, 0)
  const Vec3<T> a_o3 = a_o2 + accel(q1, q2, wz2, d23);
  const Vec3<T> a_foot = a_o3 + accel(q1, q23, wz3, d3f);
  const Vec3<T> F1 = m1 * w_cross(q1, zero, w_cross(q1, zero, p1));
  const Vec3<T> F2 = m2 * (a_o2 + accel(q1, q2, wz2, r2));
  const Vec3<T> F3 = m3 * (a_o3 + accel(q1, q23, wz3, r3));
  // N = I wdot + w x (I w).
  auto euler = [&](const Mat3<T>& I, const T& a, const T& b, const T& c) {
    const Vec3<T> Iw(I(0, 0) * a + I(0, 1) * b, I(1, 0) * a + I(1, 1) * b,
                     I(2, 0) * a + I(2, 1) * b);
    return Vec3<T>(c * I.col(2) + w_cross(a, b, Iw));
  };
  const Vec3<T> N1 = w_cross(q1, zero, Vec3<T>(I1(0, 0) * q1, I1(1, 0) * q1, I1(2, 0) * q1));
  const Vec3<T> N2 = euler(I2, q1, q2, wz2);
  const Vec3<T> N3 = euler(I3, q1, q23, wz3);
  // Inward pass: moments about each joint.
  const Vec3<T> n3 = N3 + r3.cross(F3);
  const Vec3<T> n2 = N2 + r2.cross(F2) + n3 + d23.cross(F3);
  const Vec3<T> f2 = F2 + F3;
  // Only the x entry of the hip moment is a joint torque.
  const T n1x = N1[0] + (p1[1] * F1[2] - p1[2] * F1[1]) + n2[0] + (-l1) * f2[2];
  out->coriolis = Vec3<T>(n1x, n2[1], n3[1]);

  // Back to H: R1 v = (v_x, c1 v_y - s1 v_z, s1 v_y + c1 v_z).
  auto to_H = [&](const T& x, const T& y, const T& z) {
    return Vec3<T>(x, c1 * y - s1 * z, s1 * y + c1 * z);
  };
  const Vec3<T> d2f = foot - o2;
  out->foot_H = to_H(foot[0], foot[1], foot[2]);
  out->J.col(0) = to_H(zero, -foot[2], foot[1]);
  out->J.col(1) = to_H(d2f[2], zero, -d2f[0]);
  out->J.col(2) = to_H(d3f[2], zero, -d3f[0]);
  out->Jdot_thetadot = to_H(a_foot[0], a_foot[1], a_foot[2]);
  out->foot_velocity_H = out->J * thetad;
  // sum m_i a_ci with thetadd = 0 is F1 + F2 + F3; z_H = (0, s1, c1) in P.
  out->vertical_momentum_rate = s1 * (F1[1] + F2[1] + F3[1]) + c1 * (F1[2] + F2[2] + F3[2]);
}

}  // namespace internal

template <typename T>
void EvaluateDynamics(const LegModel& leg, const Vec3<T>& theta, const Vec3<T>& thetad,
                      DynamicsTerms<T>* out) {
  if (leg.chain.paper) return internal::EvaluatePaperDynamics(leg, theta, thetad, out);
  T sn[3], cs[3];
  internal::SinCosOf(theta, sn, cs);
  internal::EvaluateGeneralDynamics(leg, internal::ComputeGeneralChainConstants(leg), sn, cs,
                                    thetad, out);
}

template <typename T>
void EvaluateDynamics(const PreparedLeg& prepared, const Vec3<T>& theta, const Vec3<T>& thetad,
                      DynamicsTerms<T>* out) {
  const LegModel& leg = prepared.leg();
  if (leg.chain.paper) return internal::EvaluatePaperDynamics(leg, theta, thetad, out);
  T sn[3], cs[3];
  internal::SinCosOf(theta, sn, cs);
  internal::EvaluateGeneralDynamics(leg, prepared.constants(), sn, cs, thetad, out);
}

template <typename T>
Vec3<T> InverseDynamics(const LegModel& leg, const Vec3<T>& theta, const Vec3<T>& thetad,
                        const Vec3<T>& thetadd) {
  internal::LegFrames<T> f;
  internal::ComputeFrames(leg, theta, &f);
  Vec3<T> tau = internal::NewtonEuler(leg, f, thetad, thetadd, static_cast<Vec3<T>*>(nullptr)) +
                internal::GravityFromFrames(leg, f);
  for (int i = 0; i < 3; ++i) tau[i] += leg.joint[i].armature_kgm2 * thetadd[i];
  return tau;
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
