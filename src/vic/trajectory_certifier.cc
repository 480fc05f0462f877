#include "vic/trajectory_certifier.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "vic/adaptive_check.h"
#include "vic/check.h"
#include "vic/leg_dynamics.h"
#include "vic/limits.h"
#include "vic/margin_enclosure.h"

namespace vic {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A horizon within this relative distance of the period counts as covering it.
constexpr double kPeriodCoverRelTol = 1e-12;

// Relative round-off allowance on a computed M_e, Mdot_e and their
// eigenvalues (inverse kinematics, J^-1, products, the 3x3 solver: a few
// hundred ulps at most, taken with a wide margin).
constexpr double kInertiaRoundoffRel = 1e-12;

// Work limit of a trajectory condition's enclosure refinement beyond its
// grid: each refinement encloses the leg's inertia over two pieces, and the
// tube's width bounds how narrow the enclosure can get.
constexpr int kEnclosureRefinements = 128;
// Assumption 3's on the desired motion alone, where its pieces' bounds are
// of second order (PathLowerBound) and the refinement converges.
constexpr int kPathEnclosureRefinements = 256;

// Splits of one initial piece at most (a 31 ms piece of a 1 s cycle down
// to about 0.5 us), and evaluations per initial piece on average: the
// budget of the splitting pass.
constexpr int kMaxTubeDepth = 16;
constexpr int kEvaluationsPerPiece = 64;

// The lattice of piece ends TubeEnclosures recognises across cycles:
// multiples of the period / 2^bits, deeper than the pieces' splits reach
// (kTubePiecesPerCycle 2^kMaxTubeDepth = 2^21).
constexpr int kTubeLatticeBits = 24;

// lambda_min(A) <= lambda_min(mid) + ||rad||_F for every |A - mid| <= rad
// (Weyl: ||A - mid||_2 <= ||A - mid||_F <= ||rad||_F), and likewise for lambda_max.
double Spread(const Matrix3d& rad) { return rad.norm() * (1.0 + 1e-15); }

Vector3d Eigenvalues(const Matrix3d& A) {
  Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
  eig.computeDirect(0.5 * (A + A.transpose()), Eigen::EigenvaluesOnly);
  return eig.eigenvalues();
}

// min over s in [0, h] of max(q(s) + p1 + k1 s, q(s) + p2 + k2 s), with
// q(s) = C s^2 + B s and C >= 0: both branches are convex, so the minimum
// lies at an end, at a branch's vertex or where they cross, and the least
// of the maximum at those points is it (up to its rounding, `slack`).
double MinOfMaxOfConvex(double C, double B, double p1, double k1, double p2, double k2, double h) {
  auto f = [&](double x) {
    const double q = (C * x + B) * x;
    return std::max(q + p1 + k1 * x, q + p2 + k2 * x);
  };
  double best = std::min(f(0.0), f(h));
  auto consider = [&](double x) {
    if (x > 0.0 && x < h) best = std::min(best, f(x));
  };
  if (C > 0.0) {
    consider(-(B + k1) / (2.0 * C));
    consider(-(B + k2) / (2.0 * C));
  }
  if (k1 != k2) consider((p2 - p1) / (k1 - k2));
  const double slack = 1e-12 * (std::abs(p1) + std::abs(p2) + (std::abs(k1) + std::abs(k2)) * h +
                                std::abs(B) * h + C * h * h);
  return best - slack;
}

double Phase(double t, double T) { return std::clamp(t - std::floor(t / T) * T, 0.0, T); }

// M_e and (when asked) Mdot_e of the desired motion at time t (any cycle).
struct Pose {
  Matrix3d me, rate;
};
Pose DesiredPose(const TrajectoryProfile& p, const CycloidGait& gait, double t, bool rate) {
  const GaitSample g = gait.Evaluate(Phase(t, p.gait_period_s));
  Vector3d theta;
  VIC_DEMAND(InverseKinematics(p.leg, g.position_H, &theta, nullptr),
             "the profile's gait left the leg's reach at t = " << t << " s");
  const Matrix3d Jinv = FootJacobian(p.leg, theta).inverse();
  Pose out;
  out.me = Jinv.transpose() * JointInertia(p.leg, theta) * Jinv;
  if (rate) out.rate = OperationalInertiaRate(p.leg, theta, Jinv * g.velocity_H);
  return out;
}

// The margin of A3.lower, A3.upper or T1 on the desired motion at t.
double DesiredMargin(ConditionId id, const ImpedanceSchedule& s, const Matrix3d& X,
                     const TrajectoryProfile& p, const CycloidGait& gait, double t, double eps) {
  const Pose pose = DesiredPose(p, gait, t, id == ConditionId::kT1);
  if (id == ConditionId::kT1) return Eigenvalues(Theorem1Matrix(X, pose.rate))(0) - eps;
  const Vector3d he = Eigenvalues(s.H.Evaluate(s.omega_rad_per_s, t)), me = Eigenvalues(pose.me);
  return id == ConditionId::kA3Upper ? me(2) - he(2) - eps : he(0) - me(0) - eps;
}

// The grid, budget and depth of a trajectory check over `horizon`, which
// is held to the sampled checks' limit (its samples at the profile's step).
CertifierOptions TubeCheckOptions(ConditionId id, const CertifierOptions& o,
                                  const TrajectoryProfile& p, double horizon) {
  const double count = SampledCheckSamples(horizon, p.step_s);
  VIC_THROW_UNLESS(count <= static_cast<double>(limits::kMaxSampledCheckSamples),
                   ConditionName(id) << " over [0, " << horizon << "] s at a step of " << p.step_s
                                     << " s spans " << count << " samples, beyond the limit of "
                                     << limits::kMaxSampledCheckSamples << " (src/vic/limits.h)");
  CertifierOptions out = o;
  const double cycles = horizon / p.gait_period_s;
  out.initial_intervals =
      std::max(1, static_cast<int>(std::min(1e6, std::ceil(cycles * kTubePiecesPerCycle - 1e-9))));
  out.max_evaluations = std::min(o.max_evaluations, kEvaluationsPerPiece * out.initial_intervals);
  out.max_evaluations = std::max(out.max_evaluations, out.initial_intervals + 1);
  out.max_depth = std::min(o.max_depth, kMaxTubeDepth);
  return out;
}

// The enclosures of a check: the caller's, or its own.
class PieceSource {
 public:
  PieceSource(const TrajectoryProfile& p, const CertifierOptions& o, TubeEnclosures* shared) {
    const Tube tube{o.tube_radius_m, o.tube_velocity_mps};
    if (shared == nullptr) {
      own_ = std::make_unique<TubeEnclosures>(p, tube);
      shared = own_.get();
    }
    VIC_THROW_UNLESS(&shared->profile() == &p && shared->tube().radius_m == tube.radius_m &&
                         shared->tube().velocity_mps == tube.velocity_mps,
                     "tube enclosures of another profile or tube than the check's");
    pieces_ = shared;
  }
  // The enclosures over [a, b] (TubeEnclosures::Enclose), counted.
  int Enclose(double a, double b, const InertiaEnclosure* out[2]) {
    ++used_;
    return pieces_->Enclose(a, b, out);
  }
  int used() const { return used_; }

