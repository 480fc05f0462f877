#pragma once
// The reduced design problem with everything a search, a stage or a
// SearchState refers to (family, constraints, objective, SearchInput), and
// its feasible start: shared by search_test, search_stages_test and
// search_state_test. Tests only.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "designer_test_support.h"
#include "vic/designer/design_constraints.h"
#include "vic/designer/objective.h"
#include "vic/designer/schedule_family.h"
#include "vic/designer/search.h"
#include "vic/designer/thread_pool.h"

namespace vic::testing {

struct ReducedSearch {
  design::DesignProblem problem = ReducedDesignProblem();
  TrajectoryProfile profile = Profile(problem);
  design::ThreadPool pool{2};
  design::ScheduleFamily family{problem.family, problem.bounds, problem.omega_rad_per_s()};
  design::DesignConstraints constraints{problem, family, profile, problem.design_samples,
                                        design::ExtraMargins{}};
  design::TrackingObjective objective{problem, problem.search.design_dt_s, &pool};
  design::SearchInput in;
  design::ProgressCallback progress;

  explicit ReducedSearch(const std::string& label) {
    in.problem = &problem;
    in.family = &family;
    in.constraints = &constraints;
    in.objective = &objective;
    in.label = label;
  }
  ReducedSearch(const ReducedSearch&) = delete;
  ReducedSearch& operator=(const ReducedSearch&) = delete;

  /// The reduced problem's start (kReducedProblem), a feasible point.
  std::vector<double> Start() const {
    const design::StartGains& g = *problem.start;
    std::vector<double> x;
    EXPECT_TRUE(family.Encode(
        ConstantSchedule(g.H_kg * Matrix3d::Identity(), g.D_N_s_per_m * Matrix3d::Identity(),
                         g.K_N_per_m * Matrix3d::Identity(), g.alpha_per_s,
                         problem.omega_rad_per_s()),
        &x, nullptr));
    return x;
  }
};

}  // namespace vic::testing
