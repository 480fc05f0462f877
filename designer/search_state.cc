#include "vic/designer/search_state.h"

#include <algorithm>

namespace vic::design {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Progress reports at most this often, s (and at the end of every stage).
constexpr double kProgressInterval_s = 0.25;

}  // namespace

SearchState::SearchState(const SearchInput& in, const ProgressCallback& progress)
    : in_(in), progress_(progress), start_(Clock::now()), last_report_(start_) {}

SearchPoint SearchState::Evaluate(const double* x, bool simulate) {
  const int n = in_.family->size();
  SearchPoint p;
  p.x.assign(x, x + n);
  p.g.resize(in_.constraints->size());
  in_.constraints->Evaluate(x, p.g.data());
  p.g_max = *std::max_element(p.g.begin(), p.g.end());
  ++cheap_evaluations_;
  if (simulate) {
    p.evaluation = in_.objective->Evaluate(*in_.family, x);
    p.simulated = true;
    simulations_ += static_cast<long>(in_.objective->scenarios().size());
  }
  Consider(p);
  return p;
}

void SearchState::Consider(SearchPoint& p) {
  if (p.simulated) {
    const Evaluation& e = p.evaluation;
    p.feasible = p.g_max <= 0.0 && e.ok && e.limit_violation <= 0.0;
    p.violation = std::max({p.g_max, e.limit_violation, e.ok ? -kInf : 1.0});
    if (p.feasible && (!best_.feasible || e.objective_m2 < best_.evaluation.objective_m2)) {
      best_ = p;
    }
  } else {
    p.feasible = false;
    p.violation = p.g_max;
  }
  if (!best_.feasible && p.violation < least_violating_.violation) least_violating_ = p;
  Report(false);
}

double SearchState::best_objective_m() const {
  return best_.feasible ? best_.evaluation.objective_m() : kInf;
}

void SearchState::BeginStage(const std::string& stage, const std::string& algorithm) {
  stage_ = StageReport{};
  stage_.stage = stage;
  stage_.algorithm = algorithm;
  stage_.objective_before_m = best_objective_m();
  stage_start_ = Clock::now();
  simulations_at_stage_ = simulations_;
  cheap_at_stage_ = cheap_evaluations_;
}

StageReport SearchState::EndStage(const std::string& stop) {
  stage_.simulations = simulations_ - simulations_at_stage_;
  stage_.cheap_evaluations = cheap_evaluations_ - cheap_at_stage_;
  stage_.objective_after_m = best_objective_m();
  stage_.seconds = std::chrono::duration<double>(Clock::now() - stage_start_).count();
  stage_.stop_reason = stop;
  Report(true);
  return stage_;
}

bool SearchState::OutOfTime() const {
  const double limit = in_.problem->search.max_seconds;
  return limit > 0.0 && Elapsed() > limit;
}

double SearchState::Elapsed() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void SearchState::Report(bool done) {
  if (!progress_) return;
  const Clock::time_point now = Clock::now();
  if (!done && std::chrono::duration<double>(now - last_report_).count() < kProgressInterval_s)
    return;
  last_report_ = now;
  SearchProgress p;
  p.label = in_.label;
  p.stage = stage_.stage;
  p.simulations = simulations_;
  p.best_objective_m = best_objective_m();
  p.feasible = best_.feasible;
  p.elapsed_s = Elapsed();
  p.stage_done = done;
  progress_(p);
}

}  // namespace vic::design
