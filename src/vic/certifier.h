#pragma once
// Certification of the stability conditions (docs/theory.md section 9): is lambda_min(S(t)) >=
// eps for every t, and if not, where does it break?
//
// Schedule conditions (A1, C1-C4, C4p) are certified: S(t) is sampled on a
// grid, and between two samples t_a < t_b Weyl's inequality with a bound
// ||Sdot(t)||_2 <= L_S for all t gives
//
//   lambda_min(S(t)) >= (lambda_a + lambda_b)/2 - L_S (t_b - t_a)/2   on [t_a, t_b],
//
// and symmetrically an upper bound. L_S is the derivative bound of the
// condition's own Fourier series (ConditionSeries(), docs/theory.md section 7 applied to S),
// which is exact and far tighter than summing the bounds of H, D, K term by
// term. An interval that neither bound decides is split at its midpoint
// until it is decided, it is shorter than `interval_tolerance_s` next to a
// violation, or `max_depth` / `max_evaluations` is reached. Each sample's
// margin carries an allowance for floating-point round-off, so that a margin
// within round-off of 0 is neither a proof nor a witness.
//
// Every certified check also encloses its worst margin: [margin_lower_bound,
// worst_margin] holds the true minimum over the horizon (margin_enclosure.h).
//
// Assumption 3 and Theorem 1 depend on the leg and gait; by default they are
// certified for all t over a tube of motions around the desired one
// (trajectory_certifier.h). The explicit fast mode
// (CertifierOptions::certify_trajectory = false) samples them along the
// desired motion and reports sampled-ok / sampled-violated with the sample
// count: a sampled check proves nothing between samples.
//
// Example (the designer's acceptance test):
//
//   vic::CertifierOptions options;
//   options.eps = 1e-3;
//   const auto results = vic::CertifySchedule(schedule, vic::ConditionSet::kRederived, options);
//   const bool accepted = vic::OverallVerdict(results) == vic::Verdict::kCertified;
//
// Common mistakes:
//  - A certificate over a horizon shorter than the schedule's period says
//    nothing about later times (ConditionResult::covers_period tells).
//  - kInconclusive is not "probably fine": the margin came within round-off
//    or the budget ran out before a proof.

#include <limits>
#include <string>
#include <vector>

#include "vic/schedule.h"
#include "vic/stability_conditions.h"

namespace vic {

/// How a check ended (docs/theory.md section 9).
enum class Verdict {
  kCertified,        ///< lambda_min(S) >= eps proven for every t in the horizon
  kViolated,         ///< a sample (the witness) has lambda_min(S) < eps beyond round-off
  kInconclusive,     ///< neither proven nor violated within the depth / evaluation budget
  kSampledOk,        ///< sampled check: holds at every sample (nothing proven between)
  kSampledViolated,  ///< sampled check: fails at some sample
};

/// "certified", "violated", "inconclusive", "sampled-ok", "sampled-violated".
const char* VerdictName(Verdict v);

/// True for kViolated and kSampledViolated.
inline bool IsViolation(Verdict v) {
  return v == Verdict::kViolated || v == Verdict::kSampledViolated;
}

enum class CheckMethod {
  kWeylAdaptive,  ///< grid + Weyl bound with adaptive splitting
  kSampled,       ///< samples along the desired trajectory
  kExact,         ///< exact rational decision over a period (exact_certifier.h)
  kIntervalTube,  ///< interval enclosures of M_e over a tube (trajectory_certifier.h)
};

/// "weyl-adaptive", "sampled", "exact" or "interval-tube".
const char* MethodName(CheckMethod m);

/// A closed time interval, s.
struct TimeInterval {
  double begin_s = 0.0;
  double end_s = 0.0;
};

/// The default tube of CertifierOptions: the desired motion alone (the
/// widest tube a design certifies depends on its margins, docs/verify.md).
inline constexpr double kDefaultTubeRadius_m = 0.0;
/// The default velocity allowance of the tube, m/s.
inline constexpr double kDefaultTubeVelocity_mps = 0.0;

struct CertifierOptions {
  /// The margin: a condition holds at t when lambda_min(S(t)) >= eps (docs/theory.md section 8),
  /// in the unit of each condition's matrix. 0 asks for strict positivity.
  double eps = 0.0;

  /// Time span [0, horizon_s] checked, s. 0 = the default: one period of the
  /// schedule for schedule conditions (which then hold for all t >= 0), the
  /// common period of schedule and gait for Assumption 3, one gait period
  /// for Theorem 1.
  double horizon_s = 0.0;

