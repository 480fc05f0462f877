// Tests of the acceptance (designer/acceptance.h): certification on the
// exact conditions, not on the design's sample grid.

#include "vic/designer/acceptance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "designer_test_support.h"
#include "vic/designer/objective.h"
#include "vic/designer/thread_pool.h"

namespace vic::design {
namespace {

using vic::testing::Profile;
using vic::testing::ReducedDesignProblem;

TEST(Acceptance, RejectsAScheduleThatBreaksC4OnlyBetweenTheSamplesOfACoarseGrid) {
  const DesignProblem p = ReducedDesignProblem();
  const TrajectoryProfile profile = Profile(p);
  ThreadPool pool(1);
  const TrackingObjective validation(p, 0.0, &pool);
  // D = D0 + Dc8 cos(8 w t): C4 = alpha K0 + 4 w alpha Dc8 sin(8 w t) (docs/theory.md section 8)
  // dips below 0 only where sin(8 w t) < -K0 / (4 w Dc8) = -0.995, eight
  // windows of 0.004 s around t = 3/32 + m/8 s, while every sample of a
  // 16-point grid (t = j/16 s, sin = 0) sees C4 = alpha K0 > 0.
  const double w = p.omega_rad_per_s(), K0 = 800.0, alpha = 5.0;
  const double Dc8 = K0 / (4.0 * w * 0.995);
  ImpedanceSchedule s = ConstantSchedule(0.2 * Matrix3d::Identity(), 40 * Matrix3d::Identity(),
                                         K0 * Matrix3d::Identity(), alpha, w);
  s.D.cos_coeff.assign(8, Matrix3d::Zero());
  s.D.sin_coeff.assign(8, Matrix3d::Zero());
  s.D.cos_coeff[7] = Dc8 * Matrix3d::Identity();
  const double period = 2.0 * M_PI / w;
  for (int j = 0; j < 16; ++j) {
    ScheduleState<double> state;
    EvaluateScheduleState(s, period * j / 16.0, &state);
    EXPECT_GT(ConditionMargin(ConditionId::kC4, state, s.alpha, p.eps), 0.0) << j;
  }
  const Assessment a = Assess(p, s, profile, validation, "narrow C4 dips");
  EXPECT_FALSE(a.certified);
  EXPECT_FALSE(a.accepted());
  bool c4 = false;
  for (const ConditionResult& r : a.results) {
    if (r.id != ConditionId::kC4) continue;
    c4 = true;
    EXPECT_EQ(r.verdict, Verdict::kViolated);
    ASSERT_TRUE(r.has_witness);
    // The witness lies in one of the dips (within 0.003 s of a centre).
    const double phase = std::fmod(r.witness_time_s - 3.0 / 32.0 + 1.0, 1.0 / 8.0);
    EXPECT_LT(std::min(phase, 1.0 / 8.0 - phase), 0.003) << r.witness_time_s;
    double violated = 0.0;
    for (const TimeInterval& i : r.violated_intervals) violated += i.end_s - i.begin_s;
    EXPECT_LT(violated, 0.05 * period);  // a few per cent of the period, not a third
  }
  EXPECT_TRUE(c4);
}

// The certificate holds for the simulated motions only if the tube covers
// them: the acceptance says which, with both numbers.
TEST(Acceptance, SaysWhetherTheTubeCoversTheValidationRuns) {
  const std::string covered = TubeCoverageNote(0.002, 0.0015);
  EXPECT_NE(covered.find("2 mm"), std::string::npos) << covered;
  EXPECT_NE(covered.find("1.5 mm"), std::string::npos) << covered;
  EXPECT_NE(covered.find("covers the simulated motions"), std::string::npos) << covered;
  const std::string short_of = TubeCoverageNote(0.0, 0.021);
  EXPECT_NE(short_of.find("does NOT cover"), std::string::npos) << short_of;
  EXPECT_NE(short_of.find("21 mm"), std::string::npos) << short_of;

  DesignProblem p = ReducedDesignProblem();
  const TrajectoryProfile profile = Profile(p);
  ThreadPool pool(1);
  const TrackingObjective validation(p, 0.0, &pool);
  const ImpedanceSchedule s =
      ConstantSchedule(0.2 * Matrix3d::Identity(), 40 * Matrix3d::Identity(),
                       800.0 * Matrix3d::Identity(), 5.0, p.omega_rad_per_s());
  const Assessment a = Assess(p, s, profile, validation, "constant");
  ASSERT_FALSE(a.validation.runs.empty());
  double largest = 0.0;
  for (const ScenarioRun& r : a.validation.runs) largest = std::max(largest, r.max_error_m);
  EXPECT_EQ(a.largest_tracking_error_m, largest);
  EXPECT_EQ(a.tube_radius_m, p.acceptance.certifier.tube_radius_m);
  EXPECT_EQ(a.tube_covers_validation, a.tube_radius_m >= largest);
  EXPECT_NE(std::find(a.notes.begin(), a.notes.end(), TubeCoverageNote(a.tube_radius_m, largest)),
            a.notes.end());
  for (const ConditionResult& r : a.results) {
    if (!IsScheduleCondition(r.id)) {
      EXPECT_EQ(r.method, CheckMethod::kIntervalTube);
    }
  }
}

}  // namespace
}  // namespace vic::design
