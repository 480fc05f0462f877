#include "vic/inertia_enclosure.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "vic/interval.h"
#include "vic/leg_dynamics.h"
#include "vic/leg_dynamics_impl.h"

namespace vic {
namespace {

using TI = TangentInterval;
using IMat = Eigen::Matrix<Interval, 3, 3>;
using TMat = Mat3<TI>;

// Absolute widening of the desired position (m) and velocity (m/s) against
// the round-off of the gait's formulas (a few ulps of values below 1 m and
// 10 m/s).
constexpr double kGaitRoundoff = 1e-12;

// Krawczyk's test: inflation steps before the piece is given up (split by
// the caller), and the first box's inflation over the linear estimate.
constexpr int kKrawczykSteps = 8;
constexpr double kFirstInflation = 1.5;

// Largest ||I - Y J(Theta)||_inf for which the Neumann series of (Y J)^-1 is
// used (its remainder grows as beta / (1 - beta)).
constexpr double kMaxContraction = 0.5;

// Splits per axis of a tube's position box (n^3 boxes).
constexpr int kTubeBoxSplits = 2;

IMat Values(const TMat& A) {
  IMat out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = A(i, j).v;
  return out;
}

IMat Point(const Matrix3d& A) { return A.cast<Interval>(); }

// The entrywise midpoint and radius of an interval matrix, the radius
// widened by the midpoint's own rounding.
void MidRad(const IMat& A, Matrix3d* mid, Matrix3d* rad) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double m = A(i, j).mid();
      (*mid)(i, j) = m;
      (*rad)(i, j) = std::max(A(i, j).hi - m, m - A(i, j).lo) * (1.0 + 4e-16) + 1e-300;
    }
  }
}

bool Finite(const IMat& A) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!std::isfinite(A(i, j).lo) || !std::isfinite(A(i, j).hi)) return false;
  return true;
}

// (Y J)^-1 for every J of the box, from B = I - Y J with ||B||_inf <= beta
// < 1: (Y J)^-1 = I + B (Y J)^-1, and ||(Y J)^-1||_inf <= 1 / (1 - beta),
// so one step from the box [-1, 1] / (1 - beta) encloses it.
bool NeumannInverse(const IMat& B, IMat* out) {
  double beta = 0.0;
  for (int i = 0; i < 3; ++i) {
    double row = 0.0;
    for (int j = 0; j < 3; ++j) row += B(i, j).mag();
    beta = std::max(beta, row);
  }
  if (!(beta < kMaxContraction)) return false;
  const double r = interval_detail::Up(1.0 / (1.0 - beta), 2);
  IMat Z0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Z0(i, j) = Interval(-r, r);
  *out = Point(Matrix3d::Identity()) + B * Z0;
  return true;
}

