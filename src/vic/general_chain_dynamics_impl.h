#pragma once
// EvaluateDynamics on any three-revolute chain (leg_model.h), the general
// chain's hot path; included by leg_dynamics_impl.h, whose generic frame
// functions are its reference in the tests.
//
// Indices count from 0 here: joint k turns link k (0: hip, 1: thigh, 2:
// calf) about u_k, its axis in its own frame. Everything is computed in
// frame P, link 0's frame at this instant (frame C turned by joint 0),
// where joint 0's and joint 1's axes and joint 1's origin are constant,
// and every inertia product is taken in its own link's frame, where the
// tensor is constant: for link k at orientation Q_k in P,
// a_i . (I_k a_j) = b_ki . (I_loc b_kj) with b_ki = Q_k^T a_i, joint i's
// axis in link k's frame. With v_ki = a_i x (c_k - o_i), link k's centre of
// mass Jacobian column (docs/theory.md section 2),
//   M_ij = sum_{k >= max(i, j)} b_ki . (I_loc b_kj) + m_k v_ki . v_kj,
//   G_j  = g z . sum_{k >= j} m_k v_kj,
//   (C thetad)_j = sum_{k >= j} b_kj . N_k + v_kj . F_k,
// where F_k = m_k (c_k's acceleration) and N_k = I_loc wdot_k + w_k x
// (I_loc w_k) (link k's frame) come from the Newton-Euler outward pass
// with thetadd = 0 and no gravity; link 0 turns about a fixed axis and so
// adds nothing to C thetad. Vectors go back to C through joint 0's turn.
// Nothing allocates; every size is fixed.
//
// One body of code serves two kinds of chain: any chain, with each turn a
// full matrix and each axis a vector, and an aligned x-y-y chain (axes
// +-x, +-y, +-y, joint frames not rotated: the quadruped URDFs of
// data/robots/), with each turn a rotation about a coordinate axis and each
// axis a compile-time unit vector (AxisTurn, UnitAxis), so that products
// with their known zeros and ones are not computed. The tests compare the
// two kinds on the same leg (general_chain_test.cpp).

#include <array>
#include <utility>

#include "vic/leg_dynamics.h"

