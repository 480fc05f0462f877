#pragma once
// Acceptance of a designed schedule (docs/theory.md section 10): the verify
// pipeline of `vic verify` (vic::VerifySchedule, docs/theory.md section 9)
// for every schedule condition (Weyl's bound between samples with adaptive
// splitting, and the exact decision where that is inconclusive); Assumption
// 3 and Theorem 1 certified for all t over the acceptance tube
// (trajectory_certifier.h); then a validation simulation of every design
// scenario at its own integration step, which must complete within the
// scenario limits, and the check whether the tube covers those runs.
//
// The same assessment explains why a schedule is rejected: the paper's
// Table 1 schedule is assessed this way for the report.

#include <optional>
#include <string>
#include <vector>

#include "vic/certifier.h"
#include "vic/designer/design_problem.h"
#include "vic/designer/objective.h"
#include "vic/schedule.h"
#include "vic/stability_conditions.h"

namespace vic::design {

/// How a note of Assessment::notes that the command line must also print as
/// a warning begins (a ground scenario that never touches the ground).
inline constexpr const char* kNeverTouchesPrefix = "WARNING: ";

struct Assessment {
  std::string label;
  ImpedanceSchedule schedule;  ///< (switched gains: the swing phase's)
  /// Switched gains only: the stance phase's schedule (docs/theory.md section 10 baseline).
  std::optional<ImpedanceSchedule> stance_schedule;
  /// The certifier's results: the problem's schedule conditions (certified
  /// or not, for all t), A3.lower, A3.upper and Theorem 1 for each distinct
  /// observer gain of the scenarios (for all t over the tube).
  std::vector<ConditionResult> results;
  Verdict overall = Verdict::kInconclusive;
  bool certified = false;  ///< overall == kCertified
  /// The validation runs (each scenario's own dt_s), and their samples.
  Evaluation validation;
  std::vector<Trace> traces;
  /// Every run completed and stayed within the problem's limits.
  bool validation_ok = false;
  /// Why the schedule is not accepted, one reason a line (empty: accepted).
  std::vector<std::string> reasons;
  /// Remarks that do not reject it: VerifySchedule's notes, a period not
  /// locked to the gait, and whether the tube covers the validation runs.
  std::vector<std::string> notes;
  /// The tube Assumption 3 and Theorem 1 were certified over (m), the
  /// largest tracking error |e| of the validation runs (m), and whether the
  /// tube covers them (radius >= that error): the certificate holds for the
  /// simulated motions only then.
  double tube_radius_m = 0.0;
  double largest_tracking_error_m = 0.0;
  bool tube_covers_validation = false;

  bool accepted() const { return certified && validation_ok; }
};

/// The certifier options acceptance uses: the problem's, with its eps and
/// trajectory step.
CertifierOptions AcceptanceCertifierOptions(const DesignProblem& problem);

/// The distinct observer gains X (s/kg) of the scenarios that use the observer.
std::vector<Matrix3d> ObserverGains(const DesignProblem& problem);

/// Assesses `s`: certification (see above) and a validation run through
/// `validation` (a TrackingObjective at the scenarios' own dt). Never throws
/// for a bad schedule: everything wrong with it is in `reasons`.
Assessment Assess(const DesignProblem& problem, const ImpedanceSchedule& s,
                  const TrajectoryProfile& profile, const TrackingObjective& validation,
                  const std::string& label);

/// Switched gains (`swing` in the swing phase of the desired gait, `stance`
/// in its stance phase): the validation run only. Never certified: K and D
/// jump at lift-off and touch-down, where the conditions of docs/theory.md section 8 (which
/// need their derivatives) do not apply; `reasons` says so.
Assessment AssessSwitched(const DesignProblem& problem, const ImpedanceSchedule& swing,
                          const ImpedanceSchedule& stance, const TrackingObjective& validation,
                          const std::string& label);

/// The sentence that says whether a certificate over a tube of `radius_m`
/// (m) covers validation runs whose largest tracking error is `error_m` (m).
std::string TubeCoverageNote(double radius_m, double error_m);

/// One line for a condition result that is not passing: name, formula,
/// verdict, the lowest sample of a sampled check or the worst margin of a
/// certifying one, with a first violation time where the method proves one,
/// then how long it is violated or how many intervals are left undecided:
///   "A3.lower (H - lambda_min(M_e) I) sampled-violated: lowest sample
///   -0.1299 kg at t = 0 s (violated over 0.05 s of the 0.35 s checked)"
std::string DescribeFailure(const ConditionResult& r);

}  // namespace vic::design