 private:
  std::unique_ptr<TubeEnclosures> own_;
  TubeEnclosures* pieces_ = nullptr;
  int used_ = 0;
};

void Finish(const CertifierOptions& o, const PieceSource& source, ConditionResult* r) {
  r->method = CheckMethod::kIntervalTube;
  r->tube_radius_m = o.tube_radius_m;
  r->tube_velocity_mps = o.tube_velocity_mps;
  r->inertia_enclosures = source.used();
}

EnclosureOptions TrajectoryEnclosureOptions(int refinements = kEnclosureRefinements) {
  EnclosureOptions e;
  e.max_evaluations = refinements;
  return e;
}

}  // namespace

TubeEnclosures::TubeEnclosures(const TrajectoryProfile& profile, const Tube& tube)
    : profile_(profile), gait_(profile.gait), tube_(tube) {
  VIC_THROW_UNLESS(
      profile.has_leg_and_gait && profile.samples() > 0 && profile.step_s > 0.0 &&
          profile.gait_period_s > 0.0,
      "trajectory profile without its leg and gait: Assumption 3 and Theorem 1 cannot be "
      "certified between its samples");
  VIC_THROW_UNLESS(std::isfinite(tube.radius_m) && tube.radius_m >= 0.0 &&
                       std::isfinite(tube.velocity_mps) && tube.velocity_mps >= 0.0,
                   "tube of radius " << tube.radius_m << " m and velocity " << tube.velocity_mps
                                     << " m/s: expected finite values >= 0");
}

