#pragma once
// Assumption 3 (docs/theory.md section 8) and Theorem 1 (section 6)
// certified for all t over a tube of motions around the desired gait
// (section 9, "Assumption 3 and Theorem 1 for all t"), with the same three
// verdicts as the schedule conditions: certified, violated (a witness time
// on the desired motion), or inconclusive (the undecided intervals).
//
// The span starts as kTubePiecesPerCycle pieces per gait cycle; on each
// piece EncloseInertia (inertia_enclosure.h) encloses M_e and Mdot_e for
// every motion of the tube, and the margins are bounded there:
//
//   A3.lower >= lambda_min(H)_lower - e.lambda_min_hi - eps
//   A3.upper >= e.lambda_max_lo - lambda_max(H)_upper - eps
//   T1       >= lambda_min(X + X^T - X^T R_mid X) - || |X|^T R_rad |X| ||_F - chi
//
// (e.lambda_min_hi bounds v^T M_e v / v^T v >= lambda_min(M_e) for v the
// eigenvector of the piece centre's smallest eigenvalue, so it moves with
// that eigenvalue's own slope; likewise lambda_max), with H's eigenvalue bounds
// on the piece from its series' derivative and curvature bounds
// (PieceLowerBound); without a tube, Assumption 3 also gets a bound of
// second order from u^T M_e u at the piece's ends and the enclosure of its
// rate (docs/theory.md, step 6). Upper bounds (Weyl, entrywise radii) mark pieces
// violated on the desired motion. A piece neither bound decides is split
// (RunAdaptiveCheck) and enclosed anew. The margins at sample times are
// those of the desired motion (a motion of the tube), so a witness is a
// real violation.
//
// Example:
//
//   vic::TrajectoryProfile p;  // ComputeTrajectoryProfile(leg, gait, 1e-3, &p, &why)
//   vic::TubeEnclosures pieces(p, vic::Tube{0.001, 0.05});  // shared by every check below
//   const auto lower = vic::CertifyAssumption3(schedule, p, false, options, &pieces);
//   const auto upper = vic::CertifyAssumption3(schedule, p, true, options, &pieces);
//
// Common mistakes:
//  - The profile must carry its leg and gait (ComputeTrajectoryProfile sets
//    them); a hand-made profile cannot be certified between samples.
//  - The certificate covers the tube's motions only: a simulated motion
//    that leaves the tube (tracking error above tube_radius_m) is not covered.
//  - A TubeEnclosures holds its profile by reference and is for one tube:
//    checks with another tube in `options` refuse it.

#include <map>
#include <optional>
#include <utility>

#include "vic/certifier.h"
#include "vic/inertia_enclosure.h"
#include "vic/schedule.h"
#include "vic/stability_conditions.h"

namespace vic {

/// Initial pieces of a trajectory check per gait cycle: wide pieces decide
/// where the margin is wide (most of the cycle), and only the others are
/// split.
inline constexpr int kTubePiecesPerCycle = 32;

/// The enclosures of M_e and Mdot_e over pieces of a profile's gait for one
/// tube, computed when first asked for and kept: Assumption 3's two sides
/// and Theorem 1 split the gait at the same points, so one set serves every
/// check of a verify run. Not thread-safe.
class TubeEnclosures {
 public:
  /// @throws std::invalid_argument unless profile.has_leg_and_gait and the
  /// tube is finite and >= 0. `profile` must outlive this.
  TubeEnclosures(const TrajectoryProfile& profile, const Tube& tube);

  /// The enclosures over the absolute times [a, b] (s, b - a at most a gait
  /// period): one per gait cycle the span touches (two when it crosses a
  /// cycle's start), into `out`; returns their count, or 0 when a piece
  /// cannot be enclosed (split it).
  int Enclose(double a, double b, const InertiaEnclosure* out[2]);

  const TrajectoryProfile& profile() const { return profile_; }
  const Tube& tube() const { return tube_; }
  /// Pieces enclosed so far (each costs one EncloseInertia).
  int computed() const { return computed_; }

 private:
  const InertiaEnclosure* InPhase(double a0, double b0);

  const TrajectoryProfile& profile_;
  CycloidGait gait_;
  Tube tube_;
  std::map<std::pair<double, double>, std::optional<InertiaEnclosure>> cache_;
  int computed_ = 0;
};

/// Assumption 3, one side (`upper`), over Assumption3Horizon and the tube of
/// `o`; method kIntervalTube. `shared` (may be null) holds the enclosures
/// of earlier checks of the same profile and tube.
/// @throws std::invalid_argument unless profile.has_leg_and_gait,
/// IsValidSchedule(s), o.IsValid() and `shared` (when given) is for this
/// profile and o's tube.
ConditionResult CertifyAssumption3(const ImpedanceSchedule& s, const TrajectoryProfile& profile,
                                   bool upper, const CertifierOptions& o,
                                   TubeEnclosures* shared = nullptr);

/// Theorem 1 for the observer gain X (s/kg), chi = o.eps, over
/// Theorem1Horizon and the tube of `o`. @throws as CertifyAssumption3.
ConditionResult CertifyTheorem1(const Matrix3d& X, const TrajectoryProfile& profile,
                                const CertifierOptions& o, TubeEnclosures* shared = nullptr);

/// The margin of A3.lower, A3.upper or T1 (`id`; X in s/kg for T1) on the
/// desired motion at time t (s, any cycle), as the checks above compute
/// their samples (within their `roundoff` of the true one). @throws
/// std::invalid_argument unless profile.has_leg_and_gait and `id` is one of
/// the three.
double TrajectoryConditionMargin(ConditionId id, const ImpedanceSchedule& s, const Matrix3d& X,
                                 const TrajectoryProfile& profile, double t, double eps);

}  // namespace vic
