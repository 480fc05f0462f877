#include "vic/certifier.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <limits>
#include <sstream>

#include "vic/adaptive_check.h"
#include "vic/check.h"
#include "vic/limits.h"
#include "vic/margin_enclosure.h"
#include "vic/numerics.h"
#include "vic/trajectory_certifier.h"

namespace vic {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Round-off allowance on one margin, in units of DBL_EPSILON times the bound
// on ||S||: the angle-sum recurrence loses about one rounding per harmonic,
// the closed-form 3x3 eigenvalue solver a few ||S|| eps (both measured far
// below this in certifier_test), with a factor of headroom.
constexpr double kRoundoffUlps = 64.0;

// A horizon within this relative distance of the period counts as covering it.
constexpr double kPeriodCoverRelTol = 1e-12;

// Relative widening of the norm, derivative and curvature bounds against the
// round-off of their sums, per term summed (a hypot, a product and an add
// each: at most 4 roundings).
constexpr double kBoundWideningUlps = 4.0;

void Pack(const Matrix3d& A, double* out) {
  out[0] = A(0, 0);
  out[1] = A(1, 1);
  out[2] = A(2, 2);
  out[3] = A(0, 1);
  out[4] = A(0, 2);
  out[5] = A(1, 2);
}

double DefaultHorizon(const ImpedanceSchedule& s, const CertifierOptions& o) {
  return o.horizon_s > 0.0 ? o.horizon_s : s.period_s();
}

}  // namespace

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kCertified:
      return "certified";
    case Verdict::kViolated:
      return "violated";
    case Verdict::kInconclusive:
      return "inconclusive";
    case Verdict::kSampledOk:
      return "sampled-ok";
    case Verdict::kSampledViolated:
      return "sampled-violated";
  }
  return "?";
}

const char* MethodName(CheckMethod m) {
  switch (m) {
    case CheckMethod::kWeylAdaptive:
      return "weyl-adaptive";
    case CheckMethod::kSampled:
      return "sampled";
    case CheckMethod::kExact:
      return "exact";
    case CheckMethod::kIntervalTube:
      return "interval-tube";
  }
  return "?";
}

bool CertifierOptions::IsValid(std::string* error) const {
  std::ostringstream s;
  if (!(std::isfinite(eps) && eps >= 0.0)) {
    s << "eps = " << eps << ", expected a finite value >= 0";
  } else if (!(std::isfinite(horizon_s) && horizon_s >= 0.0)) {
    s << "horizon_s = " << horizon_s << ", expected a finite value >= 0 s (0 = one period)";
  } else if (initial_intervals < 1 || initial_intervals > limits::kMaxCertifierIntervals) {
    s << "initial_intervals = " << initial_intervals << ", expected 1 .. "
      << limits::kMaxCertifierIntervals << " (src/vic/limits.h)";
  } else if (max_depth < 0 || max_depth > kMaxDepthLimit) {
    s << "max_depth = " << max_depth << ", expected 0 .. " << kMaxDepthLimit;
  } else if (max_evaluations < initial_intervals + 1) {
    s << "max_evaluations = " << max_evaluations
      << ", expected at least initial_intervals + 1 = " << initial_intervals + 1;
  } else if (!(std::isfinite(interval_tolerance_s) && interval_tolerance_s > 0.0)) {
    s << "interval_tolerance_s = " << interval_tolerance_s << ", expected a finite value > 0 s";
  } else if (!(std::isfinite(trajectory_step_s) && trajectory_step_s > 0.0)) {
    s << "trajectory_step_s = " << trajectory_step_s << ", expected a finite value > 0 s";
  } else if (!(std::isfinite(tube_radius_m) && tube_radius_m >= 0.0 && tube_radius_m <= 0.1)) {
    s << "tube_radius_m = " << tube_radius_m << ", expected 0 .. 0.1 m";
  } else if (!(std::isfinite(tube_velocity_mps) && tube_velocity_mps >= 0.0 &&
               tube_velocity_mps <= 10.0)) {
    s << "tube_velocity_mps = " << tube_velocity_mps << ", expected 0 .. 10 m/s";
  } else {
    return true;
  }
  if (error) *error = "certifier options: " + s.str();
  return false;
}

