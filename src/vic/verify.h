#pragma once
// The verify pipeline, written once: everything `vic verify` checks and the
// designer's acceptance (docs/theory.md section 10) relies on. For one schedule it
//
//  1. certifies the schedule conditions of the chosen set (docs/theory.md section 8) for all t
//     over the horizon (docs/theory.md section 9): the Weyl path (certifier.h) first, the exact
//     path (exact_certifier.h) where Weyl is inconclusive or where
//     options.exact.use forces it, so that up to ExactOptions::max_harmonics
//     every schedule condition ends certified or violated;
//  2. certifies Assumption 3 (both sides) for all t over the tube of
//     options.certifier (trajectory_certifier.h), over the common period of
//     schedule and gait (the fast mode, certify_trajectory = false, samples
//     it along the desired gait instead);
//  3. certifies (or samples) Theorem 1 for each observer gain X given, the
//     tube's enclosures shared with Assumption 3;
//  4. collects the notes a reader needs to interpret the verdicts (C4p
//     cannot hold over a period; a horizon shorter than a period; periods
//     with no common multiple).
//
// Example (`vic verify` with its defaults):
//
//   vic::VerifyOptions options;  // rederived conditions, eps = 0, one period
//   vic::VerifyResult r;
//   std::string error;
//   if (!vic::VerifySchedule(schedule, vic::PaperLeg(), vic::CycloidGait({}),
//                            {0.01 * vic::Matrix3d::Identity()}, options, &r, &error)) {
//     ...the gait leaves the leg's reach: `error` says where...
//   }
//   const bool ok = r.overall == vic::Verdict::kCertified;
//
// Common mistakes:
//  - The trajectory profile depends on the leg, the gait and the sample step
//    only: a caller that checks many schedules (the designer) computes it
//    once and uses the second overload.
//  - In the fast mode (certify_trajectory = false) kCertified as the
//    overall verdict means "sampled ok" for Assumption 3 and Theorem 1
//    (each result's method says which).

#include <functional>
#include <string>
#include <vector>

#include "vic/certifier.h"
#include "vic/exact_certifier.h"
#include "vic/gait.h"
#include "vic/leg_model.h"
#include "vic/schedule.h"
#include "vic/stability_conditions.h"
#include "vic/types.h"

namespace vic {

struct VerifyOptions {
  /// The condition set of docs/theory.md section 8 certified for all t (A1 and C1-C3 always;
  /// C4, C4p or both).
  ConditionSet conditions = ConditionSet::kRederived;

  /// The margin eps, the horizon, the certifier's grid and budgets, and the
  /// sample step along the gait for Assumption 3 and Theorem 1.
  CertifierOptions certifier;

  /// When the exact path decides a schedule condition (default: where the
  /// Weyl path is inconclusive), its size limit and its minimum's tolerance.
  ExactOptions exact;

  /// Called after each condition is decided, with its result, in report
  /// order: a progress display for long runs (up to the limits of
  /// src/vic/limits.h a verify run takes seconds). Must not throw.
  std::function<void(const ConditionResult&)> on_result;

  /// Checks every field; says which one on failure.
  bool IsValid(std::string* error) const {
    return certifier.IsValid(error) && exact.IsValid(error);
  }
};

/// What a verify run found.
struct VerifyResult {
  /// The schedule conditions of the set (ScheduleConditions order), then
  /// A3.lower, A3.upper, and T1 for each observer gain in the order given.
  std::vector<ConditionResult> results;
  /// M_e and Mdot_e along the desired gait, as the checks used them (for
  /// margin plots: MarginCurve).
  TrajectoryProfile profile;
  /// Remarks on how far the verdicts reach, one sentence each.
  std::vector<std::string> notes;
  /// OverallVerdict(results).
  Verdict overall = Verdict::kInconclusive;
};

/// Estimates the work of VerifySchedule before it starts and checks it
/// against src/vic/limits.h: the samples of the trajectory profile (the gait
/// period over options.certifier.trajectory_step_s) and of Assumption 3 and
/// Theorem 1 over their horizons (Assumption3Horizon, Theorem1Horizon).
/// Returns false with what exceeds which limit, and the horizon and step
/// that lead to it, in `error` (when not null). Cheap: no sample is computed.
bool CheckVerifyWork(const ImpedanceSchedule& s, const GaitParameters& gait,
                     const VerifyOptions& options, std::string* error);

/// Verifies `s` on `leg` along `gait`, Theorem 1 for each observer gain X
/// (s/kg) in `observer_gains_X` (none: Theorem 1 is not checked). Returns
/// false, with the time and the reason in `error` (when not null), if the
/// desired gait leaves the leg's reach or passes near a singular pose; a
/// failing condition is a verdict, not an error.
/// @throws std::invalid_argument unless IsValidSchedule(s),
/// options.IsValid() and CheckVerifyWork (the message is theirs).
bool VerifySchedule(const ImpedanceSchedule& s, const LegModel& leg, const CycloidGait& gait,
                    const std::vector<Matrix3d>& observer_gains_X, const VerifyOptions& options,
                    VerifyResult* result, std::string* error);

/// The same with the trajectory profile already computed
/// (ComputeTrajectoryProfile with options.certifier.trajectory_step_s).
/// @throws std::invalid_argument unless IsValidSchedule(s),
/// options.IsValid(), profile.samples() > 0 and the sampled checks within
/// limits::kMaxSampledCheckSamples.
VerifyResult VerifySchedule(const ImpedanceSchedule& s, const TrajectoryProfile& profile,
                            const std::vector<Matrix3d>& observer_gains_X,
                            const VerifyOptions& options);

}  // namespace vic