Interval Intersect(const Interval& a, const Interval& b) {
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

IMat Tangents(const TMat& A) {
  IMat out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = A(i, j).d;
  return out;
}

// J^-1 for every theta of the box: (Y J)^-1 Y, with (Y J)^-1 in `Z`.
bool InverseOver(const LegModel& leg, const Vec3<Interval>& theta, const Matrix3d& Y, IMat* out,
                 IMat* Z) {
  Vec3<TI> th;
  for (int i = 0; i < 3; ++i) th(i) = TI(theta(i), 0.0);
  if (!NeumannInverse(Point(Matrix3d::Identity()) - Point(Y) * Values(FootJacobian(leg, th)), Z)) {
    return false;
  }
  *out = *Z * Point(Y);
  return Finite(*out);
}

// J and M over the box `theta` with their derivatives along `direction`
// (value .v, derivative .d).
struct Kinematics {
  TMat J, M;
};
Kinematics KinematicsAlong(const LegModel& leg, const Vec3<Interval>& theta,
                           const Vec3<Interval>& direction) {
  Vec3<TI> th;
  for (int i = 0; i < 3; ++i) th(i) = TI(theta(i), direction(i));
  return {FootJacobian(leg, th), JointInertia(leg, th)};
}

// M_e = J^-T M J^-1 with its derivative, J^-1 over the box given:
// d/dt J^-1 = -J^-1 Jdot J^-1.
TMat OperationalInertia(const Kinematics& k, const IMat& Jinv) {
  const IMat Jinv_rate = -(Jinv * Tangents(k.J) * Jinv);
  TMat Jinv_t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Jinv_t(i, j) = TI(Jinv(i, j), Jinv_rate(i, j));
  return Jinv_t.transpose() * k.M * Jinv_t;
}

// The derivative of F = v^T M_e v along the kinematics' direction, as a
// scalar: F = w^T M w with w = J^-1 v = Z (Y v), so dF = w^T dM w + 2 (M
// w)^T dw with dw = -J^-1 dJ w. The scalar form keeps the cancellations
// that an entrywise enclosure of dM_e loses (|J^-1| |v| against |J^-1 v|).
Interval FormSlope(const Kinematics& k, const IMat& Z, const Matrix3d& Y, const Vector3d& v) {
  const Vec3<Interval> w = Z * (Point(Y) * v.cast<Interval>());
  const Vec3<Interval> dw = -(Z * (Point(Y) * (Tangents(k.J) * w)));
  const Vec3<Interval> Mw = Values(k.M) * w;
  const Vec3<Interval> dMw = Tangents(k.M) * w;
  Interval out(0.0);
  for (int i = 0; i < 3; ++i) out += w(i) * dMw(i) + Interval(2.0) * Mw(i) * dw(i);
  return out;
}

// The bound of v^T M_e v / v^T v on the box on one side (upper: +1, lower:
// -1), from the centre's value and the slopes (mean value theorem: the
// segment from theta_c to any theta of the box lies in the box).
double RayleighBound(const IMat& center, const Interval slope[3], const Vector3d& theta_rad,
                     const Vector3d& v, double side) {
  const Vec3<Interval> vi = v.cast<Interval>();
  Interval f = vi.dot(center * vi);
  for (int k = 0; k < 3; ++k) {
    const double m = interval_detail::Up(slope[k].mag() * theta_rad(k));
    f += Interval(-m, m);
  }
  const Interval q = f / vi.dot(vi);
  return side > 0.0 ? q.hi : q.lo;
}

}  // namespace

Vector3d GaitAccelerationBound(const GaitParameters& p) {
  // Swing: x = dx (s - sin s)/(2 pi) + x_s, z = h (1 - cos s)/2 + z_s with
  // s = 2 pi t'/Ts, so |xdd| <= |dx| (2 pi/Ts)^2 / (2 pi), |zdd| <= h (2
  // pi/Ts)^2 / 2; the stance return runs the x law over T - Ts.
  const double dx = std::abs(p.x_end_m - p.x_start_m);
  const double ws = 2.0 * M_PI / p.swing_s, wr = 2.0 * M_PI / (p.period_s - p.swing_s);
  const double x_stance = p.stance == StanceMode::kReturn ? dx * wr * wr / (2.0 * M_PI) : 0.0;
  const Vector3d a(std::max(dx * ws * ws / (2.0 * M_PI), x_stance), 0.0,
                   std::abs(p.height_m) * ws * ws / 2.0);
  return a * (1.0 + 1e-12);
}