  /// Intervals of the first sampling grid over the horizon. More intervals
  /// cost evaluations up front but fewer splits for many-harmonic schedules.
  int initial_intervals = 64;

  /// Splits of one grid interval at most (its pieces are then
  /// 2^-max_depth of it): the depth limit of docs/theory.md section 9. At most kMaxDepthLimit.
  int max_depth = 30;

  /// Evaluations of S(t) per condition at most; when spent, the undecided
  /// intervals are reported unresolved (inconclusive unless a witness exists).
  int max_evaluations = 200000;

  /// An undecided interval that touches a violation is not split below this
  /// length, s: the ends of violated intervals are located to within it.
  double interval_tolerance_s = 1e-4;

  /// Sample step along the desired trajectory for Assumption 3 and
  /// Theorem 1, s (rounded down to divide the gait period). 1 ms resolves the
  /// paper's 0.25 s swing with 250 samples.
  double trajectory_step_s = 1e-3;

  /// Certify Assumption 3 and Theorem 1 for all t over the tube below
  /// (trajectory_certifier.h; the default). false: the explicit fast mode,
  /// which samples them along the desired motion every trajectory_step_s
  /// and proves nothing between samples (method kSampled).
  bool certify_trajectory = true;

  /// The tube of motions the certificate of Assumption 3 and Theorem 1
  /// covers (inertia_enclosure.h, Tube): every foot position within
  /// tube_radius_m (m) of the desired one, with a velocity within
  /// tube_velocity_mps (m/s) of the desired one. 0, 0: the desired motion.
  double tube_radius_m = kDefaultTubeRadius_m;
  double tube_velocity_mps = kDefaultTubeVelocity_mps;

  /// Checks every field (finite, in range); says which one on failure.
  bool IsValid(std::string* error) const;
};

/// Largest allowed CertifierOptions::max_depth (the split stack is fixed-size).
inline constexpr int kMaxDepthLimit = 60;

/// The outcome of one condition check.
struct ConditionResult {
  ConditionId id = ConditionId::kA1H;
  Verdict verdict = Verdict::kInconclusive;
  CheckMethod method = CheckMethod::kWeylAdaptive;
  double eps = 0.0;        ///< the margin asked for
  double horizon_s = 0.0;  ///< [0, horizon_s] was checked
  /// The horizon covers a whole period of everything the condition depends
  /// on, so the verdict holds for all t >= 0 (periodicity).
  bool covers_period = false;
  int samples = 0;  ///< evaluations of S(t) (grid, splits, or trajectory samples)
  int max_depth_reached = 0;

  /// The worst margin as an enclosure of the true minimum of
  /// lambda_min(S(t)) - eps over the horizon (margin_enclosure.h):
  /// worst_margin is the upper end, a value attained at worst_margin_time_s
  /// (a sample plus its round-off allowance; exact checks: proven by an exact
  /// test there), margin_lower_bound the proven lower end, for every verdict
  /// (>= 0 up to round-off when certified). Sampled checks (the explicit fast
  /// mode) have no enclosure: worst_margin is NaN, margin_lower_bound -inf,
  /// and the lowest sample is in lowest_sample_margin.
  double worst_margin = 0.0;
  double worst_margin_time_s = 0.0;
  double margin_lower_bound = 0.0;
  /// worst_margin - margin_lower_bound, in the unit of S (0: known exactly).
  double margin_tolerance = 0.0;
  /// The enclosure reached its target width (1e-9 relative, or the round-off
  /// floor; exact checks: ExactOptions::minimum_relative_tolerance); false
  /// when the work limit was reached first (the enclosure is then wider but
  /// still valid).
  bool enclosure_converged = false;
  /// Evaluations the enclosure's refinement made (its grid included).
  int enclosure_evaluations = 0;
  /// Interval-tube checks (A3, T1): the tube covered, m and m/s, and on how
  /// many pieces the margin was bounded from an enclosure of the inertia
  /// (computed, or shared with an earlier check of the same run).
  double tube_radius_m = 0.0;
  double tube_velocity_mps = 0.0;
  int inertia_enclosures = 0;
  /// T1: the observer gain X checked, s/kg (zero for the other conditions).
  Matrix3d observer_gain_X = Matrix3d::Zero();
  /// Sampled checks: the lowest sample and its time, s (NaN otherwise).
  double lowest_sample_margin = std::numeric_limits<double>::quiet_NaN();
  double lowest_sample_time_s = std::numeric_limits<double>::quiet_NaN();

  /// Violated: the earliest sample time with a negative margin, s, and that margin.
  bool has_witness = false;
  double witness_time_s = 0.0;
  double witness_margin = 0.0;

