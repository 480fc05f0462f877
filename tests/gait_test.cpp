// Property tests of the desired gait (docs/theory.md section 3): analytic derivatives against
// finite differences in swing and both stance modes, continuity and the
// documented jumps at the phase switches, and the switch schedule the
// simulator's step boundaries come from.

#include "vic/gait.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "vic/limits.h"

namespace vic {
namespace {

// Table 1: dx = 0.2 m, h = 0.15 m, Ts = 0.25 s, so 2 pi/Ts = 25.1 rad/s.
// Five-point central differences with step h: truncation h^4 w^5 A / 30 with
// w = 25.1 rad/s and A ~ 0.2 m gives ~7e-13 of the derivative's size at
// h = 1e-4 s; cancellation ~ eps A / h ~ 3e-13 of it. 1e-9 leaves a factor
// 1000 for the faster swings of the variants below and stays tight enough to
// see a wrong factor (2 pi, Ts vs T) by nine orders.
constexpr double kFdStep_s = 1e-4;
constexpr double kFdRelTol = 1e-9;
// Exact expressions evaluated twice in different forms: a few ulps.
constexpr double kRoundOffTol = 1e-12;

GaitParameters TableOne(StanceMode mode) {
  GaitParameters p;
  p.stance = mode;
  return p;
}

// A gait unlike Table 1 in every field, to catch a formula that only works
// for the defaults (e.g. T = 1 hiding a missing division by T).
GaitParameters Variant(StanceMode mode) {
  GaitParameters p;
  p.period_s = 0.8;
  p.swing_s = 0.3;
  p.x_start_m = -0.07;
  p.x_end_m = 0.12;
  p.z_stance_m = -0.45;
  p.height_m = 0.09;
  p.y_m = -0.13;
  p.stance = mode;
  return p;
}

std::vector<GaitParameters> AllGaits() {
  return {TableOne(StanceMode::kReturn), TableOne(StanceMode::kHold), Variant(StanceMode::kReturn),
          Variant(StanceMode::kHold)};
}

std::string Describe(const GaitParameters& p) {
  return std::string(p.stance == StanceMode::kReturn ? "return" : "hold") +
         " T = " + std::to_string(p.period_s) + " Ts = " + std::to_string(p.swing_s);
}

template <typename F>
Vector3d CentralDifference(const F& f, double t) {
  const double h = kFdStep_s;
  return ((f(t - 2.0 * h) - f(t + 2.0 * h)) + 8.0 * (f(t + h) - f(t - h))) / (12.0 * h);
}

// The fastest angular rate of the gait's laws, 2 pi / min(Ts, T - Ts).
double FastestRate(const GaitParameters& p) {
  return 2.0 * M_PI / std::min(p.swing_s, p.period_s - p.swing_s);
}

// Times strictly inside a phase, at least 3 FD steps from any switch, over
// three cycles (so that t mod T is exercised).
std::vector<double> InteriorTimes(const GaitParameters& p, bool swing) {
  std::vector<double> times;
  const double margin = 3.0 * kFdStep_s;
  for (int cycle = 0; cycle < 3; ++cycle) {
    const double begin = cycle * p.period_s + (swing ? 0.0 : p.swing_s) + margin;
    const double end = cycle * p.period_s + (swing ? p.swing_s : p.period_s) - margin;
    for (int i = 0; i <= 50; ++i) times.push_back(begin + (end - begin) * i / 50.0);
  }
  return times;
}

// The gait's velocity and acceleration at `t` against central differences
// of its position and velocity, relative to the amplitude `A` (m) and the
// fastest rate `w` (rad/s) of its laws.
void ExpectDerivativesMatchCentralDifferences(const CycloidGait& gait, const GaitParameters& p,
                                              double t, double A, double w) {
  const GaitSample g = gait.Evaluate(t);
  const Vector3d v_fd = CentralDifference([&](double s) { return gait.Evaluate(s).position_H; }, t);
  const Vector3d a_fd = CentralDifference([&](double s) { return gait.Evaluate(s).velocity_H; }, t);
  EXPECT_LT((g.velocity_H - v_fd).norm(), kFdRelTol * A * w) << Describe(p) << " t = " << t;
  EXPECT_LT((g.acceleration_H - a_fd).norm(), kFdRelTol * A * w * w) << Describe(p) << " t = " << t;
}

TEST(CycloidGait, VelocityAndAccelerationMatchFiniteDifferencesInSwing) {
  for (const GaitParameters& p : AllGaits()) {
    const CycloidGait gait(p);
    const double w = FastestRate(p);
    const double A = std::max(p.x_end_m - p.x_start_m, p.height_m);
    for (double t : InteriorTimes(p, /*swing=*/true)) {
      const GaitSample g = gait.Evaluate(t);
      ASSERT_TRUE(g.swing) << t;
      ExpectDerivativesMatchCentralDifferences(gait, p, t, A, w);
    }
  }
}

TEST(CycloidGait, VelocityAndAccelerationMatchFiniteDifferencesInStance) {
  for (const GaitParameters& p : AllGaits()) {
    const CycloidGait gait(p);
    const double w = FastestRate(p);
    const double A = p.x_end_m - p.x_start_m;
    for (double t : InteriorTimes(p, /*swing=*/false)) {
      const GaitSample g = gait.Evaluate(t);
      ASSERT_FALSE(g.swing) << t;
      ExpectDerivativesMatchCentralDifferences(gait, p, t, A, w);
      // Stance: the foot on the ground at z_s.
      EXPECT_EQ(g.position_H.z(), p.z_stance_m);
      EXPECT_EQ(g.velocity_H.z(), 0.0);
      EXPECT_EQ(g.acceleration_H.z(), 0.0);
      if (p.stance == StanceMode::kHold) {
        EXPECT_EQ(g.position_H.x(), p.x_end_m);
        EXPECT_EQ(g.velocity_H.x(), 0.0);
      } else {
        // The return stroke moves backwards, between x_f and x_s.
        EXPECT_LE(g.velocity_H.x(), 0.0);
        EXPECT_LE(g.position_H.x(), p.x_end_m + kRoundOffTol);
        EXPECT_GE(g.position_H.x(), p.x_start_m - kRoundOffTol);
      }
    }
  }
}

TEST(CycloidGait, LateralPositionIsFixed) {
  for (const GaitParameters& p : AllGaits()) {
    const CycloidGait gait(p);
    for (int i = 0; i < 1000; ++i) {
      const GaitSample g = gait.Evaluate(3e-3 * i);
      EXPECT_EQ(g.position_H.y(), p.y_m);
      EXPECT_EQ(g.velocity_H.y(), 0.0);
      EXPECT_EQ(g.acceleration_H.y(), 0.0);
    }
  }
}

TEST(CycloidGait, TableOneKnownValues) {
  const CycloidGait gait(TableOne(StanceMode::kReturn));
  // Lift-off: x_s on the ground, at rest.
  GaitSample g = gait.Evaluate(0.0);
  EXPECT_TRUE(g.swing);
  EXPECT_NEAR(g.position_H.x(), -0.1, kRoundOffTol);
  EXPECT_NEAR(g.position_H.z(), -0.482, kRoundOffTol);
  EXPECT_NEAR(g.velocity_H.norm(), 0.0, kRoundOffTol);
  // Mid-swing (sigma = pi): x midway, z at the top z_s + h, x speed peaks at 2 dx / Ts.
  g = gait.Evaluate(0.125);
  EXPECT_NEAR(g.position_H.x(), 0.0, kRoundOffTol);
  EXPECT_NEAR(g.position_H.z(), -0.482 + 0.15, kRoundOffTol);
  EXPECT_NEAR(g.velocity_H.x(), 2.0 * 0.2 / 0.25, kRoundOffTol);
  EXPECT_NEAR(g.velocity_H.z(), 0.0, kRoundOffTol);
  // Mid-stance of the return stroke: x midway back at 2 dx / (T - Ts).
  g = gait.Evaluate(0.625);
  EXPECT_FALSE(g.swing);
  EXPECT_NEAR(g.position_H.x(), 0.0, kRoundOffTol);
  EXPECT_NEAR(g.velocity_H.x(), -2.0 * 0.2 / 0.75, kRoundOffTol);
  // Periodic.
  for (double t : {0.03, 0.2, 0.4, 0.9}) {
    const GaitSample a = gait.Evaluate(t), b = gait.Evaluate(t + 3.0);
    EXPECT_NEAR((a.position_H - b.position_H).norm(), 0.0, kRoundOffTol) << t;
    EXPECT_NEAR((a.velocity_H - b.velocity_H).norm(), 0.0, 1e-10) << t;
  }
}

TEST(CycloidGait, SwingFlagMarksFirstTsOfEachCycle) {
  for (const GaitParameters& p : AllGaits()) {
    const CycloidGait gait(p);
    for (int i = 0; i < 3000; ++i) {
      const double t = 1e-3 * i + 5e-4;  // never on a switch
      const double tc = std::fmod(t, p.period_s);
      EXPECT_EQ(gait.Evaluate(t).swing, tc < p.swing_s) << Describe(p) << " t = " << t;
    }
  }
}

// The gait's state just before and just after t (one-sided limits).
struct Sides {
  GaitSample before, after, at;
};
Sides AroundSwitch(const CycloidGait& gait, double t) {
  // 1e-9 s either side: far below any feature of the gait (rates <= 50 rad/s),
  // far above the round-off of t (~1e-16 s).
  constexpr double kSide_s = 1e-9;
  return {gait.Evaluate(t - kSide_s), gait.Evaluate(t + kSide_s), gait.Evaluate(t)};
}

// One-sided limits differ from the switch value by (rate of change) * 1e-9 s:
// speeds <= 2 m/s, accelerations <= 50 m/s^2, jerks <= 2e3 m/s^3 in these gaits.
constexpr double kPositionContinuityTol_m = 1e-8;
constexpr double kVelocityContinuityTol_m_per_s = 1e-7;
constexpr double kAccelerationContinuityTol_m_per_s2 = 1e-5;

TEST(CycloidGait, PositionAndVelocityContinuousAtEverySwitchInReturnMode) {
  for (const GaitParameters& p : {TableOne(StanceMode::kReturn), Variant(StanceMode::kReturn)}) {
    const CycloidGait gait(p);
    for (int cycle = 0; cycle < 3; ++cycle) {
      for (double t : {cycle * p.period_s + p.swing_s, (cycle + 1) * p.period_s}) {
        const Sides s = AroundSwitch(gait, t);
        EXPECT_NE(s.before.swing, s.after.swing) << "not a switch: " << t;
        EXPECT_LT((s.before.position_H - s.after.position_H).norm(), kPositionContinuityTol_m) << t;
        EXPECT_LT((s.at.position_H - s.after.position_H).norm(), kPositionContinuityTol_m) << t;
        EXPECT_LT((s.before.velocity_H - s.after.velocity_H).norm(), kVelocityContinuityTol_m_per_s)
            << t;
        // x's acceleration is continuous too (docs/theory.md section 3): both laws start and end at
        // rest.
        EXPECT_NEAR(s.before.acceleration_H.x(), s.after.acceleration_H.x(),
                    kAccelerationContinuityTol_m_per_s2)
            << t;
      }
    }
  }
}

TEST(CycloidGait, VerticalAccelerationJumpsByHalfHeightTimesRateSquared) {
  // docs/theory.md section 3: zdd = (h/2)(2 pi/Ts)^2 at lift-off and touch-down against 0 in
  // stance, in both modes; 47.4 m/s^2 for Table 1.
  for (const GaitParameters& p : AllGaits()) {
    const CycloidGait gait(p);
    const double jump = 0.5 * p.height_m * std::pow(2.0 * M_PI / p.swing_s, 2);
    for (int cycle = 0; cycle < 3; ++cycle) {
      const double touch_down = cycle * p.period_s + p.swing_s;
      const double lift_off = (cycle + 1) * p.period_s;
      Sides s = AroundSwitch(gait, touch_down);
      EXPECT_NEAR(s.before.acceleration_H.z(), jump, kAccelerationContinuityTol_m_per_s2);
      EXPECT_EQ(s.after.acceleration_H.z(), 0.0);
      s = AroundSwitch(gait, lift_off);
      EXPECT_EQ(s.before.acceleration_H.z(), 0.0);
      EXPECT_NEAR(s.after.acceleration_H.z(), jump, kAccelerationContinuityTol_m_per_s2);
      EXPECT_NEAR(s.at.acceleration_H.z(), jump, kAccelerationContinuityTol_m_per_s2);
    }
  }
  const double table_one_jump = 0.5 * 0.15 * std::pow(2.0 * M_PI / 0.25, 2);
  EXPECT_NEAR(table_one_jump, 47.4, 0.05);  // the value docs/theory.md section 3 quotes
  const Sides s = AroundSwitch(CycloidGait(TableOne(StanceMode::kReturn)), 0.25);
  EXPECT_NEAR(s.before.acceleration_H.z() - s.after.acceleration_H.z(), table_one_jump,
              kAccelerationContinuityTol_m_per_s2);
}

TEST(CycloidGait, HoldModeJumpsBackInXAtEachCycleStartOnly) {
  for (const GaitParameters& p : {TableOne(StanceMode::kHold), Variant(StanceMode::kHold)}) {
    const CycloidGait gait(p);
    for (int cycle = 1; cycle < 4; ++cycle) {
      // Cycle start: x from x_f back to x_s, by x_f - x_s; z and velocity continuous.
      Sides s = AroundSwitch(gait, cycle * p.period_s);
      EXPECT_NEAR(s.before.position_H.x(), p.x_end_m, kPositionContinuityTol_m);
      EXPECT_NEAR(s.after.position_H.x(), p.x_start_m, kPositionContinuityTol_m);
      EXPECT_NEAR(s.at.position_H.x(), p.x_start_m, kPositionContinuityTol_m);
      EXPECT_NEAR(s.before.position_H.z(), s.after.position_H.z(), kPositionContinuityTol_m);
      EXPECT_LT((s.before.velocity_H - s.after.velocity_H).norm(), kVelocityContinuityTol_m_per_s);
      EXPECT_NEAR(s.before.acceleration_H.x(), s.after.acceleration_H.x(),
                  kAccelerationContinuityTol_m_per_s2);
      // Touch-down: continuous in x and z, and in x's acceleration.
      s = AroundSwitch(gait, (cycle - 1) * p.period_s + p.swing_s);
      EXPECT_LT((s.before.position_H - s.after.position_H).norm(), kPositionContinuityTol_m);
      EXPECT_LT((s.before.velocity_H - s.after.velocity_H).norm(), kVelocityContinuityTol_m_per_s);
      EXPECT_NEAR(s.before.acceleration_H.x(), s.after.acceleration_H.x(),
                  kAccelerationContinuityTol_m_per_s2);
    }
  }
}

TEST(CycloidGait, EvaluateInPhaseOfItselfIsEvaluate) {
  for (const GaitParameters& p : AllGaits()) {
    const CycloidGait gait(p);
    for (int i = 0; i < 3000; ++i) {
      const double t = 1e-3 * i;
      const GaitSample a = gait.Evaluate(t), b = gait.EvaluateInPhaseOf(t, t);
      EXPECT_EQ(a.position_H, b.position_H) << t;
      EXPECT_EQ(a.velocity_H, b.velocity_H) << t;
      EXPECT_EQ(a.acceleration_H, b.acceleration_H) << t;
      EXPECT_EQ(a.swing, b.swing) << t;
    }
  }
}

TEST(CycloidGait, EvaluateInPhaseOfGivesLeftLimitAtTheSwitchEndingAStep) {
  // A step [t0, t1] ending on a switch evaluates t1 in the phase of its
  // midpoint: the phase's own law, i.e. the one-sided limit from the left,
  // including the z acceleration before the jump and, in hold mode, x_f
  // (not x_s) at the cycle's end.
  constexpr double kStep_s = 1e-4;
  for (const GaitParameters& p : AllGaits()) {
    const CycloidGait gait(p);
    for (int cycle = 0; cycle < 3; ++cycle) {
      for (double t1 : {cycle * p.period_s + p.swing_s, (cycle + 1) * p.period_s}) {
        const GaitSample ext = gait.EvaluateInPhaseOf(t1, t1 - 0.5 * kStep_s);
        const GaitSample left = AroundSwitch(gait, t1).before;
        EXPECT_EQ(ext.swing, left.swing) << Describe(p) << " t1 = " << t1;
        EXPECT_LT((ext.position_H - left.position_H).norm(), kPositionContinuityTol_m) << t1;
        EXPECT_LT((ext.velocity_H - left.velocity_H).norm(), kVelocityContinuityTol_m_per_s) << t1;
        EXPECT_LT((ext.acceleration_H - left.acceleration_H).norm(),
                  kAccelerationContinuityTol_m_per_s2)
            << Describe(p) << " t1 = " << t1;
      }
    }
    // Hold mode at the end of a cycle: x is still x_f (Evaluate gives x_s there).
    if (p.stance == StanceMode::kHold) {
      const double t1 = 2.0 * p.period_s;
      EXPECT_NEAR(gait.EvaluateInPhaseOf(t1, t1 - 0.5 * kStep_s).position_H.x(), p.x_end_m,
                  kRoundOffTol);
      EXPECT_NEAR(gait.Evaluate(t1).position_H.x(), p.x_start_m, kRoundOffTol);
    }
  }
}

TEST(CycloidGait, EvaluateInPhaseOfIsTheSmoothExtensionOfThePhaseLaw) {
  // Past the switch the extension keeps obeying its own law: its velocity and
  // acceleration are still the derivatives of its position.
  for (const GaitParameters& p : AllGaits()) {
    const CycloidGait gait(p);
    const double w = FastestRate(p);
    const double A = std::max(p.x_end_m - p.x_start_m, p.height_m);
    for (double sw : {p.swing_s, p.period_s}) {
      const double t_phase = sw - 0.01;  // inside the phase that ends at sw
      for (double t : {sw - 2e-3, sw, sw + 2e-3}) {
        auto pos = [&](double s) { return gait.EvaluateInPhaseOf(s, t_phase).position_H; };
        auto vel = [&](double s) { return gait.EvaluateInPhaseOf(s, t_phase).velocity_H; };
        const GaitSample g = gait.EvaluateInPhaseOf(t, t_phase);
        EXPECT_LT((g.velocity_H - CentralDifference(pos, t)).norm(), kFdRelTol * A * w)
            << Describe(p) << " t = " << t;
        EXPECT_LT((g.acceleration_H - CentralDifference(vel, t)).norm(), kFdRelTol * A * w * w)
            << Describe(p) << " t = " << t;
      }
    }
  }
}

TEST(CycloidGait, InSwingAgreesWithEvaluateIncludingAtSwitches) {
  for (const GaitParameters& p : AllGaits()) {
    const CycloidGait gait(p);
    std::vector<double> times;
    for (int i = 0; i < 3000; ++i) times.push_back(1e-3 * i + 2e-4);
    // The switches as a simulator computes them, and one ulp either side.
    for (int k = 0; k < 50; ++k) {
      for (double s : {k * p.period_s, k * p.period_s + p.swing_s}) {
        times.push_back(s);
        times.push_back(std::nextafter(s, 0.0));
        times.push_back(std::nextafter(s, 1e9));
      }
    }
    for (double t : times) {
      EXPECT_EQ(gait.InSwing(t), gait.Evaluate(t).swing)
          << Describe(p) << " t = " << std::to_string(t) << " (" << t / p.period_s << " T)";
    }
  }
}

// ---------------------------------------------------------------------------
// Phase switches.

// Reference: every lift-off k T and touch-down k T + Ts, in order.
std::vector<double> SwitchTimes(const GaitParameters& p, int cycles) {
  std::vector<double> s;
  for (int k = 0; k <= cycles; ++k) {
    s.push_back(k * p.period_s);
    s.push_back(k * p.period_s + p.swing_s);
  }
  return s;
}

double ReferenceNextSwitch(const GaitParameters& p, double t) {
  for (double s : SwitchTimes(p, 1000)) {
    if (s > t) return s;
  }
  ADD_FAILURE() << "t beyond the reference table";
  return 0.0;
}

TEST(CycloidGait, NextPhaseSwitchIsFirstSwitchStrictlyAfterT) {
  for (const GaitParameters& p : AllGaits()) {
    const CycloidGait gait(p);
    // Times off the switches (by at least 1e-6 s): the exact answer.
    for (int i = 0; i < 4000; ++i) {
      const double t = 1e-3 * i + 3.7e-6;
      EXPECT_NEAR(gait.NextPhaseSwitch(t), ReferenceNextSwitch(p, t), kRoundOffTol)
          << Describe(p) << " t = " << t;
    }
    // Just before a switch: that switch.
    for (double s : SwitchTimes(p, 5)) {
      if (s == 0.0) continue;
      EXPECT_NEAR(gait.NextPhaseSwitch(s - 1e-6), s, kRoundOffTol) << Describe(p) << " s = " << s;
    }
  }
}

TEST(CycloidGait, NextPhaseSwitchFromASwitchIsTheFollowingOne) {
  for (const GaitParameters& p : AllGaits()) {
    const CycloidGait gait(p);
    const std::vector<double> s = SwitchTimes(p, 20);
    for (size_t i = 0; i + 1 < s.size(); ++i) {
      EXPECT_NEAR(gait.NextPhaseSwitch(s[i]), s[i + 1], kRoundOffTol)
          << Describe(p) << " from " << s[i];
      EXPECT_GT(gait.NextPhaseSwitch(s[i]), s[i]);
    }
  }
}

TEST(CycloidGait, NextPhaseSwitchFromAccumulatedTimeStepsSkipsTheSwitchItSitsOn) {
  // A simulator that advances t += 1e-4 s lands on lift-off and touch-down
  // only up to the accumulated round-off (~1e-11 s after 10 s). From such a
  // t the next switch must be the following one, not the one t sits on a
  // rounding error before (which would schedule a 1e-11 s step).
  constexpr double kDt_s = 1e-4;
  constexpr int kSteps = 100000;  // 10 s
  // Accumulated round-off of t after kSteps additions: measured 1e-11 s.
  constexpr double kAccumulatedTol_s = 1e-10;
  const GaitParameters p = TableOne(StanceMode::kReturn);
  const CycloidGait gait(p);
  // T and Ts are whole numbers of steps (10000 and 2500): every switch is some k dt.
  const long steps_per_cycle = std::lround(p.period_s / kDt_s);
  const long steps_per_swing = std::lround(p.swing_s / kDt_s);
  double t = 0.0;
  int failures = 0, switches_landed = 0;
  for (int k = 1; k <= kSteps && failures < 5; ++k) {
    t += kDt_s;
    const double next = gait.NextPhaseSwitch(t);
    ASSERT_GT(next, t) << "k = " << k;
    // The exact time k dt and the first switch after it that is not k dt itself.
    const double exact = k * kDt_s;
    const double expected = ReferenceNextSwitch(p, exact + 0.5 * kDt_s);
    const bool on_switch = k % steps_per_cycle == 0 || k % steps_per_cycle == steps_per_swing;
    if (on_switch) ++switches_landed;
    if (std::abs(next - expected) > kAccumulatedTol_s) {
      ++failures;
      ADD_FAILURE() << "t = " << t << " (k dt = " << exact << ", off by " << t - exact
                    << " s): NextPhaseSwitch = " << next << ", expected " << expected
                    << (on_switch ? " (t sits on a switch)" : "");
    }
  }
  EXPECT_EQ(switches_landed, 2 * 10);  // every lift-off and touch-down of 10 cycles visited
}

TEST(CycloidGait, NextPhaseSwitchFromMultipliedTimeSteps) {
  // t = k dt computed by multiplication is within an ulp of k dt.
  const GaitParameters p = Variant(StanceMode::kReturn);
  const CycloidGait gait(p);
  constexpr double kDt_s = 1e-4;
  for (int k = 0; k < 40000; ++k) {
    const double t = k * kDt_s;
    const double next = gait.NextPhaseSwitch(t);
    EXPECT_GT(next, t);
    EXPECT_NEAR(next, ReferenceNextSwitch(p, t + 0.5 * kDt_s), kRoundOffTol) << "k = " << k;
  }
}

// ---------------------------------------------------------------------------
// Validity.

void ExpectInvalid(const GaitParameters& p, const std::string& field, const std::string& what) {
  std::string error;
  EXPECT_FALSE(p.IsValid(&error)) << what;
  EXPECT_NE(error.find(field), std::string::npos)
      << what << ": \"" << error << "\" lacks " << field;
  EXPECT_FALSE(p.IsValid(nullptr)) << what;
}

TEST(GaitParameters, DefaultsAndVariantAreValid) {
  std::string error;
  for (const GaitParameters& p : AllGaits()) EXPECT_TRUE(p.IsValid(&error)) << error;
  GaitParameters flat;  // h = 0: a flat swing is allowed
  flat.height_m = 0.0;
  EXPECT_TRUE(flat.IsValid(nullptr));
}

TEST(GaitParameters, RejectsBadPeriodAndSwingNamingTheField) {
  GaitParameters p;
  p.period_s = 0.0;
  ExpectInvalid(p, "period_s", "T = 0");
  p.period_s = -1.0;
  ExpectInvalid(p, "period_s", "T < 0");
  p = GaitParameters();
  p.swing_s = 0.0;
  ExpectInvalid(p, "swing_s", "Ts = 0");
  p.swing_s = 1.0;  // = T: no stance
  ExpectInvalid(p, "swing_s", "Ts = T");
  p.swing_s = 1.5;
  ExpectInvalid(p, "swing_s", "Ts > T");
  p = GaitParameters();
  p.height_m = -0.01;
  ExpectInvalid(p, "height_m", "h < 0");
}

TEST(GaitParameters, RejectsNonFiniteValueNamingTheField) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity()};
  // Each field, set alone to a value that is not finite.
  const std::pair<double GaitParameters::*, const char*> fields[] = {
      {&GaitParameters::period_s, "period_s"},
      {&GaitParameters::swing_s, "swing_s"},
      {&GaitParameters::x_start_m, "x_start_m"},
      {&GaitParameters::x_end_m, "x_end_m"},
      {&GaitParameters::z_stance_m, "z_stance_m"},
      {&GaitParameters::height_m, "height_m"},
      {&GaitParameters::y_m, "y_m"},
  };
  for (double v : bad) {
    for (const auto& [member, field] : fields) {
      GaitParameters p;
      p.*member = v;
      ExpectInvalid(p, field, std::string(field) + " non-finite");
    }
  }
}

// A period in ms written as s (800 for 0.8) sampled the gait 10^5 times more
// than meant (issue 9): beyond limits::kMaxGaitPeriod_s it is refused.
TEST(GaitParameters, RejectsAPeriodBeyondTheLimit) {
  GaitParameters p;
  p.period_s = 800.0;
  ExpectInvalid(p, "period_s", "T = 800 s");
  std::string why;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("limit"), std::string::npos) << why;
  p.period_s = limits::kMaxGaitPeriod_s;
  EXPECT_TRUE(p.IsValid(&why)) << why;
  // The message names the field as in a gait file, without a "gait: " of
  // its own (callers add where the gait came from: no "gait: gait: ").
  p = GaitParameters();
  p.swing_s = 2.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_EQ(why.rfind("swing_s = 2", 0), 0u) << why;
}

}  // namespace
}  // namespace vic
