// Tests of the NLopt adapter (designer/vic/designer/nlopt_adapter.h): each
// gradient method the search offers solves a small constrained problem
// with a known solution, with and without the cap on CCSA's dual solve;
// the stop callback ends a run and is reported as such; the box holds.

#include "vic/designer/nlopt_adapter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlopt.hpp>
#include <string>
#include <vector>

namespace vic::design {
namespace {

// min (x0 - 1)^2 + (x1 - 2)^2 subject to x0 + x1 <= 2 and x0 - x1 <= 0.5,
// in the box [-5, 5]^2: the first constraint is active, the second not,
// and the solution is (0.5, 1.5) with f = 0.5.
NloptProblem Quadratic(int* evaluations) {
  NloptProblem p;
  p.lower = {-5.0, -5.0};
  p.upper = {5.0, 5.0};
  p.objective = [evaluations](const double* x, double* g) {
    ++*evaluations;
    if (g) {
      g[0] = 2.0 * (x[0] - 1.0);
      g[1] = 2.0 * (x[1] - 2.0);
    }
    return (x[0] - 1.0) * (x[0] - 1.0) + (x[1] - 2.0) * (x[1] - 2.0);
  };
  p.constraint_count = 2;
  p.constraints = [](const double* x, double* c, double* J) {
    c[0] = x[0] + x[1] - 2.0;
    c[1] = x[0] - x[1] - 0.5;
    if (J) {
      J[0] = 1.0;
      J[1] = 1.0;
      J[2] = 1.0;
      J[3] = -1.0;
    }
  };
  return p;
}

struct Method {
  int algorithm;
  int dual_max_evaluations;
};

class NloptAdapter : public ::testing::TestWithParam<Method> {};

TEST_P(NloptAdapter, SolvesAConstrainedQuadraticFromAFeasibleStart) {
  int evaluations = 0;
  const NloptProblem p = Quadratic(&evaluations);
  NloptSettings s;
  s.max_evaluations = 500;
  s.xtol_rel = 1e-10;
  s.ftol_rel = 1e-12;
  s.dual_max_evaluations = GetParam().dual_max_evaluations;
  std::vector<double> x = {-1.0, -1.0};
  const std::string stop = RunNlopt(GetParam().algorithm, p, s, &x);
  EXPECT_EQ(stop.rfind("stopped", 0), std::string::npos) << stop;
  EXPECT_NEAR(x[0], 0.5, 1e-4) << stop;
  EXPECT_NEAR(x[1], 1.5, 1e-4) << stop;
  EXPECT_LE(x[0] + x[1] - 2.0, 1e-6);
  EXPECT_LE(evaluations, 500);
}

INSTANTIATE_TEST_SUITE_P(Methods, NloptAdapter,
                         ::testing::Values(Method{nlopt::LD_SLSQP, 0}, Method{nlopt::LD_CCSAQ, 0},
                                           Method{nlopt::LD_CCSAQ, 50}, Method{nlopt::LD_MMA, 0},
                                           Method{nlopt::LD_MMA, 50}),
                         [](const ::testing::TestParamInfo<Method>& i) {
                           const std::string name = i.param.algorithm == nlopt::LD_SLSQP   ? "slsqp"
                                                    : i.param.algorithm == nlopt::LD_CCSAQ ? "ccsaq"
                                                                                           : "mma";
                           return name + (i.param.dual_max_evaluations > 0 ? "_capped_dual" : "");
                         });

TEST(NloptAdapter, TheStopCallbackEndsTheRunAndIsReported) {
  int evaluations = 0;
  NloptProblem p = Quadratic(&evaluations);
  p.should_stop = [&evaluations] { return evaluations >= 3; };
  NloptSettings s;
  s.max_evaluations = 500;
  s.xtol_rel = 1e-14;
  s.ftol_rel = 0.0;
  std::vector<double> x = {-1.0, -1.0};
  EXPECT_EQ(RunNlopt(nlopt::LD_CCSAQ, p, s, &x), "budget or time limit reached");
  // Asked before each evaluation: the one that finds the budget spent does
  // not run (a time limit is not overrun by one more simulation).
  EXPECT_EQ(evaluations, 3);
}

// Every method the search uses stops at the stop callback without one more
// evaluation of the objective or of the constraints.
class NloptStop : public ::testing::TestWithParam<int> {};

TEST_P(NloptStop, NothingIsEvaluatedOnceTheStopCallbackSaysStop) {
  int evaluations = 0, constraint_calls = 0;
  NloptProblem p = Quadratic(&evaluations);
  const auto constraints = p.constraints;
  p.constraints = [&](const double* x, double* c, double* J) {
    ++constraint_calls;
    constraints(x, c, J);
  };
  p.should_stop = [&evaluations] { return evaluations >= 3; };
  NloptSettings s;
  s.max_evaluations = 500;
  s.xtol_rel = 1e-14;
  s.ftol_rel = 0.0;
  s.initial_step = {0.5, 0.5};
  std::vector<double> x = {-1.0, -1.0};
  EXPECT_EQ(RunNlopt(GetParam(), p, s, &x), "budget or time limit reached");
  EXPECT_EQ(evaluations, 3);
  EXPECT_LE(constraint_calls, 3);
}

INSTANTIATE_TEST_SUITE_P(Methods, NloptStop,
                         ::testing::Values(nlopt::LD_CCSAQ, nlopt::LD_MMA, nlopt::LD_SLSQP,
                                           nlopt::LN_COBYLA),
                         [](const ::testing::TestParamInfo<int>& i) {
                           switch (i.param) {
                             case nlopt::LD_CCSAQ:
                               return std::string("ccsaq");
                             case nlopt::LD_MMA:
                               return std::string("mma");
                             case nlopt::LD_SLSQP:
                               return std::string("slsqp");
                             default:
                               return std::string("cobyla");
                           }
                         });

TEST(NloptAdapter, AStartOutsideTheBoxIsClampedAndTheEvaluationBudgetHolds) {
  int evaluations = 0;
  const NloptProblem p = Quadratic(&evaluations);
  NloptSettings s;
  s.max_evaluations = 5;
  s.xtol_rel = 1e-14;
  s.ftol_rel = 0.0;
  std::vector<double> x = {-40.0, 3.0};
  const std::string stop = RunNlopt(nlopt::LD_CCSAQ, p, s, &x);
  EXPECT_EQ(stop, "evaluation budget spent");
  EXPECT_LE(evaluations, 5);
  EXPECT_GE(x[0], -5.0);
  EXPECT_LE(x[0], 5.0);
}

}  // namespace
}  // namespace vic::design