  /// Violated intervals found, in time order. Certified checks: runs of
  /// intervals proven violated or undecided next to a violation, ends
  /// located to within interval_tolerance_s. Sampled checks: runs of failing
  /// samples, ends at sample times (to within one step).
  std::vector<TimeInterval> violated_intervals;
  /// Intervals left undecided (no witness in them) when the depth or
  /// evaluation budget ran out, or the margin is within round-off of 0.
  std::vector<TimeInterval> unresolved_intervals;

  /// Certified checks: the bound L_S on ||Sdot||_2 used (the condition's own
  /// series), and for comparison the term-by-term bound from H, D, K's
  /// bounds (docs/theory.md section 7), in the unit of S per s. 0 for sampled checks.
  double derivative_bound = 0.0;
  double termwise_derivative_bound = 0.0;
  /// The round-off allowance on a sample's margin.
  double roundoff = 0.0;

  /// Exact checks: lambda_min(S(t)) = eps exactly at some t (a tangential
  /// zero of det(S - eps I)). Certified when eps > 0 (lambda_min >= eps),
  /// violated when eps = 0 (positive definiteness, docs/theory.md section 8).
  bool touches_eps = false;
  /// Exact checks: the largest formal degree in u = tan(w t / 2) of the
  /// determinants whose zeros were isolated, and how many exact decisions
  /// (the verdict's and the minimum search's) were made.
  int polynomial_degree = 0;
  int exact_decisions = 0;
  /// Evaluations the Weyl path made before it handed over to the exact path
  /// (DecideCondition, when Weyl was inconclusive), else 0.
  int fast_path_samples = 0;
  /// Why the method is the one shown, when the verify pipeline chose it ("the
  /// Weyl path was inconclusive", "exact path not applicable: ..."), else "".
  std::string method_note;
};

/// The upper end of the worst margin's enclosure, or for a sampled check
/// (no enclosure) its lowest sample: the number to raise a margin by.
inline double WorstMarginOrLowestSample(const ConditionResult& r) {
  return r.method == CheckMethod::kSampled ? r.lowest_sample_margin : r.worst_margin;
}
/// The time of WorstMarginOrLowestSample, s.
inline double WorstMarginOrLowestSampleTime(const ConditionResult& r) {
  return r.method == CheckMethod::kSampled ? r.lowest_sample_time_s : r.worst_margin_time_s;
}

/// A schedule condition prepared for fast evaluation: its exact series with
/// the coefficients laid out flat (3 entries when every coefficient is
/// diagonal, else the 6 of a symmetric matrix), its norm and derivative
/// bounds. Margin() is allocation-free.
class PreparedCondition {
 public:
  /// @throws std::invalid_argument unless IsScheduleCondition(id) and
  /// IsValidSchedule(s) (the message says which, with the offending value).
  PreparedCondition(const ImpedanceSchedule& s, ConditionId id);

  /// lambda_min(S(t)) - eps, t in s.
  double Margin(double t, double eps) const;

  ConditionId id() const { return id_; }
  double omega_rad_per_s() const { return omega_; }
  int harmonics() const { return harmonics_; }
  bool diagonal() const { return diagonal_; }
  /// sup_t ||S(t)||_2 <= this (||S0|| + sum_k sqrt(||Sc_k||^2 + ||Ss_k||^2)).
  double norm_bound() const { return norm_bound_; }
  /// sup_t ||Sdot(t)||_2 <= this: sum_k k w sqrt(||Sc_k||^2 + ||Ss_k||^2)
  /// (|c cos + s sin| <= sqrt(c^2 + s^2); for a diagonal S the max over the
  /// entries of the per-entry sums). Never above the docs/theory.md section 7 bound of S.
  double derivative_bound() const { return derivative_bound_; }
  /// sup_t ||Sddot(t)||_2 <= this: the same sums with (k w)^2, the curvature
  /// bound of the enclosure's chord bound (PieceLowerBound).
  double curvature_bound() const { return curvature_bound_; }
  /// The same bound taken term by term: sum over the condition's terms of
  /// |weight| times H, D or K's docs/theory.md section 7 bound of one derivative more.
  double termwise_derivative_bound() const { return termwise_bound_; }
  /// Round-off allowance on Margin() for t in [0, t_max] (s).
  double Roundoff(double t_max, double eps) const;

 private:
  struct Harmonic {
    double c[6];  ///< Sc_k packed like constant_
    double s[6];  ///< Ss_k
  };
  /// v[0..E) = the packed entries of S at angle w t; E = 3 (diagonal) or 6.
  template <int E>
  void SumEntries(double wt, double* v) const;

