// Tests of the schedule family (designer/schedule_family.h): the decision
// vector encodes and decodes a schedule, its box spans the bounds on a log
// scale with relative harmonics, Jets carry the derivative through the
// decode, and the constructor enforces its preconditions.

#include "vic/designer/schedule_family.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "designer_test_support.h"
#include "vic/designer/autodiff.h"

namespace vic::design {
namespace {

using vic::testing::ExpectInvalidArgument;
using vic::testing::RandomPoint;
using Jet = ceres::Jet<double, kJacobianLanes>;

TEST(ScheduleFamily, EncodeInvertsDecode) {
  DesignBounds bounds;
  for (MatrixStructure structure : {MatrixStructure::kDiagonal, MatrixStructure::kFull}) {
    const ScheduleFamily f({2, structure}, bounds, 2 * M_PI);
    EXPECT_EQ(f.size(), (structure == MatrixStructure::kDiagonal ? 3 : 6) * 5 * 3 + 1);
    std::mt19937 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
      const std::vector<double> x = RandomPoint(f, &rng);
      std::vector<double> back;
      std::string why;
      ASSERT_TRUE(f.Encode(f.Decode(x), &back, &why)) << why;
      for (int i = 0; i < f.size(); ++i) EXPECT_NEAR(back[i], x[i], 1e-12) << f.names()[i];
    }
  }
}

TEST(ScheduleFamily, LogScaleSpansTheBoundsAndHarmonicsAreRelative) {
  DesignBounds bounds;
  const ScheduleFamily f({1, MatrixStructure::kDiagonal}, bounds, 2 * M_PI);
  std::vector<double> x(f.size(), 0.0);
  ImpedanceSchedule s = f.Decode(x);
  EXPECT_DOUBLE_EQ(s.H.constant(0, 0), bounds.H_kg.lower);
  EXPECT_DOUBLE_EQ(s.alpha, bounds.alpha_per_s.lower);
  for (int i = 0; i < f.size(); ++i) x[i] = f.upper()[i];
  s = f.Decode(x);
  EXPECT_NEAR(s.K.constant(2, 2), bounds.K_N_per_m.upper, 1e-9 * bounds.K_N_per_m.upper);
  EXPECT_NEAR(s.K.cos_coeff[0](2, 2), bounds.max_relative_harmonic * s.K.constant(2, 2), 1e-9);
  // Outside the box: not encodable, with a reason naming the bound.
  s.K.constant(0, 0) = 2 * bounds.K_N_per_m.upper;
  std::vector<double> back;
  std::string why;
  EXPECT_FALSE(f.Encode(s, &back, &why));
  EXPECT_NE(why.find("bounds.K_N_per_m"), std::string::npos) << why;
}

TEST(ScheduleFamily, JetDecodeCarriesTheDerivative) {
  const ScheduleFamily f({1, MatrixStructure::kFull}, DesignBounds{}, 2 * M_PI);
  std::mt19937 rng(3);
  const std::vector<double> x = RandomPoint(f, &rng);
  // d K(0.3 s)(0, 1) / d x_j by forward mode against a central difference.
  const double h = 1e-6;
  // Layout (full, 1 harmonic): per matrix 3 diagonal + 3 coupling + 6 cos + 6
  // sin; K starts at 36: K0_11, K0_22, K0_12 (coupling), Kc1_12, then alpha.
  ASSERT_EQ(f.size(), 55);
  for (int j : {36, 37, 39, 45, 54}) {
    std::vector<Jet> xj(f.size());
    for (int i = 0; i < f.size(); ++i) xj[i] = Jet(x[i]);
    xj[j].v[0] = 1.0;
    const ImpedanceScheduleT<Jet> sj = f.Decode<Jet>(xj.data());
    const Jet k01 = sj.K.Evaluate(sj.omega_rad_per_s, 0.3)(0, 1) + sj.alpha;
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const ImpedanceSchedule sp = f.Decode(xp), sm = f.Decode(xm);
    const double fd = ((sp.K.Evaluate(sp.omega_rad_per_s, 0.3)(0, 1) + sp.alpha) -
                       (sm.K.Evaluate(sm.omega_rad_per_s, 0.3)(0, 1) + sm.alpha)) /
                      (2 * h);
    EXPECT_NEAR(k01.v[0], fd, 1e-6 * std::max(1.0, std::abs(fd))) << f.names()[j];
  }
}

// The constructor's written preconditions are enforced (check.h's throwing
// tier: a caller can pass these values), each message naming what is wrong.
TEST(Preconditions, ScheduleFamilyRejectsInvalidOptionsBoundsOrFrequency) {
  const DesignBounds good;
  EXPECT_NO_THROW(ScheduleFamily({8, MatrixStructure::kFull}, good, 2 * M_PI));
  ExpectInvalidArgument(
      [&] {
        ScheduleFamily({9, MatrixStructure::kDiagonal}, good, 2 * M_PI);
      },
      "family.harmonics = 9");
  ExpectInvalidArgument(
      [&] {
        ScheduleFamily({-1, MatrixStructure::kDiagonal}, good, 2 * M_PI);
      },
      "family.harmonics = -1");
  DesignBounds b = good;
  b.K_N_per_m = {100.0, 10.0};
  ExpectInvalidArgument(
      [&] {
        ScheduleFamily({1, MatrixStructure::kDiagonal}, b, 2 * M_PI);
      },
      "bounds.K_N_per_m");
  b = good;
  b.H_kg.lower = 0.0;
  ExpectInvalidArgument(
      [&] {
        ScheduleFamily({1, MatrixStructure::kDiagonal}, b, 2 * M_PI);
      },
      "bounds.H_kg");
  b = good;
  b.max_relative_harmonic = 1.0;
  ExpectInvalidArgument(
      [&] {
        ScheduleFamily({1, MatrixStructure::kDiagonal}, b, 2 * M_PI);
      },
      "bounds.max_relative_harmonic");
  for (double omega : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    ExpectInvalidArgument(
        [&] {
          ScheduleFamily({1, MatrixStructure::kDiagonal}, good, omega);
        },
        "omega_rad_per_s");
  }
}

}  // namespace
}  // namespace vic::design