namespace vic {
namespace internal {

// The hot path works on plain three-entry structs of its own, every entry a
// separate scalar: Eigen's two-wide packets on a 3-vector store entries one
// by one and load them back in pairs, which stalls the processor's store
// forwarding on every step of a chain of small products.

/// A 3-vector of scalars T (a point, an axis or a velocity, in the frame the
/// code names).
template <typename T>
struct V3 {
  T x, y, z;
};
/// A 3x3 matrix, column-major as Eigen's: m[r + 3 c].
template <typename T>
struct M3 {
  T m[9];
};

template <typename A, typename B>
using SumOf = decltype(std::declval<A>() + std::declval<B>());
template <typename A, typename B>
using ProductOf = decltype(std::declval<A>() * std::declval<B>());

inline V3<double> AsV3(const Vector3d& v) { return {v[0], v[1], v[2]}; }
inline M3<double> AsM3(const Matrix3d& A) {
  M3<double> r;
  for (int k = 0; k < 9; ++k) r.m[k] = A(k);
  return r;
}
template <typename T>
Vec3<T> ToEigen(const V3<T>& v) {
  return Vec3<T>(v.x, v.y, v.z);
}

template <typename A, typename B>
V3<SumOf<A, B>> operator+(const V3<A>& a, const V3<B>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <typename A, typename B>
V3<SumOf<A, B>> operator-(const V3<A>& a, const V3<B>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
/// s a for a scalar s.
template <typename S, typename A>
V3<ProductOf<S, A>> Scale(const S& s, const V3<A>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <typename A, typename B>
ProductOf<A, B> Dot(const V3<A>& a, const V3<B>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename A, typename B>
V3<ProductOf<A, B>> Cross(const V3<A>& a, const V3<B>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// A x and A^T x.
template <typename A, typename B>
V3<ProductOf<A, B>> Apply(const M3<A>& R, const V3<B>& x) {
  const auto& m = R.m;
  return {m[0] * x.x + m[3] * x.y + m[6] * x.z, m[1] * x.x + m[4] * x.y + m[7] * x.z,
          m[2] * x.x + m[5] * x.y + m[8] * x.z};
}
template <typename A, typename B>
V3<ProductOf<A, B>> ApplyTranspose(const M3<A>& R, const V3<B>& x) {
  const auto& m = R.m;
  return {m[0] * x.x + m[1] * x.y + m[2] * x.z, m[3] * x.x + m[4] * x.y + m[5] * x.z,
          m[6] * x.x + m[7] * x.y + m[8] * x.z};
}

/// Joint i's frame in link i-1's at sin s and cos c of theta_i (ChainShape).
template <typename T>
M3<T> JointTurn(const ChainShape& ch, int i, const T& s, const T& c) {
  M3<T> R;
  for (int k = 0; k < 9; ++k) {
    R.m[k] = ch.turn_fixed[i](k) + c * ch.turn_cos[i](k) + s * ch.turn_sin[i](k);
  }
  return R;
}

/// The same turn when the joint's origin is not rotated and its axis is
/// +-e_K (ChainShape::aligned_axis): a rotation about coordinate axis K by
/// the angle whose sine is s and cosine c. Its
/// products with a vector take 4 multiplications instead of 9, and
/// building it takes none: most legs' chains are of this kind (hip roll
/// about x, hip pitch and knee about y).
template <int K, typename T>
struct AxisTurn {
  T s, c;
};

// Apply and ApplyTranspose of a turn about x, y or z: of the coordinates
// (p, q) = (y, z), (z, x), (x, y) in turn, (c p - s q, s p + c q).
template <int K, typename T, typename B>
V3<ProductOf<T, B>> Apply(const AxisTurn<K, T>& R, const V3<B>& x) {
  using P = ProductOf<T, B>;
  if constexpr (K == 0) {
    return {P(x.x), R.c * x.y - R.s * x.z, R.s * x.y + R.c * x.z};
  } else if constexpr (K == 1) {
    return {R.c * x.x + R.s * x.z, P(x.y), R.c * x.z - R.s * x.x};
  } else {
    return {R.c * x.x - R.s * x.y, R.s * x.x + R.c * x.y, P(x.z)};
  }
}
template <int K, typename T, typename B>
V3<ProductOf<T, B>> ApplyTranspose(const AxisTurn<K, T>& R, const V3<B>& x) {
  return Apply(AxisTurn<K, T>{-R.s, R.c}, x);
}

/// R^T z: the parent frame's z axis in the turned frame (R's last row).
template <typename T>
V3<T> ParentZ(const M3<T>& R) {
  return {R.m[2], R.m[5], R.m[8]};
}
template <int K, typename T>
V3<T> ParentZ(const AxisTurn<K, T>& R) {
  if constexpr (K == 0) {
    return {T(0.0), R.s, R.c};
  } else if constexpr (K == 1) {
    return {-R.s, T(0.0), R.c};
  } else {
    return {T(0.0), T(0.0), T(1.0)};
  }
}

/// Acceleration of a point at r from a body origin accelerating at a0 on a
/// body turning at w (|w|^2 = ww) with angular acceleration wd:
/// a0 + wd x r + w x (w x r), the last term as w (w . r) - ww r.
template <typename T>
inline V3<T> PointAcceleration(const V3<T>& a0, const V3<T>& w, const T& ww, const V3<T>& wd,
                               const V3<T>& r) {
  return a0 + Cross(wd, r) + Scale(Dot(w, r), w) - Scale(ww, r);
}

/// e_K, a joint axis known at compile time (a joint of an aligned chain,
/// its sign taken out: EvaluateGeneralDynamics). Products with it pick or
/// swap entries instead of multiplying.
template <int K>
struct UnitAxis {};

template <int K>
V3<double> AsV3(UnitAxis<K>) {
  return {K == 0 ? 1.0 : 0.0, K == 1 ? 1.0 : 0.0, K == 2 ? 1.0 : 0.0};
}
template <int K, typename B>
const B& Entry(const V3<B>& v) {
  if constexpr (K == 0) {
    return v.x;
  } else if constexpr (K == 1) {
    return v.y;
  } else {
    return v.z;
  }
}
template <int K, typename B>
B Dot(UnitAxis<K>, const V3<B>& v) {
  return Entry<K>(v);
}
template <int K, typename B>
B Dot(const V3<B>& v, UnitAxis<K>) {
  return Entry<K>(v);
}
/// e_K x v.
template <int K, typename B>
V3<B> Cross(UnitAxis<K>, const V3<B>& v) {
  if constexpr (K == 0) {
    return {B(0.0), -v.z, v.y};
  } else if constexpr (K == 1) {
    return {v.z, B(0.0), -v.x};
  } else {
    return {-v.y, v.x, B(0.0)};
  }
}
/// v x e_K.
template <int K, typename B>
V3<B> Cross(const V3<B>& v, UnitAxis<K>) {
  if constexpr (K == 0) {
    return {B(0.0), v.z, -v.y};
  } else if constexpr (K == 1) {
    return {-v.z, B(0.0), v.x};
  } else {
    return {v.y, -v.x, B(0.0)};
  }
}
template <typename S, int K>
V3<S> Scale(const S& s, UnitAxis<K>) {
  return {K == 0 ? s : S(0.0), K == 1 ? s : S(0.0), K == 2 ? s : S(0.0)};
}
/// A e_K: column K of A.
template <typename A, int K>
V3<A> Apply(const M3<A>& R, UnitAxis<K>) {
  return {R.m[3 * K], R.m[3 * K + 1], R.m[3 * K + 2]};
}
/// A turn about e_K leaves e_K where it is; other axes go through the turn.
template <int K, typename T, int J>
auto Apply(const AxisTurn<K, T>& R, UnitAxis<J> a) {
  if constexpr (J == K) {
    return a;
  } else {
    return Apply(R, AsV3(a));
  }
}
template <int K, typename T, int J>
auto ApplyTranspose(const AxisTurn<K, T>& R, UnitAxis<J> a) {
  if constexpr (J == K) {
    return a;
  } else {
    return ApplyTranspose(R, AsV3(a));
  }
}

/// The terms below that depend on the leg alone (GeneralChainConstants).
inline GeneralChainConstants ComputeGeneralChainConstants(const LegModel& leg) {
  const V3<double> u0 = AsV3(leg.joint[0].axis);
  const V3<double> v00 = Cross(u0, AsV3(leg.link[0].com_m));
  const double m0 = leg.link[0].mass_kg;
  const V3<double> m0_v00 = Scale(m0, v00);
  const V3<double> u0_u0_p1 = Cross(u0, Cross(u0, AsV3(leg.joint[1].origin_xyz_m)));
  const V3<double> m0_u0_u0_c0 = Scale(m0, Cross(u0, Cross(u0, AsV3(leg.link[0].com_m))));
  GeneralChainConstants k;
  k.m00_link0 = Dot(u0, Apply(AsM3(leg.link[0].inertia_kgm2), u0)) + m0 * Dot(v00, v00);
  k.m11_link1 =
      Dot(AsV3(leg.joint[1].axis), Apply(AsM3(leg.link[1].inertia_kgm2), AsV3(leg.joint[1].axis)));
  k.m22_link2 =
      Dot(AsV3(leg.joint[2].axis), Apply(AsM3(leg.link[2].inertia_kgm2), AsV3(leg.joint[2].axis)));
  k.m0_v00 = Vector3d(m0_v00.x, m0_v00.y, m0_v00.z);
  k.u0_u0_p1 = Vector3d(u0_u0_p1.x, u0_u0_p1.y, u0_u0_p1.z);
  k.m0_u0_u0_c0 = Vector3d(m0_u0_u0_c0.x, m0_u0_u0_c0.y, m0_u0_u0_c0.z);
  return k;
}

/// The axes the dynamics use: u_k, joint k's axis in link k's frame, and
/// a_1, a_2', joints 1's and 2's in their parents' frames (the latter
/// turned by Q1 into P below); each a V3<double> or a UnitAxis.
template <typename U0, typename U1, typename U2, typename A1, typename A2>
struct ChainAxes {
  U0 u0;
  U1 u1;
  U2 u2;
  A1 a1;
  A2 a2_in_link1;
};

/// The dynamics with the joints' turns and axes given: R0 is frame P in C,
/// Q1 link 1 in P, E2 link 2 in link 1, each an M3 or an AxisTurn; `ax`
/// their axes (ChainAxes). Every quantity is computed in the same order on
/// every kind, so the kinds differ only in the products that are known to
/// be 0 or 1.
template <typename T, typename Turn0, typename Turn1, typename Turn2, typename Axes>
void GeneralDynamicsWithTurns(const LegModel& leg, const GeneralChainConstants& k, const Turn0& R0,
                              const Turn1& Q1, const Turn2& E2, const Axes& ax,
                              const Vec3<T>& thetad, DynamicsTerms<T>* out) {
  const LinkInertia& L1 = leg.link[1];
  const LinkInertia& L2 = leg.link[2];
  const auto& u0 = ax.u0;
  const auto& u1 = ax.u1;
  const auto& u2 = ax.u2;
  const auto& a1 = ax.a1;  // joint 1's axis in P
  const V3<double> p1 = AsV3(leg.joint[1].origin_xyz_m);
  const M3<double> I1 = AsM3(L1.inertia_kgm2), I2 = AsM3(L2.inertia_kgm2);

  // The joint axes in the frames of links 1 and 2 (b_ki above; b_kk = u_k).
  const V3<T> b10 = ApplyTranspose(Q1, u0);
  const V3<T> b20 = ApplyTranspose(E2, b10);
  const auto b21 = ApplyTranspose(E2, u1);
  // Geometry in P: joint 2's axis and origin, centres of mass, foot.
  const auto a2 = Apply(Q1, ax.a2_in_link1);
  const V3<T> d12 = Apply(Q1, AsV3(leg.joint[2].origin_xyz_m));  // o2 - o1
  const V3<T> r1 = Apply(Q1, AsV3(L1.com_m));                    // c1 - o1
  const V3<T> r2 = Apply(Q1, Apply(E2, AsV3(L2.com_m)));         // c2 - o2
  const V3<T> rf = Apply(Q1, Apply(E2, AsV3(leg.foot_m)));       // foot - o2
  const V3<T> d2 = d12 + r2;                                     // c2 - o1
  const V3<T> o2 = d12 + p1;
  const V3<T> foot = o2 + rf;

  // Centre-of-mass Jacobian columns v_kj (link 0's is constant).
  const V3<T> v10 = Cross(u0, r1 + p1);
  const V3<T> v11 = Cross(a1, r1);
  const V3<T> v20 = Cross(u0, d2 + p1);
  const V3<T> v21 = Cross(a1, d2);
  const V3<T> v22 = Cross(a2, r2);
  const double m1 = L1.mass_kg, m2 = L2.mass_kg;

  // M: rotational terms in the links' frames, then translational ones.
  const V3<T> g10 = Apply(I1, b10);
  const V3<T> g20 = Apply(I2, b20);
  const auto g21 = Apply(I2, b21);
  const T M00 = k.m00_link0 + Dot(b10, g10) + Dot(b20, g20) + m1 * Dot(v10, v10) +
                m2 * Dot(v20, v20) + leg.joint[0].armature_kgm2;
  const T M01 = Dot(u1, g10) + Dot(b21, g20) + m1 * Dot(v10, v11) + m2 * Dot(v20, v21);
  const T M02 = Dot(u2, g20) + m2 * Dot(v20, v22);
  const T M11 = k.m11_link1 + Dot(b21, g21) + m1 * Dot(v11, v11) + m2 * Dot(v21, v21) +
                leg.joint[1].armature_kgm2;
  const T M12 = Dot(u2, g21) + m2 * Dot(v21, v22);
  const T M22 = k.m22_link2 + m2 * Dot(v22, v22) + leg.joint[2].armature_kgm2;

  // G: z of frame C in P is R0's last row.
  const V3<T> z = ParentZ(R0);
  const V3<T> G =
      Scale(kGravity_m_per_s2, V3<T>{Dot(z, AsV3(k.m0_v00) + Scale(m1, v10) + Scale(m2, v20)),
                                     Dot(z, Scale(m1, v11) + Scale(m2, v21)), m2 * Dot(z, v22)});

  // Newton-Euler outward pass in P (thetadd = 0): links 1 and 2.
  const T& q0 = thetad[0];
  const T& q1 = thetad[1];
  const T& q2 = thetad[2];
  const V3<T> w0 = Scale(q0, u0);
  const V3<T> w1 = w0 + Scale(q1, a1);
  const V3<T> w2 = w1 + Scale(q2, a2);
  const V3<T> wd1 = Scale(q1, Cross(w0, a1));
  const V3<T> wd2 = wd1 + Scale(q2, Cross(w1, a2));
  const V3<T> ao1 = Scale(q0 * q0, AsV3(k.u0_u0_p1));  // joint 1's origin turns about u0
  const T ww1 = Dot(w1, w1), ww2 = Dot(w2, w2);
  const V3<T> ao2 = PointAcceleration(ao1, w1, ww1, wd1, d12);
  const V3<T> F1 = Scale(m1, PointAcceleration(ao1, w1, ww1, wd1, r1));
  const V3<T> F2 = Scale(m2, PointAcceleration(ao2, w2, ww2, wd2, r2));
  const V3<T> a_foot = PointAcceleration(ao2, w2, ww2, wd2, rf);
  // Angular velocity and acceleration in the links' own frames.
  const T q01 = q0 * q1;
  const V3<T> w1L = Scale(q0, b10) + Scale(q1, u1);
  const V3<T> wd1L = Scale(q01, Cross(b10, u1));
  const V3<T> w12L = Scale(q0, b20) + Scale(q1, b21);  // w1 in link 2's frame
  const V3<T> w2L = w12L + Scale(q2, u2);
  const V3<T> wd2L = Scale(q01, Cross(b20, b21)) + Scale(q2, Cross(w12L, u2));
  const V3<T> N1 = Apply(I1, wd1L) + Cross(w1L, Apply(I1, w1L));
  const V3<T> N2 = Apply(I2, wd2L) + Cross(w2L, Apply(I2, w2L));
  const V3<T> Cqd{Dot(b10, N1) + Dot(b20, N2) + Dot(v10, F1) + Dot(v20, F2),
                  Dot(u1, N1) + Dot(b21, N2) + Dot(v11, F1) + Dot(v21, F2),
                  Dot(u2, N2) + Dot(v22, F2)};

  // Foot, J, Jdot thetad and the foot's velocity, back in frame C.
  const V3<T> J0 = Apply(R0, Cross(u0, foot));
  const V3<T> J1 = Apply(R0, Cross(a1, foot - p1));
  const V3<T> J2 = Apply(R0, Cross(a2, rf));
  const V3<T> foot_velocity = Scale(q0, J0) + Scale(q1, J1) + Scale(q2, J2);
  out->M << M00, M01, M02, M01, M11, M12, M02, M12, M22;
  out->coriolis = ToEigen(Cqd);
  out->gravity = ToEigen(G);
  out->foot_H = ToEigen(Apply(R0, foot));
  out->J << J0.x, J1.x, J2.x, J0.y, J1.y, J2.y, J0.z, J1.z, J2.z;
  out->Jdot_thetadot = ToEigen(Apply(R0, a_foot));
  out->foot_velocity_H = ToEigen(foot_velocity);
  // sum m_i a_ci with thetadd = 0 (link 0 only turns about u0), then up.
  out->vertical_momentum_rate = Dot(z, Scale(q0 * q0, AsV3(k.m0_u0_u0_c0)) + F1 + F2);
}

/// Which turns EvaluateGeneralDynamics builds: the cheapest the chain
/// allows, or the full matrices on any chain (the tests compare the two).
enum class TurnPath { kFastest, kMatrices };

/// `k` is ComputeGeneralChainConstants(leg).
template <typename T>
void EvaluateGeneralDynamics(const LegModel& leg, const GeneralChainConstants& k, const T sn[3],
                             const T cs[3], const Vec3<T>& thetad, DynamicsTerms<T>* out,
                             TurnPath path = TurnPath::kFastest) {
  const ChainShape& ch = leg.chain;
  if (path == TurnPath::kFastest && ch.aligned_axis == std::array<int, 3>{0, 1, 1}) {
    // Joint i about -e_K by theta is joint i about e_K by -theta: evaluate
    // with every axis +e_K at the sign-flipped angles and rates, then flip
    // each joint's rows and columns back (exact: products with +-1).
    const std::array<double, 3>& sg = ch.aligned_sign;
    GeneralChainConstants kp = k;
    kp.m0_v00 *= sg[0];
    const Vec3<T> qd(sg[0] * thetad[0], sg[1] * thetad[1], sg[2] * thetad[2]);
    GeneralDynamicsWithTurns(
        leg, kp, AxisTurn<0, T>{sg[0] * sn[0], cs[0]}, AxisTurn<1, T>{sg[1] * sn[1], cs[1]},
        AxisTurn<1, T>{sg[2] * sn[2], cs[2]},
        ChainAxes<UnitAxis<0>, UnitAxis<1>, UnitAxis<1>, UnitAxis<1>, UnitAxis<1>>{}, qd, out);
    if (sg == std::array<double, 3>{1.0, 1.0, 1.0}) return;
    for (int i = 0; i < 3; ++i) {
      out->coriolis[i] *= sg[i];
      out->gravity[i] *= sg[i];
      for (int j = 0; j < 3; ++j) {
        out->J(j, i) *= sg[i];
        out->M(i, j) *= sg[i] * sg[j];
      }
    }
    return;
  }
  const ChainAxes<V3<double>, V3<double>, V3<double>, V3<double>, V3<double>> axes{
      AsV3(leg.joint[0].axis), AsV3(leg.joint[1].axis), AsV3(leg.joint[2].axis),
      AsV3(ch.axis_in_parent[1]), AsV3(ch.axis_in_parent[2])};
  GeneralDynamicsWithTurns(leg, k, JointTurn(ch, 0, sn[0], cs[0]), JointTurn(ch, 1, sn[1], cs[1]),
                           JointTurn(ch, 2, sn[2], cs[2]), axes, thetad, out);
}

}  // namespace internal
}  // namespace vic