// Steps 2 to 4 on the position box q_c +- p_rad (m) and the velocity box V
// (m/s): the enclosures for every foot position and velocity of the boxes.
static bool EncloseBox(const LegModel& leg, const Vector3d& q_c, const Vector3d& p_rad,
                       const Vec3<Interval>& V, InertiaEnclosure* out, std::string* why) {
  auto fail = [&](const char* reason) {
    if (why) *why = reason;
    return false;
  };
  Vec3<Interval> P;
  for (int i = 0; i < 3; ++i) P(i) = Interval(q_c(i) - p_rad(i), q_c(i) + p_rad(i));
  // 2. Krawczyk: K = theta_c - Y (FK(theta_c) - P) + (I - Y J(Theta)) (Theta - theta_c).
  Vector3d theta_c;
  if (!InverseKinematics(leg, q_c, &theta_c, nullptr)) {
    return fail("the foot position at the box's centre is out of reach or near-singular");
  }
  const Matrix3d Y = FootJacobian(leg, theta_c).inverse();
  Vec3<TI> point;
  for (int i = 0; i < 3; ++i) point(i) = TI(theta_c(i));
  const Vec3<TI> fk_c = ForwardKinematics(leg, point);
  Vec3<Interval> base;
  for (int i = 0; i < 3; ++i) {
    Interval s(theta_c(i));
    for (int j = 0; j < 3; ++j) s -= Interval(Y(i, j)) * (fk_c(j).v - P(j));
    base(i) = s;
  }
  Vector3d rho;
  for (int i = 0; i < 3; ++i) {
    rho(i) = kFirstInflation * (Y.row(i).cwiseAbs().dot(p_rad) + 1e-12);
  }
  Vec3<Interval> Theta;
  IMat B;
  bool contained = false;
  for (int step = 0; step < kKrawczykSteps && !contained; ++step) {
    Vec3<TI> box;
    for (int i = 0; i < 3; ++i)
      box(i) = TI(Interval(theta_c(i) - rho(i), theta_c(i) + rho(i)), 0.0);
    B = Point(Matrix3d::Identity()) - Point(Y) * Values(FootJacobian(leg, box));
    contained = Finite(B);
    Vector3d next = rho;
    for (int i = 0; i < 3 && contained; ++i) {
      Interval k = base(i);
      for (int j = 0; j < 3; ++j) k += B(i, j) * Interval(-rho(j), rho(j));
      contained = k.lo > theta_c(i) - rho(i) && k.hi < theta_c(i) + rho(i);
      Theta(i) = k;
      next(i) = std::max(1.05 * rho(i), 1.2 * std::max(k.hi - theta_c(i), theta_c(i) - k.lo));
    }
    if (!contained) rho = next;
  }
  if (!contained) return fail("Krawczyk's test did not enclose the joint angles");
  // No branch test is needed, on any chain: the containment gives |I - Y
  // J| rho < rho entrywise, so every J over Theta is regular and each target
  // of P has one solution in Theta, continuous in the target; the leg's
  // branch passes through theta_c in Theta and is continuous along the piece
  // (and over the tube's convex box), so it stays that solution.

  // 3. J^-1 over Theta, and thetad = J^-1 qd = (Y J)^-1 Y qd for qd in V.
  IMat Jinv, Jinv_c, Z, Z_c;
  if (!InverseOver(leg, Theta, Y, &Jinv, &Z)) {
    return fail("the foot Jacobian varies too much over the box");
  }
  Vec3<Interval> center;
  for (int i = 0; i < 3; ++i) center(i) = Interval(theta_c(i));
  if (!InverseOver(leg, center, Y, &Jinv_c, &Z_c)) return fail("the foot Jacobian is singular");
  const Vec3<Interval> thetad = Jinv * V;
  // M_e over Theta in the centred form M_e(theta_c) + sum_k dM_e/dtheta_k
  // (Theta) (Theta_k - theta_c_k): the derivatives' enclosures are loose,
  // but multiplied by the box's small radius.
  const IMat me_center =
      Values(OperationalInertia(KinematicsAlong(leg, center, Vec3<Interval>::Zero()), Jinv_c));
  if (!Finite(me_center)) return fail("the inertia enclosure is not finite");
  Matrix3d center_mid, center_rad;
  MidRad(me_center, &center_mid, &center_rad);
  Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
  eig.computeDirect(0.5 * (center_mid + center_mid.transpose()));
  const Vector3d v_min = eig.eigenvectors().col(0), v_max = eig.eigenvectors().col(2);
  IMat me = me_center;
  IMat partial[3];
  Interval slope_min[3], slope_max[3];
  Vector3d theta_rad;
  for (int k = 0; k < 3; ++k) {
    Vec3<Interval> e = Vec3<Interval>::Zero();
    e(k) = Interval(1.0);
    const Kinematics along_k = KinematicsAlong(leg, Theta, e);
    partial[k] = Tangents(OperationalInertia(along_k, Jinv));
    me += partial[k] * (Theta(k) - Interval(theta_c(k)));
    slope_min[k] = FormSlope(along_k, Z, Y, v_min);
    slope_max[k] = FormSlope(along_k, Z, Y, v_max);
    theta_rad(k) =
        interval_detail::Up(std::max(Theta(k).hi - theta_c(k), theta_c(k) - Theta(k).lo));
  }
  // Mdot_e = sum_k dM_e/dtheta_k thetad_k.
  IMat rate;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Interval sum(0.0);
      for (int k = 0; k < 3; ++k) sum += partial[k](i, j) * thetad(k);
      rate(i, j) = sum;
    }
  }
  // M_e is symmetric: (i, j) and (j, i) enclose the same value.
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      me(i, j) = me(j, i) = Intersect(me(i, j), me(j, i));
      rate(i, j) = rate(j, i) = Intersect(rate(i, j), rate(j, i));
    }
  }
  if (!Finite(me) || !Finite(rate)) return fail("the inertia enclosure is not finite");
  MidRad(me, &out->me_mid, &out->me_rad);
  MidRad(rate, &out->rate_mid, &out->rate_rad);
  out->lambda_min_hi = RayleighBound(me_center, slope_min, theta_rad, v_min, +1.0);
  out->lambda_max_lo = RayleighBound(me_center, slope_max, theta_rad, v_max, -1.0);
  if (!std::isfinite(out->lambda_min_hi) || !std::isfinite(out->lambda_max_lo)) {
    return fail("the inertia enclosure is not finite");
  }
  return true;
}

