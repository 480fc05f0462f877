// Tests of SinCos3 (src/vic/sincos.h), the sines and cosines the leg's
// dynamics take their three joint angles' from, and of the Jet lanes
// EvaluateDynamics builds on them.

#include "vic/sincos.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "vic/leg_dynamics_impl.h"

namespace vic {
namespace {

// The distance from a to b in units in the last place of b.
double Ulps(double a, double b) {
  if (a == b) return 0.0;
  const double ulp =
      std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
  return std::abs(a - b) / ulp;
}

// SLEEF's functions are within 1.0 ULP of the exact value, as are glibc's,
// so the two are within 2 ULP of each other. (Not tighter: a test of exact
// equality would hold on one library version and fail on another.)
constexpr double kMaxUlps = 2.0;

TEST(SinCos3, AgreesWithTheCLibraryToTwoUlpsOverJointAngles) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-4.0 * M_PI, 4.0 * M_PI);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double a[3] = {angle(rng), angle(rng), angle(rng)};
    double s[3], c[3];
    SinCos3(a, s, c);
    for (int i = 0; i < 3; ++i) {
      worst = std::max({worst, Ulps(s[i], std::sin(a[i])), Ulps(c[i], std::cos(a[i]))});
      ASSERT_LE(Ulps(s[i], std::sin(a[i])), kMaxUlps) << "sin(" << a[i] << ")";
      ASSERT_LE(Ulps(c[i], std::cos(a[i])), kMaxUlps) << "cos(" << a[i] << ")";
    }
  }
  RecordProperty("worst_ulps", std::to_string(worst));
}

TEST(SinCos3, ExactAtZeroAndKeepsEachLaneItsOwnAngle) {
  // Lanes must not be swapped or shared: three different angles, one of
  // them 0 (sin 0 = 0 and cos 0 = 1 exactly in both libraries).
  const double a[3] = {0.0, M_PI / 2.0, -1.0};
  double s[3], c[3];
  SinCos3(a, s, c);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_LE(Ulps(s[1], 1.0), kMaxUlps);
  EXPECT_LE(std::abs(c[1]), 1e-16);  // cos of the double nearest pi/2
  EXPECT_LE(Ulps(s[2], std::sin(-1.0)), kMaxUlps);
  EXPECT_LE(Ulps(c[2], std::cos(-1.0)), kMaxUlps);
}

TEST(SinCos3, JetLanesAreTheChainRuleOfCeresSinAndCos) {
  using Jet = ceres::Jet<double, 4>;
  Vec3<Jet> theta;
  for (int i = 0; i < 3; ++i) {
    theta[i] = Jet(0.7 * i - 1.1);
    for (int l = 0; l < 4; ++l) theta[i].v[l] = 0.5 + i - 0.3 * l;
  }
  Jet s[3], c[3];
  internal::SinCosOf(theta, s, c);
  for (int i = 0; i < 3; ++i) {
    const Jet s_ref = ceres::sin(theta[i]), c_ref = ceres::cos(theta[i]);
    EXPECT_LE(Ulps(s[i].a, s_ref.a), kMaxUlps);
    EXPECT_LE(Ulps(c[i].a, c_ref.a), kMaxUlps);
    for (int l = 0; l < 4; ++l) {
      // cos a v and -sin a v, each a product of a value within 2 ULP.
      EXPECT_NEAR(s[i].v[l], s_ref.v[l], 1e-15 * std::abs(theta[i].v[l])) << i << ", " << l;
      EXPECT_NEAR(c[i].v[l], c_ref.v[l], 1e-15 * std::abs(theta[i].v[l])) << i << ", " << l;
    }
  }
}

}  // namespace
}  // namespace vic