const InertiaEnclosure* TubeEnclosures::InPhase(double a0, double b0) {
  // The pieces of a check over whole cycles lie on a dyadic lattice of the
  // period up to the round-off of t - k T, which differs between cycles:
  // such ends are snapped to the lattice, and the piece enclosed is widened
  // by more than the snap (within the cycle), so that one enclosure serves
  // the piece in every cycle.
  const double T = profile_.gait_period_s;
  const double unit = std::ldexp(T, -kTubeLatticeBits), slack = 1e-6 * unit;
  double lo = a0, hi = b0;
  auto snap = [&](double* x, double* widened, double direction) {
    const double on = std::round(*x / unit) * unit;
    if (std::abs(*x - on) <= slack) {
      *x = on;
      *widened = std::clamp(on + direction * 2.0 * slack, 0.0, T);
    }
  };
  snap(&a0, &lo, -1.0);
  snap(&b0, &hi, +1.0);
  auto [it, inserted] = cache_.try_emplace({a0, b0});
  if (inserted) {
    InertiaEnclosure e;
    ++computed_;
    if (EncloseInertia(profile_.leg, gait_, std::min(lo, a0), std::max(hi, b0), tube_, &e,
                       nullptr)) {
      it->second = e;
    }
  }
  return it->second.has_value() ? &*it->second : nullptr;
}

int TubeEnclosures::Enclose(double a, double b, const InertiaEnclosure* out[2]) {
  const double T = profile_.gait_period_s;
  VIC_DEMAND(b >= a && b - a <= T * (1.0 + 1e-12),
             "tube piece [" << a << ", " << b << "] s longer than the gait period " << T << " s");
  // The cycle of a; a - k T may round below 0 (a just before the cycle's
  // start) and is then the end of the previous cycle.
  double k = std::floor(a / T);
  double a0 = a - k * T;
  if (a0 < 0.0) {
    k -= 1.0;
    a0 = std::min(T, a0 + T);
  }
  const double b0 = b - k * T;
  // In the `hold` stance mode the desired x jumps at each cycle's start: a
  // piece across it is two pieces, one per cycle.
  int n = 0;
  if (b0 <= T) {
    out[n++] = InPhase(a0, std::max(a0, b0));
  } else {
    out[n++] = InPhase(a0, T);
    out[n++] = InPhase(0.0, std::min(T, b0 - T));
  }
  for (int i = 0; i < n; ++i) {
    if (out[i] == nullptr) return 0;
  }
  return n;
}

