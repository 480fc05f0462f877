#pragma once
// The stages of the search (search.h), each a local method run from one
// point through NLopt (nlopt_adapter.h). Every point a stage evaluates goes
// through the SearchState, which keeps the best feasible one: a stage can
// only add to what is known.

#include <string>
#include <vector>

#include "vic/designer/search_state.h"

namespace vic::design {

/// The problem's gradient method (SearchOptions::gradient_method: NLopt
/// LD_CCSAQ by default) on J(x) / J(start) subject to the cheap constraints (exact
/// Jacobian: Jets through the conditions, d lambda = v^T dS v) and the
/// scenario limits (the derivative of each run's maximum, at the step where
/// it occurs), with the exact gradient of J through the simulator
/// (TrackingObjective::Gradient: the adjoint of the control loop or
/// forward-mode Jets, whichever is cheaper). At most `max_evaluations`
/// gradient evaluations (each a few simulations of every scenario on Jets).
std::string GradientStage(SearchState* state, const std::vector<double>& x0, int max_evaluations);

/// NLopt LN_COBYLA from x0 with the same constraints, every point simulated
/// (derivative-free: for problems where the maxima behind the limits switch
/// between steps too often for a gradient method). At most
/// `max_evaluations` simulations.
std::string DerivativeFreeStage(SearchState* state, const std::vector<double>& x0,
                                int max_evaluations);

}  // namespace vic::design
