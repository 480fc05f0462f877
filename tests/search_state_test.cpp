// Tests of the search's bookkeeping (designer/search_state.h): which points
// are feasible (g <= 0, within the limits, every run completed), that the
// best feasible point is never lost and the least violating one ranks the
// infeasible ones, that Evaluate records what the constraints and the
// objective give, and the stage reports' counters, times and progress.

#include "vic/designer/search_state.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "designer_test_support.h"
#include "search_test_support.h"
#include "vic/designer/design_constraints.h"
#include "vic/designer/objective.h"
#include "vic/designer/schedule_family.h"
#include "vic/designer/thread_pool.h"

namespace vic::design {
namespace {

using vic::testing::RandomPoint;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A point as a stage would hand it to Consider(): its cheap constraints'
// largest value and, when simulated, the outcome of its runs.
SearchPoint Point(double g_max, bool simulated, bool ok = true, double objective_m2 = 1e-4,
                  double limit_violation = -0.5) {
  SearchPoint p;
  p.x = {g_max, objective_m2};  // tells the points apart
  p.g = {g_max - 1.0, g_max};
  p.g_max = g_max;
  p.simulated = simulated;
  if (simulated) {
    p.evaluation.ok = ok;
    p.evaluation.objective_m2 = ok ? objective_m2 : kInf;
    p.evaluation.limit_violation = limit_violation;
  }
  return p;
}

// The reduced problem with everything a search refers to (search_test_support.h).
struct Fixture : vic::testing::ReducedSearch {
  Fixture() : ReducedSearch("state test") {}
};

TEST(SearchState, StartsWithNothingFeasible) {
  Fixture fx;
  const ProgressCallback none;
  const SearchState state(fx.in, none);
  EXPECT_FALSE(state.best().feasible);
  EXPECT_EQ(state.best_objective_m(), kInf);
  EXPECT_TRUE(state.least_violating().x.empty());
  EXPECT_EQ(state.least_violating().violation, kInf);
  EXPECT_EQ(state.simulations(), 0);
}

TEST(SearchState, FeasibleNeedsCheapConstraintsLimitsAndEveryRunCompleted) {
  Fixture fx;
  const ProgressCallback none;
  SearchState state(fx.in, none);

  SearchPoint inside = Point(-0.2, true, true, 1e-4, -0.3);
  state.Consider(inside);
  EXPECT_TRUE(inside.feasible);
  // The largest of the cheap and the limit violations (both negative here).
  EXPECT_EQ(inside.violation, -0.2);

  // g <= 0 and value <= limit hold with equality too.
  SearchPoint on_the_boundary = Point(0.0, true, true, 1e-4, 0.0);
  state.Consider(on_the_boundary);
  EXPECT_TRUE(on_the_boundary.feasible);
  EXPECT_EQ(on_the_boundary.violation, 0.0);

  SearchPoint cheap_violated = Point(0.01, true, true, 1e-6, -0.3);
  state.Consider(cheap_violated);
  EXPECT_FALSE(cheap_violated.feasible);
  EXPECT_EQ(cheap_violated.violation, 0.01);

  SearchPoint over_a_limit = Point(-0.2, true, true, 1e-6, 0.05);
  state.Consider(over_a_limit);
  EXPECT_FALSE(over_a_limit.feasible);
  EXPECT_EQ(over_a_limit.violation, 0.05);

  // A run that did not complete counts as a violation of 1 at least, even
  // with every constraint and limit met.
  SearchPoint failed_run = Point(-0.2, true, false, 0.0, -0.3);
  state.Consider(failed_run);
  EXPECT_FALSE(failed_run.feasible);
  EXPECT_EQ(failed_run.violation, 1.0);
  SearchPoint failed_and_violating = Point(3.0, true, false);
  state.Consider(failed_and_violating);
  EXPECT_EQ(failed_and_violating.violation, 3.0);

  // Not simulated: never feasible, ranked by its cheap constraints alone.
  SearchPoint cheap_only = Point(-0.2, false);
  state.Consider(cheap_only);
  EXPECT_FALSE(cheap_only.feasible);
  EXPECT_EQ(cheap_only.violation, -0.2);

  // None of the infeasible ones, some of them with a smaller objective,
  // replaced the first feasible point.
  EXPECT_EQ(state.best().x, inside.x);
  EXPECT_EQ(state.best_objective_m(), std::sqrt(1e-4));
}

// Over a seeded sequence of points of every kind, the best after each is
// the feasible one of smallest J considered so far, and while none is
// feasible the least violating is the one of smallest violation.
TEST(SearchState, NeverLosesTheIncumbentAndRanksTheInfeasible) {
  Fixture fx;
  const ProgressCallback none;
  SearchState state(fx.in, none);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> g_dist(-0.5, 0.5), j_dist(1e-6, 1e-3),
      limit_dist(-0.5, 0.2);
  std::bernoulli_distribution simulated(0.8), completed(0.9);
  double best_j = kInf;
  std::vector<double> best_x;
  double least_violation = kInf;
  std::vector<double> least_x;
  bool any_feasible = false;
  int feasible_count = 0, infeasible_before_feasible = 0;
  for (int k = 0; k < 400; ++k) {
    SearchPoint p =
        Point(g_dist(rng), simulated(rng), completed(rng), j_dist(rng), limit_dist(rng));
    p.x.push_back(k);
    const bool feasible =
        p.simulated && p.g_max <= 0.0 && p.evaluation.ok && p.evaluation.limit_violation <= 0.0;
    state.Consider(p);
    ASSERT_EQ(p.feasible, feasible) << k;
    if (feasible) {
      ++feasible_count;
      if (p.evaluation.objective_m2 < best_j) {
        best_j = p.evaluation.objective_m2;
        best_x = p.x;
      }
    } else if (!any_feasible) {
      ++infeasible_before_feasible;
      if (p.violation < least_violation) {
        least_violation = p.violation;
        least_x = p.x;
      }
      ASSERT_EQ(state.least_violating().x, least_x) << k;
      ASSERT_EQ(state.least_violating().violation, least_violation) << k;
    }
    any_feasible = any_feasible || feasible;
    ASSERT_EQ(state.best().feasible, any_feasible) << k;
    if (any_feasible) {
      ASSERT_EQ(state.best().x, best_x) << k;
      ASSERT_EQ(state.best().evaluation.objective_m2, best_j) << k;
      ASSERT_EQ(state.best_objective_m(), std::sqrt(best_j)) << k;
    }
  }
  // The sequence exercised both regimes.
  EXPECT_GT(feasible_count, 10);
  EXPECT_GT(infeasible_before_feasible, 0);
}

TEST(SearchState, EvaluateRecordsTheConstraintsAndTheRunsAtX) {
  Fixture fx;
  const ProgressCallback none;
  SearchState state(fx.in, none);
  std::mt19937 rng(3);
  const std::vector<double> x = RandomPoint(fx.family, &rng);
  const long scenarios = static_cast<long>(fx.objective.scenarios().size());

  const SearchPoint cheap = state.Evaluate(x.data(), false);
  std::vector<double> g(fx.constraints.size());
  fx.constraints.Evaluate(x.data(), g.data());
  EXPECT_EQ(cheap.x, x);
  EXPECT_EQ(cheap.g, g);
  EXPECT_EQ(cheap.g_max, fx.constraints.MaxViolation(x.data()));
  EXPECT_FALSE(cheap.simulated);
  EXPECT_EQ(state.simulations(), 0);

  const SearchPoint full = state.Evaluate(x.data(), true);
  EXPECT_TRUE(full.simulated);
  EXPECT_EQ(full.g, g);
  const Evaluation e = fx.objective.Evaluate(fx.family, x.data());
  EXPECT_EQ(full.evaluation.ok, e.ok);
  EXPECT_EQ(full.evaluation.objective_m2, e.objective_m2);
  EXPECT_EQ(full.evaluation.limit_violation, e.limit_violation);
  ASSERT_EQ(full.evaluation.runs.size(), e.runs.size());
  EXPECT_EQ(state.simulations(), scenarios);
  // The point returned is the one considered: its verdict is set.
  EXPECT_EQ(full.feasible, full.g_max <= 0.0 && e.ok && e.limit_violation <= 0.0);
  if (!full.feasible) {
    EXPECT_EQ(state.least_violating().x, x);
  }

  // The problem's own start is feasible (search_test.cpp): it becomes the best.
  const std::vector<double> start = fx.Start();
  const SearchPoint s = state.Evaluate(start.data(), true);
  ASSERT_TRUE(s.feasible);
  EXPECT_EQ(state.best().x, start);
  EXPECT_EQ(state.simulations(), 2 * scenarios);
}

TEST(SearchState, StageReportsCountWhatHappenedWithinTheStage) {
  Fixture fx;
  std::vector<SearchProgress> reports;
  const ProgressCallback progress = [&](const SearchProgress& p) { reports.push_back(p); };
  SearchState state(fx.in, progress);
  state.AddSimulations(5);
  state.AddCheapEvaluation();

  state.BeginStage("first", "nothing");
  state.AddSimulations(3);
  state.AddCheapEvaluation();
  state.AddCheapEvaluation();
  SearchPoint good = Point(-0.1, true, true, 4e-6);
  state.Consider(good);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const StageReport first = state.EndStage("done");
  EXPECT_EQ(first.stage, "first");
  EXPECT_EQ(first.algorithm, "nothing");
  EXPECT_EQ(first.stop_reason, "done");
  EXPECT_EQ(first.simulations, 3);
  EXPECT_EQ(first.cheap_evaluations, 2);
  EXPECT_EQ(first.objective_before_m, kInf);
  EXPECT_EQ(first.objective_after_m, std::sqrt(4e-6));
  EXPECT_GE(first.seconds, 0.02);
  EXPECT_LE(first.seconds, state.Elapsed());
  EXPECT_EQ(state.simulations(), 8);

  // A stage's counters start from zero; its objective before is the best so far.
  state.BeginStage("second", "still nothing");
  SearchPoint worse = Point(-0.1, true, true, 9e-6);
  state.Consider(worse);
  const StageReport second = state.EndStage("budget");
  EXPECT_EQ(second.simulations, 0);
  EXPECT_EQ(second.cheap_evaluations, 0);
  EXPECT_EQ(second.objective_before_m, std::sqrt(4e-6));
  EXPECT_EQ(second.objective_after_m, std::sqrt(4e-6));
  // The two stages did not overlap.
  EXPECT_LE(first.seconds + second.seconds, state.Elapsed());

  // Every stage ends with a report that says so, of this search and stage.
  std::vector<SearchProgress> done;
  for (const SearchProgress& p : reports) {
    EXPECT_EQ(p.label, "state test");
    if (p.stage_done) done.push_back(p);
  }
  ASSERT_EQ(done.size(), 2u);
  EXPECT_EQ(done[0].stage, "first");
  EXPECT_EQ(done[0].simulations, 8);
  EXPECT_TRUE(done[0].feasible);
  EXPECT_EQ(done[0].best_objective_m, std::sqrt(4e-6));
  EXPECT_EQ(done[1].stage, "second");
  EXPECT_LE(done[0].elapsed_s, done[1].elapsed_s);
}

// Considering points in a tight loop reports progress at most every
// quarter second (SearchState's interval), not at every point.
TEST(SearchState, ProgressIsThrottledBetweenStageEnds) {
  Fixture fx;
  int reports = 0;
  const ProgressCallback progress = [&](const SearchProgress& p) {
    EXPECT_FALSE(p.stage_done);
    ++reports;
  };
  SearchState state(fx.in, progress);
  state.BeginStage("loop", "nothing");
  const int points = 20000;
  for (int k = 0; k < points; ++k) {
    SearchPoint p = Point(-0.1, true, true, 1e-4 + k);
    state.Consider(p);
  }
  const double elapsed_s = state.Elapsed();
  const double interval_s = 0.25;
  EXPECT_LE(reports, static_cast<int>(elapsed_s / interval_s) + 1) << elapsed_s << " s";
}

TEST(SearchState, OutOfTimeOnlyWithATimeLimitAndAfterIt) {
  Fixture fx;
  const ProgressCallback none;
  fx.problem.search.max_seconds = 0.0;  // no limit
  const SearchState unlimited(fx.in, none);
  // Long enough for the first check to come before it on a loaded machine
  // (or under a sanitizer).
  fx.problem.search.max_seconds = 0.2;
  const SearchState limited(fx.in, none);
  EXPECT_FALSE(limited.OutOfTime());
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  EXPECT_TRUE(limited.OutOfTime());
  fx.problem.search.max_seconds = 0.0;
  EXPECT_FALSE(unlimited.OutOfTime());
  EXPECT_GE(unlimited.Elapsed(), 0.25);
}

}  // namespace
}  // namespace vic::design