namespace {

// The written preconditions of PreparedCondition and CertifyCondition: the
// caller's id and schedule (a bad one would index past the condition tables
// or evaluate NaN coefficients into a verdict).
void RequireScheduleCondition(const ImpedanceSchedule& s, ConditionId id) {
  VIC_THROW_UNLESS(IsScheduleCondition(id),
                   "condition " << ConditionName(id) << " is not a schedule condition");
  std::string why;
  VIC_THROW_UNLESS(IsValidSchedule(s, &why), why);
}

}  // namespace

PreparedCondition::PreparedCondition(const ImpedanceSchedule& s, ConditionId id)
    : id_(id), omega_(s.omega_rad_per_s) {
  RequireScheduleCondition(s, id);
  const FourierMatrixSeries<double> series = ConditionSeries(s, id);
  harmonics_ = series.harmonics();
  diagonal_ = IsDiagonal(series.constant);
  for (int k = 0; k < harmonics_; ++k) {
    diagonal_ = diagonal_ && IsDiagonal(series.cos_coeff[k]) && IsDiagonal(series.sin_coeff[k]);
  }
  Pack(series.constant, constant_);
  harmonic_.resize(harmonics_);
  for (int k = 0; k < harmonics_; ++k) {
    Pack(series.cos_coeff[k], harmonic_[k].c);
    Pack(series.sin_coeff[k], harmonic_[k].s);
  }
  // docs/theory.md section 7's bounds applied to S's own series, with |c cos + s sin| <=
  // sqrt(c^2 + s^2) for each harmonic (tighter than c + s, equally valid).
  if (diagonal_) {
    norm_bound_ = 0.0;
    derivative_bound_ = 0.0;
    for (int e = 0; e < 3; ++e) {
      double n0 = std::abs(constant_[e]), n1 = 0.0, n2 = 0.0;
      for (int k = 0; k < harmonics_; ++k) {
        const double amp = std::hypot(harmonic_[k].c[e], harmonic_[k].s[e]);
        const double kw = (k + 1) * omega_;
        n0 += amp;
        n1 += kw * amp;
        n2 += kw * kw * amp;
      }
      norm_bound_ = std::max(norm_bound_, n0);
      derivative_bound_ = std::max(derivative_bound_, n1);
      curvature_bound_ = std::max(curvature_bound_, n2);
    }
  } else {
    norm_bound_ = SymmetricSpectralNorm(series.constant);
    derivative_bound_ = 0.0;
    for (int k = 0; k < harmonics_; ++k) {
      const double amp = std::hypot(SymmetricSpectralNorm(series.cos_coeff[k]),
                                    SymmetricSpectralNorm(series.sin_coeff[k]));
      const double kw = (k + 1) * omega_;
      norm_bound_ += amp;
      derivative_bound_ += kw * amp;
      curvature_bound_ += kw * kw * amp;
    }
  }
  // The sums above are rounded: widen them by far more than their round-off.
  const double widening = 1.0 + kBoundWideningUlps * (harmonics_ + 1) * DBL_EPSILON;
  norm_bound_ *= widening;
  derivative_bound_ *= widening;
  curvature_bound_ *= widening;
  ConditionTerms<double> terms;
  const int n_terms = GetConditionTerms(id, s.alpha, &terms);
  const FourierMatrixSeries<double>* source[3] = {&s.H, &s.D, &s.K};
  termwise_bound_ = 0.0;
  for (int i = 0; i < n_terms; ++i) {
    if (terms[i].matrix == ScheduleMatrix::kIdentity) continue;
    termwise_bound_ +=
        std::abs(terms[i].weight) *
        source[static_cast<int>(terms[i].matrix)]->DerivativeBound(omega_, terms[i].order + 1);
  }
}

