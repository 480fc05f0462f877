#include "vic/designer/nlopt_adapter.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <nlopt.hpp>
#include <stdexcept>

namespace vic::design {
namespace {

struct Data {
  const NloptProblem* problem;
  nlopt::opt* opt;
  bool stopped = false;
};

// Once the stop callback says stop, nothing more is evaluated: NLopt is
// told to stop and gets values it cannot take for a best point (an
// objective of +inf, every constraint violated), which its methods check
// for a forced stop before they use; the caller's bookkeeping keeps the
// best point, not NLopt's.
double Objective(unsigned n, const double* x, double* grad, void* d) {
  Data& data = *static_cast<Data*>(d);
  if (!data.stopped && data.problem->should_stop && data.problem->should_stop()) {
    data.stopped = true;
    data.opt->force_stop();
  }
  if (data.stopped) {
    if (grad) std::fill(grad, grad + n, 0.0);
    return HUGE_VAL;
  }
  return data.problem->objective(x, grad);
}

void Constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* d) {
  const Data& data = *static_cast<const Data*>(d);
  if (data.stopped) {
    std::fill(result, result + m, HUGE_VAL);
    if (grad) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
    return;
  }
  data.problem->constraints(x, result, grad);
}

const char* ResultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "converged";
    case nlopt::STOPVAL_REACHED:
      return "target reached";
    case nlopt::FTOL_REACHED:
      return "objective tolerance reached";
    case nlopt::XTOL_REACHED:
      return "step tolerance reached";
    case nlopt::MAXEVAL_REACHED:
      return "evaluation budget spent";
    case nlopt::MAXTIME_REACHED:
      return "time limit reached";
    default:
      return "stopped";
  }
}

}  // namespace

std::string RunNlopt(int algorithm, const NloptProblem& problem, const NloptSettings& settings,
                     std::vector<double>* x) {
  const unsigned n = static_cast<unsigned>(problem.lower.size());
  nlopt::opt opt(static_cast<nlopt::algorithm>(algorithm), n);
  opt.set_lower_bounds(problem.lower);
  opt.set_upper_bounds(problem.upper);
  Data data{&problem, &opt};
  opt.set_min_objective(Objective, &data);
  if (problem.constraint_count > 0) {
    opt.add_inequality_mconstraint(
        Constraints, &data,
        std::vector<double>(problem.constraint_count, problem.constraint_tolerance));
  }
  opt.set_maxeval(settings.max_evaluations);
  opt.set_xtol_rel(settings.xtol_rel);
  opt.set_ftol_rel(settings.ftol_rel);
  opt.set_stopval(settings.stop_value);
  if (!settings.initial_step.empty()) opt.set_initial_step(settings.initial_step);
  const bool ccsa = algorithm == nlopt::LD_MMA || algorithm == nlopt::LD_CCSAQ;
  if (ccsa && settings.dual_max_evaluations > 0) {
    // NLopt takes the dual solver's stopping rules from the "local
    // optimizer" (its algorithm, LD_MMA, is NLopt's default for the dual).
    nlopt::opt dual(nlopt::LD_MMA, n);
    dual.set_maxeval(settings.dual_max_evaluations);
    dual.set_ftol_rel(settings.dual_ftol_rel);
    opt.set_local_optimizer(dual);
  }
  for (unsigned i = 0; i < n; ++i) {
    (*x)[i] = std::min(problem.upper[i], std::max(problem.lower[i], (*x)[i]));
  }
  double f = 0.0;
  try {
    return ResultName(opt.optimize(*x, f));
  } catch (const nlopt::forced_stop&) {
    return "budget or time limit reached";
  } catch (const nlopt::roundoff_limited&) {
    return "round-off limited";
  } catch (const std::runtime_error& e) {
    // NLopt's generic failure (e.g. SLSQP's "more than 3*n iterations in
    // LSQ subproblem"): the incumbent is kept by the caller.
    return std::string("stopped: ") + e.what();
  }
}

}  // namespace vic::design
