// Tests of the staged search (designer/search.h) on a reduced problem.

#include "vic/designer/search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "designer_test_support.h"
#include "search_test_support.h"
#include "vic/designer/design_constraints.h"
#include "vic/designer/objective.h"
#include "vic/designer/schedule_family.h"
#include "vic/designer/thread_pool.h"

namespace vic::design {
namespace {

// Every gradient method of SearchOptions: the same properties.
class Search : public ::testing::TestWithParam<GradientMethod> {};

TEST_P(Search, NeverLosesItsFeasibleStartAndEndsFeasible) {
  vic::testing::ReducedSearch fx("test");
  fx.problem.search.gradient_method = GetParam();
  const ScheduleFamily& f = fx.family;
  const DesignConstraints& c = fx.constraints;
  const TrackingObjective& obj = fx.objective;
  SearchInput& in = fx.in;
  in.starts = {fx.Start()};
  in.best_point_restarts = 2;
  int reports = 0;
  const SearchResult r = RunSearch(in, [&](const SearchProgress&) { ++reports; });
  ASSERT_TRUE(r.feasible);
  EXPECT_TRUE(std::isfinite(r.start_objective_m));
  // The result is the best point seen: never worse than the feasible start,
  // and what it reports is what a fresh evaluation of it gives.
  EXPECT_LE(r.evaluation.objective_m(), r.start_objective_m);
  // (The gradient stage's values come from its Jet runs: equal to round-off.)
  EXPECT_NEAR(obj.Evaluate(f, r.x.data()).objective_m2, r.evaluation.objective_m2,
              1e-9 * r.evaluation.objective_m2);
  EXPECT_LE(c.MaxViolation(r.x.data()), 0.0);
  EXPECT_LE(r.evaluation.limit_violation, 0.0);
  EXPECT_GT(reports, 0);
  // Each stage starts from the best so far and never loses it.
  ASSERT_GE(r.stages.size(), 2u);
  for (std::size_t i = 1; i < r.stages.size(); ++i) {
    EXPECT_LE(r.stages[i].objective_after_m, r.stages[i].objective_before_m) << r.stages[i].stage;
  }
  // The gradient stages name the method they ran, and after the start's
  // comes at least one from the best point.
  ASSERT_GE(r.stages.size(), 3u);
  EXPECT_EQ(r.stages[1].stage, "gradient from start 1");
  EXPECT_EQ(r.stages[2].stage, "gradient from the best point");
  EXPECT_LE(r.stages.size(), 4u);
  for (std::size_t i = 1; i < r.stages.size(); ++i) {
    EXPECT_EQ(r.stages[i].algorithm.rfind(GradientMethodAlgorithm(GetParam()), 0), 0u)
        << r.stages[i].algorithm;
  }
}

// With several starts and a screen of k evaluations, every start's stage
// spends at most k gradient evaluations, the best point they reach then gets
// the whole budget, and nothing screens a single start.
TEST(SearchScreening, EveryStartGetsTheScreenAndTheBestPointTheWholeBudget) {
  vic::testing::ReducedSearch fx("test");
  SearchInput& in = fx.in;
  in.starts = {fx.Start()};
  in.random_starts = 2;
  in.gradient_evaluations = 12;
  in.screening_evaluations = 4;
  const SearchResult r = RunSearch(in, [](const SearchProgress&) {});
  ASSERT_TRUE(r.feasible);
  // start, three screens, the continuation.
  ASSERT_EQ(r.stages.size(), 5u);
  double best_screened = r.stages[0].objective_after_m;
  for (int k = 1; k <= 3; ++k) {
    const StageReport& s = r.stages[k];
    EXPECT_EQ(s.stage, "gradient from start " + std::to_string(k) + " (screen)");
    // One cheap-constraint evaluation per gradient evaluation.
    EXPECT_GE(s.cheap_evaluations, 1);
    EXPECT_LE(s.cheap_evaluations, in.screening_evaluations) << s.stage;
    best_screened = std::min(best_screened, s.objective_after_m);
  }
  const StageReport& go_on = r.stages[4];
  EXPECT_EQ(go_on.stage, "gradient from the best screened point");
  EXPECT_EQ(go_on.objective_before_m, best_screened);
  EXPECT_GT(go_on.cheap_evaluations, in.screening_evaluations);
  EXPECT_LE(go_on.cheap_evaluations, in.gradient_evaluations);
  EXPECT_LE(r.evaluation.objective_m(), best_screened);

  // One start: the whole budget at once, no screen.
  in.random_starts = 0;
  const SearchResult one = RunSearch(in, [](const SearchProgress&) {});
  ASSERT_EQ(one.stages.size(), 2u);
  EXPECT_EQ(one.stages[1].stage, "gradient from start 1");
  EXPECT_GT(one.stages[1].cheap_evaluations, in.screening_evaluations);
}

// A screen in which no start gets inside the constraints says nothing
// about where the starts end: it is dropped, and every start then runs the
// whole budget from its own start (not from where its screen stopped).
TEST(SearchScreening, AScreenThatFindsNothingFeasibleIsDroppedForWholeStagesFromTheStarts) {
  vic::testing::ReducedSearch fx("test");
  SearchInput& in = fx.in;
  // Two starts outside C3 (D - alpha H = 5 - 10 or 5 - 12 N s/m < 0); a
  // screen of one evaluation only evaluates them where they are.
  auto outside = [&](double alpha) {
    std::vector<double> x;
    EXPECT_TRUE(fx.family.Encode(
        ConstantSchedule(0.2 * Matrix3d::Identity(), 5.0 * Matrix3d::Identity(),
                         8000.0 * Matrix3d::Identity(), alpha, fx.problem.omega_rad_per_s()),
        &x, nullptr));
    return x;
  };
  in.starts = {outside(50.0), outside(60.0)};
  in.random_starts = 0;
  in.gradient_evaluations = 12;
  in.screening_evaluations = 1;
  const SearchResult r = RunSearch(in, [](const SearchProgress&) {});
  // start, two screens, two whole stages, then at most the restarts.
  ASSERT_GE(r.stages.size(), 5u);
  for (int k = 1; k <= 2; ++k) {
    EXPECT_EQ(r.stages[k].stage, "gradient from start " + std::to_string(k) + " (screen)");
    EXPECT_FALSE(std::isfinite(r.stages[k].objective_after_m)) << "a screen found a feasible point";
  }
  for (int k = 1; k <= 2; ++k) {
    const StageReport& s = r.stages[2 + k];
    EXPECT_EQ(s.stage, "gradient from start " + std::to_string(k) + " (screen inconclusive)");
    EXPECT_GT(s.cheap_evaluations, in.screening_evaluations) << s.stage;
    EXPECT_LE(s.cheap_evaluations, in.gradient_evaluations) << s.stage;
  }
  for (const StageReport& s : r.stages)
    EXPECT_NE(s.stage, "gradient from the best screened point") << "the screen was not dropped";
}

INSTANTIATE_TEST_SUITE_P(Methods, Search,
                         ::testing::Values(GradientMethod::kCcsaq, GradientMethod::kSlsqp,
                                           GradientMethod::kMma),
                         [](const ::testing::TestParamInfo<GradientMethod>& i) {
                           return std::string(GradientMethodName(i.param));
                         });

}  // namespace
}  // namespace vic::design