template <int E>
void PreparedCondition::SumEntries(double wt, double* v) const {
  for (int e = 0; e < E; ++e) v[e] = constant_[e];
  const double c1 = std::cos(wt), s1 = std::sin(wt);
  double ck = 1.0, sk = 0.0;  // cos(k w t), sin(k w t) by the angle-sum recurrence
  for (const Harmonic& h : harmonic_) {
    const double c = ck * c1 - sk * s1, s = sk * c1 + ck * s1;
    ck = c;
    sk = s;
    for (int e = 0; e < E; ++e) v[e] += ck * h.c[e] + sk * h.s[e];
  }
}

double PreparedCondition::Margin(double t, double eps) const {
  double v[6];
  if (diagonal_) {
    SumEntries<3>(omega_ * t, v);
    return std::min(v[0], std::min(v[1], v[2])) - eps;
  }
  SumEntries<6>(omega_ * t, v);
  Matrix3d S;
  S << v[0], v[3], v[4],  //
      v[3], v[1], v[5],   //
      v[4], v[5], v[2];
  Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
  eig.computeDirect(S, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(0) - eps;
}

double PreparedCondition::Roundoff(double t_max, double eps) const {
  // Value round-off, plus the time round-off of w t: evaluating at t(1 +/- u)
  // moves S by at most L_S |t| u (u = DBL_EPSILON, twice for headroom).
  return kRoundoffUlps * DBL_EPSILON * ((harmonics_ + 2) * norm_bound_ + std::abs(eps)) +
         2.0 * DBL_EPSILON * std::abs(t_max) * derivative_bound_;
}

ConditionResult CertifyCondition(const ImpedanceSchedule& s, ConditionId id,
                                 const CertifierOptions& o) {
  std::string why;
  VIC_THROW_UNLESS(o.IsValid(&why), why);
  const PreparedCondition cond(s, id);
  ConditionResult r;
  r.id = id;
  r.method = CheckMethod::kWeylAdaptive;
  r.eps = o.eps;
  r.horizon_s = DefaultHorizon(s, o);
  r.covers_period = r.horizon_s >= s.period_s() * (1.0 - kPeriodCoverRelTol);
  r.derivative_bound = cond.derivative_bound();
  r.termwise_derivative_bound = cond.termwise_derivative_bound();
  const double L = cond.derivative_bound();
  const double delta = cond.Roundoff(r.horizon_s, o.eps);
  r.roundoff = delta;
  const double L2 = cond.curvature_bound();
  RunAdaptiveCheck(
      o, [&](double t) { return cond.Margin(t, o.eps); },
      [&](double a, double b, double fa, double fb) {
        // Weyl (docs/theory.md section 9): |lambda_min(S(t)) - lambda_min(S(t'))| <= L |t - t'|,
        // so on [a, b] the margin lies within (fa + fb)/2 -/+ L (b - a)/2;
        // below, the curvature bound's chord bound may be higher.
        const double mid = 0.5 * (fa + fb), radius = 0.5 * L * (b - a) + delta;
        return PieceBounds{std::max(mid - radius, PieceLowerBound(a, b, fa, fb, L, L2, delta)),
                           mid + radius};
      },
      delta, EnclosureOptions{}, &r);
  return r;
}

std::vector<ConditionResult> CertifySchedule(const ImpedanceSchedule& s, ConditionSet set,
                                             const CertifierOptions& options) {
  std::vector<ConditionResult> out;
  for (ConditionId id : ScheduleConditions(set)) out.push_back(CertifyCondition(s, id, options));
  return out;
}

namespace {

// Relative slack of floor(horizon / step): a horizon that is a whole number
// of steps up to the division's round-off keeps its last sample.
constexpr double kSampleCountSlack = 1e-9;

// A sampled check over [0, horizon]: margin(j, t) for j = 0..n-1.
template <typename MarginAt>
ConditionResult RunSampled(ConditionId id, double horizon_s, double step_s, bool covers_period,
                           double eps, const MarginAt& margin_at) {
  // Estimated in double before any work: 1e16 s at 1 ms is 1e19 samples,
  // which an integer count would wrap into none (and "ok").
  const double count = SampledCheckSamples(horizon_s, step_s);
  VIC_THROW_UNLESS(count <= static_cast<double>(limits::kMaxSampledCheckSamples),
                   ConditionName(id) << " over [0, " << horizon_s << "] s at a step of " << step_s
                                     << " s needs " << count << " samples, beyond the limit of "
                                     << limits::kMaxSampledCheckSamples << " (src/vic/limits.h)");
  ConditionResult r;
  r.id = id;
  r.method = CheckMethod::kSampled;
  r.eps = eps;
  r.horizon_s = horizon_s;
  r.covers_period = covers_period;
  r.worst_margin = std::numeric_limits<double>::quiet_NaN();  // no enclosure: the fast mode
  r.margin_lower_bound = -kInf;
  r.lowest_sample_margin = kInf;
  const long n = static_cast<long>(count);
  bool in_run = false;
  double run_begin = 0.0, last_bad = 0.0;
  for (long j = 0; j < n; ++j) {
    const double t = j * step_s;
    const double m = margin_at(j, t);
    ++r.samples;
    if (m < r.lowest_sample_margin) {
      r.lowest_sample_margin = m;
      r.lowest_sample_time_s = t;
    }
    if (m < 0.0) {
      if (!r.has_witness) {
        r.has_witness = true;
        r.witness_time_s = t;
        r.witness_margin = m;
      }
      if (!in_run) run_begin = t;
      in_run = true;
      last_bad = t;
    } else if (in_run) {
      r.violated_intervals.push_back({run_begin, last_bad});
      in_run = false;
    }
  }
  if (in_run) r.violated_intervals.push_back({run_begin, last_bad});
  // A check that evaluated nothing proves nothing: never "ok" (issue 9).
  r.verdict = r.has_witness    ? Verdict::kSampledViolated
              : r.samples == 0 ? Verdict::kInconclusive
                               : Verdict::kSampledOk;
  return r;
}

void RequireProfile(const TrajectoryProfile& profile) {
  VIC_THROW_UNLESS(profile.samples() > 0 && profile.step_s > 0.0 &&
                       static_cast<int>(profile.me_max_kg.size()) == profile.samples() &&
                       static_cast<int>(profile.me_rate.size()) == profile.samples(),
                   "trajectory profile of " << profile.samples() << " samples at a step of "
                                            << profile.step_s
                                            << " s: expected at least one sample, step > 0");
}

}  // namespace

double Assumption3Horizon(double schedule_period_s, double gait_period_s,
                          const CertifierOptions& o) {
  const double common = CommonPeriod(schedule_period_s, gait_period_s);
  if (o.horizon_s > 0.0) return PeriodicSpan(o.horizon_s, common);
  return common > 0.0 ? common : std::max(schedule_period_s, gait_period_s);
}

double Theorem1Horizon(double gait_period_s, const CertifierOptions& o) {
  return o.horizon_s > 0.0 ? PeriodicSpan(o.horizon_s, gait_period_s) : gait_period_s;
}

double PeriodicSpan(double horizon_s, double period_s) {
  return period_s > 0.0 && horizon_s >= period_s * (1.0 - kPeriodCoverRelTol) ? period_s
                                                                              : horizon_s;
}

double SampledCheckSamples(double horizon_s, double step_s) {
  if (!(step_s > 0.0) || !(horizon_s >= 0.0)) return 0.0;
  return std::floor(horizon_s / step_s + kSampleCountSlack) + 1.0;
}

ConditionResult CheckAssumption3(const ImpedanceSchedule& s, const TrajectoryProfile& profile,
                                 bool upper, const CertifierOptions& o) {
  RequireProfile(profile);
  if (o.certify_trajectory) return CertifyAssumption3(s, profile, upper, o);
  const double common = CommonPeriod(s.period_s(), profile.gait_period_s);
  const double horizon = Assumption3Horizon(s.period_s(), profile.gait_period_s, o);
  const bool covers = common > 0.0 && horizon >= common * (1.0 - kPeriodCoverRelTol);
  const int n = profile.samples();
  return RunSampled(upper ? ConditionId::kA3Upper : ConditionId::kA3Lower, horizon, profile.step_s,
                    covers, o.eps, [&](long j, double t) {
                      const Matrix3d H = s.H.Evaluate(s.omega_rad_per_s, t);
                      double lower, up;
                      const int g = static_cast<int>(j % n);
                      Assumption3Margins(H, profile.me_min_kg[g], profile.me_max_kg[g], o.eps,
                                         &lower, &up);
                      return upper ? up : lower;
                    });
}

ConditionResult CheckTheorem1(const Matrix3d& X, const TrajectoryProfile& profile,
                              const CertifierOptions& o) {
  RequireProfile(profile);
  if (o.certify_trajectory) return CertifyTheorem1(X, profile, o);
  const double horizon = Theorem1Horizon(profile.gait_period_s, o);
  const bool covers = horizon >= profile.gait_period_s * (1.0 - kPeriodCoverRelTol);
  const int n = profile.samples();
  ConditionResult r =
      RunSampled(ConditionId::kT1, horizon, profile.step_s, covers, o.eps, [&](long j, double) {
        return SmallestEigenvalue(Theorem1Matrix(X, profile.me_rate[static_cast<int>(j % n)])) -
               o.eps;
      });
  r.observer_gain_X = X;
  return r;
}

Verdict OverallVerdict(const std::vector<ConditionResult>& results) {
  bool inconclusive = false;
  for (const ConditionResult& r : results) {
    if (IsViolation(r.verdict)) return Verdict::kViolated;
    inconclusive = inconclusive || r.verdict == Verdict::kInconclusive;
  }
  return inconclusive ? Verdict::kInconclusive : Verdict::kCertified;
}

void MarginCurve(const ImpedanceSchedule& s, const TrajectoryProfile* profile, const Matrix3d& X,
                 const ConditionResult& r, int points, std::vector<double>* time_s,
                 std::vector<double>* margin) {
  time_s->clear();
  margin->clear();
  points = std::max(points, 1);
  if (IsScheduleCondition(r.id)) {
    const PreparedCondition cond(s, r.id);
    for (int i = 0; i <= points; ++i) {
      const double t = r.horizon_s * i / points;
      time_s->push_back(t);
      margin->push_back(cond.Margin(t, r.eps));
    }
    return;
  }
  if (profile == nullptr || profile->samples() == 0) return;
  const int n = profile->samples();
  const double count = SampledCheckSamples(r.horizon_s, profile->step_s);
  VIC_THROW_UNLESS(count <= static_cast<double>(limits::kMaxSampledCheckSamples),
                   "margin curve of " << ConditionName(r.id) << " needs " << count
                                      << " samples, beyond the limit of "
                                      << limits::kMaxSampledCheckSamples);
  const long total = static_cast<long>(count);
  const long stride = std::max<long>(1, (total + points - 1) / points);
  for (long j = 0; j < total; j += stride) {
    const double t = j * profile->step_s;
    const int g = static_cast<int>(j % n);
    double m;
    if (r.id == ConditionId::kT1) {
      m = SmallestEigenvalue(Theorem1Matrix(X, profile->me_rate[g])) - r.eps;
    } else {
      double lower, upper;
      Assumption3Margins(s.H.Evaluate(s.omega_rad_per_s, t), profile->me_min_kg[g],
                         profile->me_max_kg[g], r.eps, &lower, &upper);
      m = r.id == ConditionId::kA3Upper ? upper : lower;
    }
    time_s->push_back(t);
    margin->push_back(m);
  }
}

double CommonPeriod(double a_s, double b_s, int max_multiple) {
  if (!(a_s > 0.0 && b_s > 0.0)) return 0.0;
  // Relative tolerance on "an integer multiple": periods written with ~10
  // significant digits (4 s, 1 s, 2 pi / w) still match.
  constexpr double kRelTol = 1e-9;
  for (int m = 1; m <= max_multiple; ++m) {
    const double L = m * a_s;
    const double q = L / b_s;
    if (std::abs(q - std::round(q)) <= kRelTol * q && std::round(q) >= 1.0) return L;
  }
  return 0.0;
}

}  // namespace vic
