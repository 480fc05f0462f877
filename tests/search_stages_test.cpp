// Tests of the search's stages (designer/search_stages.h) on the reduced
// problem: the gradient and derivative-free stages never lose the
// incumbent, keep to their evaluation budgets and stop once out of time.

#include "vic/designer/search_stages.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "designer_test_support.h"
#include "search_test_support.h"
#include "vic/designer/design_constraints.h"
#include "vic/designer/objective.h"
#include "vic/designer/schedule_family.h"
#include "vic/designer/search_state.h"
#include "vic/designer/thread_pool.h"

namespace vic::design {
namespace {

using vic::testing::RandomPoint;

// The reduced problem with everything a search refers to (search_test_support.h).
struct Fixture : vic::testing::ReducedSearch {
  Fixture() : ReducedSearch("stages test") {}

  // The first of a seeded sequence of points of the box that fails the
  // cheap constraints.
  std::vector<double> InfeasiblePoint(unsigned seed) const {
    std::mt19937 rng(seed);
    for (int k = 0; k < 100; ++k) {
      std::vector<double> x = RandomPoint(family, &rng);
      if (constraints.MaxViolation(x.data()) > 0.0) return x;
    }
    ADD_FAILURE() << "no infeasible point in 100 draws";
    return {};
  }

  bool InBox(const std::vector<double>& x) const {
    for (int i = 0; i < family.size(); ++i) {
      if (!(x[i] >= family.lower()[i] && x[i] <= family.upper()[i])) return false;
    }
    return true;
  }
};

// Every gradient evaluation costs one cheap-constraint evaluation; the
// stage makes at most its budget of them, and the best point after it is at
// least as good as the incumbent before it and is what it claims.
TEST(GradientStage, NeverLosesTheIncumbentAndKeepsItsBudget) {
  Fixture fx;
  SearchState state(fx.in, fx.progress);
  const std::vector<double> start = fx.Start();
  ASSERT_TRUE(state.Evaluate(start.data(), true).feasible);
  const double incumbent_m = state.best_objective_m();
  for (int budget : {1, 3}) {
    const double before_m = state.best_objective_m();
    state.BeginStage("gradient", "test");
    const std::string stop = GradientStage(&state, state.best().x, budget);
    const StageReport r = state.EndStage(stop);
    EXPECT_FALSE(stop.empty());
    EXPECT_GE(r.cheap_evaluations, 1) << budget;
    EXPECT_LE(r.cheap_evaluations, budget) << budget;
    EXPECT_GT(r.simulations, 0);
    ASSERT_TRUE(state.best().feasible);
    EXPECT_LE(state.best_objective_m(), before_m);
    EXPECT_EQ(r.objective_before_m, before_m);
    EXPECT_EQ(r.objective_after_m, state.best_objective_m());
  }
  EXPECT_LE(state.best_objective_m(), incumbent_m);
  // The incumbent is feasible where it is, by a fresh evaluation.
  const SearchPoint& b = state.best();
  EXPECT_LE(fx.constraints.MaxViolation(b.x.data()), 0.0);
  const Evaluation e = fx.objective.Evaluate(fx.family, b.x.data());
  EXPECT_TRUE(e.ok);
  EXPECT_LE(e.limit_violation, 0.0);
  // (The gradient stage's values come from its Jet or adjoint runs: equal
  // to round-off.)
  EXPECT_NEAR(e.objective_m2, b.evaluation.objective_m2, 1e-9 * b.evaluation.objective_m2);
}

// A stage from a worse point than the incumbent cannot replace it with
// anything worse.
TEST(GradientStage, FromAWorsePointKeepsTheBetterIncumbent) {
  Fixture fx;
  SearchState state(fx.in, fx.progress);
  const std::vector<double> start = fx.Start();
  ASSERT_TRUE(state.Evaluate(start.data(), true).feasible);
  const double incumbent_m = state.best_objective_m();
  // A random point of the box outside the cheap constraints: typically far
  // from the start, whatever its J.
  const std::vector<double> other = fx.InfeasiblePoint(9);
  GradientStage(&state, other, 2);
  EXPECT_TRUE(state.best().feasible);
  EXPECT_LE(state.best_objective_m(), incumbent_m);
}

// Every derivative-free evaluation simulates every scenario once: at most
// the budget of them; the incumbent is never lost.
TEST(DerivativeFreeStage, NeverLosesTheIncumbentAndKeepsItsBudget) {
  Fixture fx;
  SearchState state(fx.in, fx.progress);
  const std::vector<double> start = fx.Start();
  ASSERT_TRUE(state.Evaluate(start.data(), true).feasible);
  const double before_m = state.best_objective_m();
  const long scenarios = static_cast<long>(fx.objective.scenarios().size());
  const int budget = 6;
  const long simulations_before = fx.objective.simulations();
  state.BeginStage("derivative-free", "test");
  const std::string stop = DerivativeFreeStage(&state, start, budget);
  const StageReport r = state.EndStage(stop);
  EXPECT_FALSE(stop.empty());
  EXPECT_GE(r.simulations, scenarios);
  EXPECT_LE(r.simulations, budget * scenarios);
  EXPECT_EQ(fx.objective.simulations() - simulations_before, r.simulations);
  // One cheap evaluation with each simulation.
  EXPECT_EQ(r.cheap_evaluations * scenarios, r.simulations);
  ASSERT_TRUE(state.best().feasible);
  EXPECT_LE(state.best_objective_m(), before_m);
  EXPECT_LE(fx.constraints.MaxViolation(state.best().x.data()), 0.0);
  EXPECT_TRUE(fx.InBox(state.best().x));
}

// Once the search is out of time (SearchOptions::max_seconds), a stage
// stops at its next evaluation whatever its budget: NLopt's adapter asks
// before each evaluation, and the evaluation it was asking for is the only
// one that still runs.
TEST(SearchStages, OutOfTimeStopsAStageAfterAtMostOneEvaluation) {
  Fixture fx;
  const std::vector<double> start = fx.Start();
  const long scenarios = static_cast<long>(fx.objective.scenarios().size());
  fx.problem.search.max_seconds = 1e-6;
  SearchState state(fx.in, fx.progress);
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(state.OutOfTime());

  state.BeginStage("gradient", "test");
  const std::string gradient_stop = GradientStage(&state, start, 50);
  const StageReport gradient = state.EndStage(gradient_stop);
  EXPECT_LE(gradient.cheap_evaluations, 1) << gradient_stop;
  EXPECT_EQ(gradient_stop, "budget or time limit reached");

  state.BeginStage("derivative-free", "test");
  const std::string free_stop = DerivativeFreeStage(&state, start, 50);
  const StageReport free = state.EndStage(free_stop);
  EXPECT_LE(free.simulations, scenarios) << free_stop;
  EXPECT_EQ(free_stop, "budget or time limit reached");
}

}  // namespace
}  // namespace vic::design