bool EncloseInertia(const LegModel& leg, const CycloidGait& gait, double t0, double t1,
                    const Tube& tube, InertiaEnclosure* out, std::string* why) {
  const double c = 0.5 * (t0 + t1), h = t1 - t0;
  const GaitSample g = gait.EvaluateInPhaseOf(c, c);
  const Vector3d A = GaitAccelerationBound(gait.parameters());
  // Taylor about c: |q(t) - q(c) - qd(c)(t - c)| <= A (h/2)^2 / 2, |qd(t) -
  // qd(c)| <= A h/2; the tube's ball lies in its box.
  Vec3<Interval> V;
  Vector3d p_rad;
  for (int i = 0; i < 3; ++i) {
    p_rad(i) = std::abs(g.velocity_H(i)) * 0.5 * h + A(i) * h * h / 8.0;
    p_rad(i) = p_rad(i) * (1.0 + 1e-12) + kGaitRoundoff + tube.radius_m;
    const double v_rad = A(i) * 0.5 * h * (1.0 + 1e-12) + kGaitRoundoff + tube.velocity_mps;
    V(i) = Interval(g.velocity_H(i) - v_rad, g.velocity_H(i) + v_rad);
  }
  // Where the tube's radius is most of the box, the box is split into n^3
  // boxes (the enclosures' excess over the true range grows faster than
  // their size, and splitting the piece in time does not shrink the tube),
  // each enclosed on its own, and the enclosures joined: the hull of the
  // entrywise ones, the weakest eigenvalue bound.
  const double path_rad = p_rad.maxCoeff() - tube.radius_m;
  const int n = tube.radius_m > path_rad ? kTubeBoxSplits : 1;
  const Vector3d sub_rad = (p_rad / n) * (1.0 + 1e-12) + Vector3d::Constant(kGaitRoundoff);
  IMat me, rate;
  for (int a = 0; a < n * n * n; ++a) {
    const Vector3d k(a % n, (a / n) % n, a / (n * n));
    const Vector3d q_c =
        g.position_H + (2.0 * k.array() + 1.0 - n).matrix().cwiseProduct(p_rad) / n;
    InertiaEnclosure e;
    if (!EncloseBox(leg, q_c, sub_rad, V, &e, why)) return false;
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col) {
        const Interval em(interval_detail::Down(e.me_mid(r, col) - e.me_rad(r, col)),
                          interval_detail::Up(e.me_mid(r, col) + e.me_rad(r, col)));
        const Interval er(interval_detail::Down(e.rate_mid(r, col) - e.rate_rad(r, col)),
                          interval_detail::Up(e.rate_mid(r, col) + e.rate_rad(r, col)));
        me(r, col) = a == 0 ? em : Hull(me(r, col), em);
        rate(r, col) = a == 0 ? er : Hull(rate(r, col), er);
      }
    }
    if (a == 0) {
      *out = e;
    } else {
      out->lambda_min_hi = std::max(out->lambda_min_hi, e.lambda_min_hi);
      out->lambda_max_lo = std::min(out->lambda_max_lo, e.lambda_max_lo);
    }
  }
  if (n > 1) {
    MidRad(me, &out->me_mid, &out->me_rad);
    MidRad(rate, &out->rate_mid, &out->rate_rad);
  }
  return true;
}

}  // namespace vic
