#pragma once
// The default design problem for any leg (docs/design.md, "A problem for
// your leg"): the paper leg's default problem (data/default_design.yaml)
// carried over to another leg by stated rules, so that `vic design --leg
// robot.urdf --foot FL_foot` needs no problem file.
//
//   vic::design::LegProblemFacts facts;   // from the URDF: body mass, legs
//   const vic::design::LegProblem lp = vic::design::ScaledDesignProblem(leg, facts);
//   ...lp.problem is a whole DesignProblem; lp.derivations says where every
//   number came from, one line each...
//
// The rules (each derivation line names its own):
//  - lengths by L / L_ref, the leg length L = |knee - hip pitch| +
//    |foot - knee| (ChainShape::segment_length_m[1] + [2]) against the
//    paper leg's L_ref = 0.732 m; times by sqrt(L / L_ref) (equal Froude
//    number: dynamic similarity under gravity);
//  - forces by the standing load W = (m_leg + m_body / n_stance) g against
//    the paper leg's W_ref = 0.8 kg g; the ground's stiffness by the leg's
//    own weight over L (so that the foot's contact frequency on it scales
//    as sqrt(g / L), as the gait's); the search's step by the time scale;
//  - the K box from the torque limits: the weakest joint's torque over L is
//    the foot force it can hold, and K_max holds it at L / 714 of error
//    (the paper leg's 20000 N/m at 15 N m);
//  - the H box and the start from lambda(M_e) along the gait (Assumption 3);
//  - sensor noise, the controller rate, mass errors, the search and the
//    acceptance as in the default problem (properties of the hardware and
//    of the method, not of the leg's size).
//
// Units: m, s, kg, N, N m; H in kg, D in N s/m, K in N/m, alpha in 1/s.

#include <optional>
#include <string>
#include <vector>

#include "vic/designer/design_problem.h"
#include "vic/gait.h"
#include "vic/leg_model.h"

namespace vic::design {

/// The reference the rules scale from: the paper leg's default problem.
namespace paper_reference {
inline constexpr double kLegLength_m = 0.35 + 0.382;  ///< L_ref: thigh + calf
inline constexpr double kLegMass_kg = 0.8;            ///< the leg's own mass
/// A body of a quadruped whose legs weigh what a URDF's leg weighs, when the
/// URDF gives the root no mass and none is stated: Go1's, 5.561 kg (its
/// URDF's trunk with the bodies fixed to it) over its leg's 1.885 kg, on
/// four legs. The paper leg's default problem carries 2.95 x 0.8 = 2.36 kg.
inline constexpr double kBodyToLegMass = 2.95;
inline constexpr int kRuleLegs = 4;
inline constexpr double kBodyMass_kg = kBodyToLegMass * kLegMass_kg;
/// The standing load W_ref / g: the leg and its share of the body over
/// 4 x 0.75 = 3 legs in stance, kg.
inline constexpr double kStandingMass_kg = kLegMass_kg + kBodyMass_kg / 3.0;
inline constexpr double kTorque_Nm = 15.0;  ///< every joint's limit
inline constexpr double kMaxStiffness_N_per_m = 20000.0;
}  // namespace paper_reference

/// What the robot adds to the leg (from its URDF, or stated).
struct LegProblemFacts {
  /// The body the legs carry, kg (the URDF's root link with every body fixed
  /// to it, or paper_reference::kBodyToLegMass x the leg's mass when the
  /// URDF gives the root none); 0 = none (a leg on a fixed rig, stated).
  double body_mass_kg = 0.0;
  /// Where body_mass_kg came from, for the derivation ("the URDF's trunk").
  std::string body_source = "none";
  /// The robot's legs (moving joints on its root body); >= 1.
  int legs = 1;
  /// The gait to use instead of the scaled one; its lengths are in the
  /// leg's frame C.
  std::optional<GaitParameters> gait;
  /// The controller's rate, Hz (zero-order hold), and the gain table's.
  double control_rate_Hz = 500.0;
};

/// A problem built by ScaledDesignProblem and how.
struct LegProblem {
  DesignProblem problem;
  /// One line per derived number: "quantity = value: rule".
  std::vector<std::string> derivations;
};

/// The default problem for `leg` (see the rules above). Throws
/// std::invalid_argument when the leg has no length, the facts are out of
/// range (legs < 1, a negative or non-finite mass, a rate <= 0) or the
/// gait leaves the leg's reach (the message names the gait field).
LegProblem ScaledDesignProblem(const LegModel& leg, const LegProblemFacts& facts);

/// L = |knee - hip pitch| + |foot - knee|, m.
double LegLength(const LegModel& leg);

}  // namespace vic::design
