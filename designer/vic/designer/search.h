#pragma once
// The constrained search of SPEC 10, in stages that each start from the best
// feasible point found so far and never lose it:
//
//  0. feasibility (only if no start is feasible): NLopt LN_COBYLA minimises
//     the largest normalised violation of the cheap constraints (no
//     simulation). If that stays > 0 the problem is infeasible, and the
//     constraints and bounds active at the least-violating point are the
//     binding ones reported.
//  1. global: NLopt GN_ISRES (stochastic ranking evolution strategy, seeded)
//     over the whole box, its first individual the feasible start.
//     Candidates that fail the cheap constraints get a penalty value without
//     a simulation; the budget counts simulated candidates only.
//  2. local: NLopt LN_COBYLA from the best point, with the cheap
//     constraints, the scenario limits and "the run completed" as
//     inequality constraints (derivative-free: the limits are maxima over a
//     run, not smooth).
//  3. refinement: Ceres Levenberg-Marquardt on the tracking residuals r
//     (J = |r|^2), the Jacobian exact by automatic differentiation through
//     the simulator. Feasibility is kept by the trust region: a trial step
//     that breaks a constraint or a limit is reported as a failed
//     evaluation, which Ceres rejects and answers with a smaller step.
//     Least squares with an exact Jacobian gives Gauss-Newton steps, which
//     converge in a few iterations near a minimum where derivative-free
//     COBYLA crawls.
//
// Deterministic: ISRES draws from NLopt's generator seeded with
// SearchOptions::seed before the stage; everything else is deterministic
// and the parallel scenario runs are reduced in a fixed order.

#include <functional>
#include <string>
#include <vector>

#include "vic/designer/design_constraints.h"
#include "vic/designer/design_problem.h"
#include "vic/designer/objective.h"
#include "vic/designer/schedule_family.h"

namespace vic::design {

/// What a long search reports as it goes (SearchOptions never prints).
struct SearchProgress {
  std::string label;            ///< which search: "constant", "variable", ...
  std::string stage;            ///< "feasibility", "global", "local", "refinement"
  long simulations = 0;         ///< scenario runs so far in this search
  double best_objective_m = 0;  ///< sqrt(J) of the best feasible point (inf: none yet)
  bool feasible = false;        ///< a feasible point is known
  double elapsed_s = 0.0;       ///< since the search began
  bool stage_done = false;      ///< the last report of a stage
};

using ProgressCallback = std::function<void(const SearchProgress&)>;

/// One stage, for reports.
struct StageReport {
  std::string stage, algorithm;
  long simulations = 0;       ///< scenario runs (a Jacobian chunk counts one)
  long cheap_rejections = 0;  ///< candidates rejected without a simulation
  double objective_before_m = 0.0, objective_after_m = 0.0;  ///< sqrt(J), inf = none feasible
  double seconds = 0.0;
  std::string stop_reason;
};

struct SearchInput {
  const DesignProblem* problem = nullptr;  ///< limits and options used
  const ScheduleFamily* family = nullptr;
  const DesignConstraints* constraints = nullptr;
  const TrackingObjective* objective = nullptr;  ///< at the design dt
  /// Starting points (decision vectors); the best feasible one is the
  /// incumbent. At least one.
  std::vector<std::vector<double>> starts;
  bool global = true, local = true, refine = true;
  /// The global stage searches the box around its start whose half-width is
  /// this fraction of each variable's range (clipped to the bounds); 1 = the
  /// whole box. A variable search that starts from the constant optimum
  /// explores near it: random points of the whole 46-dimensional box almost
  /// never satisfy C4 (measured: none of 10599 for the default problem).
  double global_box_fraction = 1.0;
  std::string label;  ///< for progress reports
};

struct SearchResult {
  bool feasible = false;  ///< x satisfies every constraint and limit, its runs completed
  std::vector<double> x;  ///< best feasible point (or, if infeasible, the least violating)
  ImpedanceSchedule schedule;
  Evaluation evaluation;           ///< at x, design dt
  double start_objective_m = 0.0;  ///< sqrt(J) of the best feasible start (inf: none)
  std::vector<StageReport> stages;
  /// When infeasible: the constraints, limits and bounds that bind.
  std::vector<std::string> binding;
  long simulations = 0;
};

/// Runs the stages of `in` (see above). Throws std::invalid_argument if a
/// start has the wrong size.
SearchResult RunSearch(const SearchInput& in, const ProgressCallback& progress);

}  // namespace vic::design