ConditionResult CertifyAssumption3(const ImpedanceSchedule& s, const TrajectoryProfile& profile,
                                   bool upper, const CertifierOptions& o, TubeEnclosures* shared) {
  std::string why;
  VIC_THROW_UNLESS(o.IsValid(&why), why);
  const PreparedCondition h(s, ConditionId::kA1H);  // S = H: its bounds are H's
  ConditionResult r;
  r.id = upper ? ConditionId::kA3Upper : ConditionId::kA3Lower;
  r.eps = o.eps;
  r.horizon_s = Assumption3Horizon(s.period_s(), profile.gait_period_s, o);
  const double common = CommonPeriod(s.period_s(), profile.gait_period_s);
  r.covers_period = common > 0.0 && r.horizon_s >= common * (1.0 - kPeriodCoverRelTol);
  PieceSource source(profile, o, shared);
  const CycloidGait gait(profile.gait);
  const double L = h.derivative_bound(), L2 = h.curvature_bound();
  const double dh = h.Roundoff(r.horizon_s, 0.0);
  double me_scale = 0.0;
  for (double v : profile.me_max_kg) me_scale = std::max(me_scale, v);
  const double dm = kInertiaRoundoffRel * me_scale;
  const double delta = dh + dm;
  r.roundoff = delta;
  r.derivative_bound = L;
  auto h_eigen = [&](double t) { return Eigenvalues(s.H.Evaluate(s.omega_rad_per_s, t)); };
  auto margin = [&](double t) {
    return DesiredMargin(r.id, s, Matrix3d::Zero(), profile, gait, t, o.eps);
  };
  // On the desired motion alone (no tube), a bound of second order in the
  // piece's length: with u the extreme eigenvector of M_e at the piece's
  // centre, lambda_min(M_e(t)) <= f(t) = u^T M_e(t) u (lambda_max >= f),
  // f known at the ends and f' = u^T Mdot_e u within the piece's
  // enclosure [fd_lo, fd_hi], so f lies below both lines f(a) + fd_hi (t -
  // a) and f(b) - fd_lo (b - t) (above the other two), and H's eigenvalue
  // within its chord bound; the margin's bound is the least over the piece
  // of their difference (MinOfMaxOfConvex).
  auto PathLowerBound = [&](double a, double b, const Vector3d& ha, const Vector3d& hb,
                            const InertiaEnclosure& e) {
    const double h = b - a;
    const Matrix3d mc = DesiredPose(profile, gait, 0.5 * (a + b), false).me;
    Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
    eig.computeDirect(0.5 * (mc + mc.transpose()));
    const Vector3d u = eig.eigenvectors().col(upper ? 2 : 0).normalized();
    const double fa = u.dot(DesiredPose(profile, gait, a, false).me * u);
    const double fb = u.dot(DesiredPose(profile, gait, b, false).me * u);
    const Vector3d au = u.cwiseAbs();
    const double fd_mid = u.dot(e.rate_mid * u), fd_rad = au.dot(e.rate_rad * au);
    const double fd_slack = 1e-12 * (au.dot(e.rate_mid.cwiseAbs() * au) + fd_rad);
    const double fd_lo = fd_mid - fd_rad - fd_slack, fd_hi = fd_mid + fd_rad + fd_slack;
    const double C = 0.5 * L2;
    double bound;
    if (upper) {  // max(f lines) - (lambda_max(H) chord + L2 s (h - s)/2)
      const double B = -(hb(2) - ha(2)) / h - 0.5 * L2 * h;
      bound = MinOfMaxOfConvex(C, B, fa - ha(2), fd_lo, fb - fd_hi * h - ha(2), fd_hi, h);
    } else {  // lambda_min(H) chord - L2 s (h - s)/2 - min(f lines)
      const double B = (hb(0) - ha(0)) / h - 0.5 * L2 * h;
      bound = MinOfMaxOfConvex(C, B, ha(0) - fa, -fd_hi, ha(0) - fb + fd_lo * h, -fd_lo, h);
    }
    return bound - dh - dm - o.eps;
  };
  auto bounds = [&](double a, double b, double, double) {
    const InertiaEnclosure* e[2];
    const int n = source.Enclose(a, b, e);
    if (n == 0) return PieceBounds{-kInf, kInf};
    const Vector3d ha = h_eigen(a), hb = h_eigen(b);
    // lambda_min(M_e) (lower side) or lambda_max(M_e) (upper side) over the
    // piece and tube: [m_lo, m_hi].
    double m_lo = kInf, m_hi = -kInf;
    for (int i = 0; i < n; ++i) {
      const double spread = Spread(e[i]->me_rad);
      const Vector3d mid = Eigenvalues(e[i]->me_mid);
      if (upper) {
        m_lo = std::min(m_lo, std::max(e[i]->lambda_max_lo, mid(2) - spread));
        m_hi = std::max(m_hi, mid(2) + spread);
      } else {
        m_lo = std::min(m_lo, mid(0) - spread);
        m_hi = std::max(m_hi, std::min(e[i]->lambda_min_hi, mid(0) + spread));
      }
    }
    // H's eigenvalue on the piece: the chord bound on the side that
    // matters, the Lipschitz bound on the other.
    const double lip = 0.5 * L * (b - a) + dh;
    PieceBounds out;
    if (upper) {  // lambda_max(H) = -lambda_min(-H), -H with H's bounds
      const double h_max_hi = -PieceLowerBound(a, b, -ha(2), -hb(2), L, L2, dh);
      const double h_max_lo = 0.5 * (ha(2) + hb(2)) - lip;
      out = PieceBounds{m_lo - h_max_hi - o.eps - dm, m_hi - h_max_lo - o.eps + dm};
    } else {
      const double h_min_lo = PieceLowerBound(a, b, ha(0), hb(0), L, L2, dh);
      const double h_min_hi = 0.5 * (ha(0) + hb(0)) + lip;
      out = PieceBounds{h_min_lo - m_hi - o.eps - dm, h_min_hi - m_lo - o.eps + dm};
    }
    // Within one cycle (its ends on the same side of the cycle's start,
    // where the `hold` stance jumps), so that f is continuous on [a, b].
    const double T = profile.gait_period_s;
    const bool one_cycle = std::floor(a / T) == std::floor(b / T) && Phase(b, T) > 0.0;
    if (n == 1 && one_cycle && o.tube_radius_m == 0.0 && std::isfinite(L2)) {
      out.lower = std::max(out.lower, PathLowerBound(a, b, ha, hb, *e[0]));
    }
    return out;
  };
  RunAdaptiveCheck(TubeCheckOptions(r.id, o, profile, r.horizon_s), margin, bounds, delta,
                   TrajectoryEnclosureOptions(o.tube_radius_m == 0.0 ? kPathEnclosureRefinements
                                                                     : kEnclosureRefinements),
                   &r);
  Finish(o, source, &r);
  return r;
}

