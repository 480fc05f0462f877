// Tests of the library's limits on the size of a job (limits.h): CheckCount
// accepts a count up to and at its limit, refuses one beyond it, infinite
// or not a number (an estimate that overflowed), and says what, how much,
// the limit, why and where the limit is kept; and the limits keep the
// relations their comments promise.

#include "vic/limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace vic::limits {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Limits, CheckCountAcceptsUpToAndAtTheLimit) {
  std::string error = "untouched";
  EXPECT_TRUE(CheckCount(0.0, 10.0, "a job", "steps", "why", &error));
  EXPECT_TRUE(CheckCount(10.0, 10.0, "a job", "steps", "why", &error));
  EXPECT_TRUE(CheckCount(9.999, 10.0, "a job", "steps", "why", nullptr));
  // An estimate beyond every integer type is still compared exactly.
  EXPECT_TRUE(CheckCount(1e19, 1e19, "a job", "steps", "why", nullptr));
  EXPECT_EQ(error, "untouched");
}

TEST(Limits, CheckCountRefusesBeyondTheLimitInfiniteAndNotANumber) {
  const double limit = 10.0;
  for (double count : {std::nextafter(limit, kInf), 11.0, 1e19, kInf, -kInf,
                       std::numeric_limits<double>::quiet_NaN()}) {
    std::string error;
    EXPECT_FALSE(CheckCount(count, limit, "a job", "steps", "why", &error)) << count;
    EXPECT_FALSE(error.empty()) << count;
    // No error string wanted: the verdict alone.
    EXPECT_FALSE(CheckCount(count, limit, "a job", "steps", "why", nullptr)) << count;
  }
}

// "WHAT needs about COUNT UNIT, beyond the limit of LIMIT (WHY": the
// message names everything a user needs to find the typo, and the file
// where the limit lives.
TEST(Limits, CheckCountMessageSaysWhatHowMuchTheLimitAndWhy) {
  std::string error;
  ASSERT_FALSE(CheckCount(1.5e19, 1e6, "the trajectory profile", "samples",
                          "gait period / trajectory step", &error));
  EXPECT_EQ(error.rfind("the trajectory profile needs about 1.5e+19 samples", 0), 0u) << error;
  EXPECT_NE(error.find("beyond the limit of 1e+06"), std::string::npos) << error;
  EXPECT_NE(error.find("(gait period / trajectory step"), std::string::npos) << error;
  EXPECT_NE(error.find("src/vic/limits.h"), std::string::npos) << error;
  // The limit is printed to 6 significant digits, so a limit of six
  // digits appears whole (not rounded to 1.23e+05).
  ASSERT_FALSE(CheckCount(200000, 123457, "rows", "rows", "x", &error));
  EXPECT_NE(error.find("limit of 123457"), std::string::npos) << error;
  ASSERT_FALSE(CheckCount(kInf, 5, "a job", "steps", "an overflowed estimate", &error));
  EXPECT_NE(error.find("inf steps"), std::string::npos) << error;
}

// The relations the comments in limits.h rely on.
TEST(Limits, LimitsKeepTheRelationsTheirCommentsPromise) {
  // The longest gait at a 1 ms trajectory step fits the profile.
  EXPECT_LE(kMaxGaitPeriod_s / 1e-3, static_cast<double>(kMaxTrajectorySamples));
  // A fit's harmonics form a schedule the readers accept.
  EXPECT_LE(kMaxFitHarmonics, kMaxScheduleHarmonics);
  // A fit of the largest harmonic count has more rows than unknowns in the
  // largest table.
  EXPECT_GT(kMaxGainTableRows, 2 * kMaxFitHarmonics + 1);
}

}  // namespace
}  // namespace vic::limits
