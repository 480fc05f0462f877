#pragma once
// A thin C++ face on NLopt for the search stages: the objective and the
// inequality constraints as std::function (with or without gradients),
// NLopt's exceptions for a stopped run turned into a stop reason, and the
// reason in words. No search logic here.

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace vic::design {

/// min f(x) subject to c(x) <= 0 (componentwise), lower <= x <= upper.
struct NloptProblem {
  std::vector<double> lower, upper;
  /// f(x); `grad` (n entries) is null for a derivative-free algorithm.
  std::function<double(const double* x, double* grad)> objective;
  /// c(x) into `c` (constraint_count entries) and, when `jacobian` is not
  /// null, dc/dx row-major (constraint_count x n).
  std::function<void(const double* x, double* c, double* jacobian)> constraints;
  int constraint_count = 0;
  /// NLopt's feasibility tolerance on each constraint (its unit).
  double constraint_tolerance = 0.0;
  /// Asked before each evaluation; true stops the run (budget, time).
  std::function<bool()> should_stop;
};

struct NloptSettings {
  int max_evaluations = 100;
  double xtol_rel = 1e-6;
  double ftol_rel = 1e-8;
  /// First step of a derivative-free algorithm, per variable (empty: NLopt's).
  std::vector<double> initial_step;
  /// Stop as soon as f <= this (-inf: never).
  double stop_value = -std::numeric_limits<double>::infinity();
  /// LD_MMA and LD_CCSAQ solve a dual problem at every step, by default to
  /// a relative tolerance of 1e-14 within 100000 evaluations (NLopt's
  /// defaults), which on a problem with a few hundred near-active
  /// constraints can take a minute for one step. When positive, the dual
  /// solve stops at this many evaluations or dual_ftol_rel, whichever
  /// comes first. Other algorithms ignore both.
  int dual_max_evaluations = 0;
  double dual_ftol_rel = 1e-14;
};

/// Runs `algorithm` (an nlopt::algorithm value, e.g. nlopt::LD_SLSQP) from
/// x (updated to NLopt's final point) and returns why it stopped, in words.
/// Never throws for a run that stops early or is round-off limited.
std::string RunNlopt(int algorithm, const NloptProblem& problem, const NloptSettings& settings,
                     std::vector<double>* x);

}  // namespace vic::design