ConditionResult CertifyTheorem1(const Matrix3d& X, const TrajectoryProfile& profile,
                                const CertifierOptions& o, TubeEnclosures* shared) {
  std::string why;
  VIC_THROW_UNLESS(o.IsValid(&why), why);
  ConditionResult r;
  r.id = ConditionId::kT1;
  r.observer_gain_X = X;
  r.eps = o.eps;
  r.horizon_s = Theorem1Horizon(profile.gait_period_s, o);
  r.covers_period = r.horizon_s >= profile.gait_period_s * (1.0 - kPeriodCoverRelTol);
  PieceSource source(profile, o, shared);
  const CycloidGait gait(profile.gait);
  double rate_scale = 0.0;
  for (const Matrix3d& m : profile.me_rate) rate_scale = std::max(rate_scale, m.norm());
  const double x2 = X.squaredNorm();
  const double delta = kInertiaRoundoffRel * (2.0 * X.norm() + x2 * rate_scale) + 1e-300;
  r.roundoff = delta;
  const Matrix3d absX = X.cwiseAbs();
  const ImpedanceSchedule unused;  // T1 does not depend on the schedule
  auto margin = [&](double t) {
    return DesiredMargin(ConditionId::kT1, unused, X, profile, gait, t, o.eps);
  };
  auto bounds = [&](double a, double b, double, double) {
    const InertiaEnclosure* e[2];
    const int n = source.Enclose(a, b, e);
    if (n == 0) return PieceBounds{-kInf, kInf};
    PieceBounds out{kInf, -kInf};
    for (int i = 0; i < n; ++i) {
      // X^T Mdot_e X = X^T R_mid X + X^T (Mdot_e - R_mid) X, the second term
      // entrywise within |X|^T R_rad |X|.
      const Matrix3d rad = absX.transpose() * e[i]->rate_rad * absX;
      const double mid = Eigenvalues(Theorem1Matrix(X, e[i]->rate_mid))(0) - o.eps;
      const double spread = Spread(rad) * (1.0 + 1e-12) + 2.0 * delta;
      out.lower = std::min(out.lower, mid - spread);
      out.upper = std::max(out.upper, mid + spread);
    }
    return out;
  };
  RunAdaptiveCheck(TubeCheckOptions(r.id, o, profile, r.horizon_s), margin, bounds, delta,
                   TrajectoryEnclosureOptions(), &r);
  Finish(o, source, &r);
  return r;
}

double TrajectoryConditionMargin(ConditionId id, const ImpedanceSchedule& s, const Matrix3d& X,
                                 const TrajectoryProfile& profile, double t, double eps) {
  VIC_THROW_UNLESS(profile.has_leg_and_gait && profile.gait_period_s > 0.0,
                   "trajectory profile without its leg and gait");
  VIC_THROW_UNLESS(
      id == ConditionId::kA3Lower || id == ConditionId::kA3Upper || id == ConditionId::kT1,
      ConditionName(id) << " is not a trajectory condition");
  return DesiredMargin(id, s, X, profile, CycloidGait(profile.gait), t, eps);
}

}  // namespace vic