  ConditionId id_;
  double omega_ = 1.0;
  int harmonics_ = 0;
  bool diagonal_ = true;
  double constant_[6] = {0, 0, 0, 0, 0, 0};  ///< S0: 00, 11, 22, 01, 02, 12
  std::vector<Harmonic> harmonic_;
  double norm_bound_ = 0.0;
  double derivative_bound_ = 0.0;
  double curvature_bound_ = 0.0;
  double termwise_bound_ = 0.0;
};

/// Certifies schedule condition `id` over the horizon (docs/theory.md section 9). The verdict
/// is kCertified, kViolated or kInconclusive; method kWeylAdaptive.
/// @throws std::invalid_argument unless IsScheduleCondition(id),
/// IsValidSchedule(s) and options.IsValid() (the message is IsValid's).
ConditionResult CertifyCondition(const ImpedanceSchedule& s, ConditionId id,
                                 const CertifierOptions& options);

/// CertifyCondition for every condition of `set`, in ScheduleConditions order.
std::vector<ConditionResult> CertifySchedule(const ImpedanceSchedule& s, ConditionSet set,
                                             const CertifierOptions& options);

/// The span [0, horizon] (s) Assumption 3 is checked over: the common
/// period of schedule and gait (CommonPeriod), else the longer of the two
/// periods; options.horizon_s instead when > 0, cut to that common period
/// when it covers one (PeriodicSpan).
double Assumption3Horizon(double schedule_period_s, double gait_period_s,
                          const CertifierOptions& options);

/// The span [0, horizon] (s) Theorem 1 is checked over: one gait period, or
/// options.horizon_s when > 0, cut to one gait period when it covers one.
double Theorem1Horizon(double gait_period_s, const CertifierOptions& options);

/// A horizon of horizon_s seconds of a check whose margin repeats with
/// period_s (> 0; 0 = none known): period_s when the horizon covers it, the
/// rest of the horizon repeating what one period shows (and costing time
/// and, at large t, the time's round-off); else horizon_s.
double PeriodicSpan(double horizon_s, double period_s);

/// Samples of a sampled check over [0, horizon_s] at step_s (s): the times
/// j step_s <= horizon_s, j = 0, 1, ... As a double: a long horizon at a
/// short step is beyond any integer type (compare with
/// limits::kMaxSampledCheckSamples before sampling).
double SampledCheckSamples(double horizon_s, double step_s);

/// Assumption 3 (one side: `upper` false = A3.lower, true = A3.upper) sampled
/// at the profile's times over Assumption3Horizon. Verdict kSampledOk or
/// kSampledViolated; a check that evaluated no sample is kInconclusive,
/// never ok.
/// @throws std::invalid_argument unless profile.samples() > 0 and the
/// samples over the horizon (SampledCheckSamples) are at most
/// limits::kMaxSampledCheckSamples (the message gives both numbers).
ConditionResult CheckAssumption3(const ImpedanceSchedule& s, const TrajectoryProfile& profile,
                                 bool upper, const CertifierOptions& options);

/// Theorem 1 for the observer gain X (s/kg), chi = options.eps, sampled over
/// Theorem1Horizon. Verdicts and @throws as CheckAssumption3's.
ConditionResult CheckTheorem1(const Matrix3d& X, const TrajectoryProfile& profile,
                              const CertifierOptions& options);

/// The verdict of a whole check: violated if any result is a violation, else
/// inconclusive if any is, else certified (sampled-ok results count as
/// passing, as docs/theory.md section 9 allows nothing stronger for them).
Verdict OverallVerdict(const std::vector<ConditionResult>& results);

/// A result's margin lambda_min(S(t)) - eps over its horizon, for plots:
/// `points` + 1 equal steps for schedule conditions (from the exact series);
/// for A3 and T1 the trajectory samples, thinned to at most `points` + 1.
/// `profile` may be null when `r` is a schedule condition; `X` (s/kg) is used
/// by T1 only.
void MarginCurve(const ImpedanceSchedule& s, const TrajectoryProfile* profile, const Matrix3d& X,
                 const ConditionResult& r, int points, std::vector<double>* time_s,
                 std::vector<double>* margin);

/// The least common multiple of two periods a, b > 0 (s): the smallest m a
/// that is an integer multiple of b to relative 1e-9, with m <= max_multiple.
/// Returns 0 when there is none (incommensurate periods).
double CommonPeriod(double a_s, double b_s, int max_multiple = 1000);

}  // namespace vic
