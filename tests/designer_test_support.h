#pragma once
// Helpers shared by the tests of the designer's modules (schedule family,
// constraints, objective, search, acceptance, designer): the reduced design
// problem, its trajectory profile, a random point of a family's box and an
// expectation on the constructors' precondition errors. Tests only.

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "reduced_design_problem.h"
#include "vic/designer/design_problem.h"
#include "vic/designer/schedule_family.h"
#include "vic/gait.h"
#include "vic/stability_conditions.h"

namespace vic::testing {

/// The trajectory profile of `p`'s leg and gait at its trajectory step.
inline TrajectoryProfile Profile(const design::DesignProblem& p) {
  TrajectoryProfile profile;
  std::string why;
  EXPECT_TRUE(
      ComputeTrajectoryProfile(p.leg, CycloidGait(p.gait), p.trajectory_step_s, &profile, &why))
      << why;
  return profile;
}

/// A point drawn uniformly from the box of family `f`.
inline std::vector<double> RandomPoint(const design::ScheduleFamily& f, std::mt19937* rng) {
  std::vector<double> x(f.size());
  for (int i = 0; i < f.size(); ++i) {
    std::uniform_real_distribution<double> u(f.lower()[i], f.upper()[i]);
    x[i] = u(*rng);
  }
  return x;
}

/// f() throws std::invalid_argument whose message contains `needle`.
template <typename F>
void ExpectInvalidArgument(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one naming '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace vic::testing
