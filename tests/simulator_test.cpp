// Closed-loop simulator (sim/): the loop must reproduce the target impedance
// of docs/theory.md section 5, the observer must converge at the rate L predicts (docs/theory.md
// section 6), and every step boundary, limit and failure path must behave as documented.

// Eigen's own heap use does not go through operator new: with these, any
// Eigen allocation made while set_is_malloc_allowed(false) throws (the hot
// path is instantiated in this file, so the check covers it).
#include <stdexcept>
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)                                              \
  do {                                                               \
    if (!(x)) throw std::logic_error("Eigen assertion failed: " #x); \
  } while (false)

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <vector>

#include "vic/limits.h"
#include "vic/sim/closed_loop.h"
#include "vic/sim/simulator.h"

// Counts heap allocations, to check that the hot path makes none.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace vic::sim {
namespace {

const Matrix3d kI = Matrix3d::Identity();

// Gains that respect Assumption 3 on the paper leg (H inside lambda(M_e)),
// so that discrete-rate control and contact stay stable.
ImpedanceSchedule FirmSchedule() {
  return ConstantSchedule(0.3 * kI, 30.0 * kI, 600.0 * kI, 5.0, 2 * M_PI);
}

// H edd + D ed + K e = f, the target impedance of docs/theory.md section 5 ([22]), as an ODE
// in (e, ed): the reference the closed loop must reproduce.
Vector3d ImpedanceAcceleration(const ImpedanceSchedule& s, double t, const Vector3d& e,
                               const Vector3d& ed, const Vector3d& f) {
  const double w = s.omega_rad_per_s;
  return s.H.Evaluate(w, t).ldlt().solve(f - s.D.Evaluate(w, t) * ed - s.K.Evaluate(w, t) * e);
}

// rate_Hz's one meaning: 0 is continuous control (no period), a rate its
// period 1 / rate.
TEST(Simulator, AControllerRateOfZeroIsContinuousAndAnyOtherAPeriod) {
  sim::ControllerOptions c;
  EXPECT_TRUE(c.continuous());
  EXPECT_EQ(c.period_s(), 0.0);
  c.rate_Hz = 500.0;
  EXPECT_FALSE(c.continuous());
  EXPECT_DOUBLE_EQ(c.period_s(), 2e-3);
}

TEST(Simulator, ExactModelExactForceZeroErrorStaysAtRoundOff) {
  // With an exact model, f_hat = f and e(0) = 0 the target impedance keeps
  // e = 0 in free motion, whatever the gains (docs/theory.md section 10).
  Scenario s = PaperScenario(false);
  s.controller.force_feedback = ForceFeedback::kExact;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.ok) << r.failure;
  // Round-off of joint-space integration over 1e4 steps: ~1e-12 m.
  constexpr double kRoundOff_m = 1e-11;
  EXPECT_LT(r.metrics.max_error_m, kRoundOff_m);
}

TEST(Simulator, InitialErrorFollowsTargetImpedance) {
  for (bool firm : {false, true}) {
    Scenario s = PaperScenario(true);
    if (firm) s.schedule = FirmSchedule();
    s.controller.force_feedback = ForceFeedback::kExact;
    s.integration.initial_position_error_m = Vector3d(0.004, -0.002, 0.003);
    s.integration.initial_velocity_error_m_per_s = Vector3d(-0.02, 0.01, 0.0);
    s.integration.duration_s = 0.6;  // crosses the touch-down at 0.25 s
    const SimulationResult r = Simulate(s);
    ASSERT_TRUE(r.ok) << r.failure;
    const CycloidGait gait(s.gait);
    Vector3d e = s.integration.initial_position_error_m;
    Vector3d ed = s.integration.initial_velocity_error_m_per_s;
    double worst = 0.0, scale = e.norm();
    for (size_t k = 0; k + 1 < r.samples.size(); ++k) {
      worst = std::max(worst, (r.samples[k].error_m - e).norm());
      scale = std::max(scale, e.norm());
      // RK4 on the simulator's own step grid; the force of the step's phase.
      const double t = r.samples[k].t_s, h = r.samples[k + 1].t_s - t;
      const Vector3d f =
          gait.InSwing(t + 0.5 * h) ? Vector3d::Zero().eval() : s.environment.stance_force_N;
      auto acc = [&](double tt, const Vector3d& ee, const Vector3d& eed) {
        return ImpedanceAcceleration(s.schedule, tt, ee, eed, f);
      };
      const Vector3d v1 = ed, a1 = acc(t, e, v1);
      const Vector3d v2 = ed + h / 2 * a1, a2 = acc(t + h / 2, e + h / 2 * v1, v2);
      const Vector3d v3 = ed + h / 2 * a2, a3 = acc(t + h / 2, e + h / 2 * v2, v3);
      const Vector3d v4 = ed + h * a3, a4 = acc(t + h, e + h * v3, v4);
      e += h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
      ed += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    }
    // Two 4th-order integrations of the same ODE in different coordinates
    // (joint space vs. e directly) on the same grid: they agree to the RK4
    // truncation, well under a micrometre for errors of millimetres.
    constexpr double kRelTol = 1e-6;
    EXPECT_LT(worst, kRelTol * scale) << "firm = " << firm;
  }
}

TEST(Simulator, ObserverConvergesAtTheRateLPredicts) {
  // A foot held still (zero-length stride, no swing height), a 3 N force
  // switched on at touch-down: the estimate error f - f_hat decays as
  // exp(-L t) (docs/theory.md section 6), with L = X^-1 M_e^-1 at the held pose.
  Scenario s = PaperScenario(true);
  s.schedule = FirmSchedule();
  s.gait.x_start_m = s.gait.x_end_m = 0.0;
  s.gait.height_m = 0.0;
  s.environment.stance_force_N = Vector3d(1.0, -0.5, 3.0);
  s.integration.duration_s = 0.27;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.ok) << r.failure;
  size_t k0 = 0;
  while (r.samples[k0].t_s < s.gait.swing_s - 1e-12) ++k0;
  const Sample& s0 = r.samples[k0];
  OperationalSpaceTerms os;
  ASSERT_TRUE(OperationalSpace(s.plant, s0.theta_rad, s0.thetad_rad_per_s, &os, nullptr));
  const Matrix3d L = s.controller.observer_gain_X.inverse() * os.Me.inverse();
  Eigen::SelfAdjointEigenSolver<Matrix3d> eig(0.5 * (L + L.transpose()));
  const Vector3d eps0 = s.environment.stance_force_N - s0.force_hat_N;
  double worst = 0.0;
  for (size_t k = k0; k < r.samples.size(); ++k) {
    const double tau = r.samples[k].t_s - s0.t_s;
    if (tau > 0.015) break;
    const Vector3d decay = (-eig.eigenvalues() * tau).array().exp();
    const Vector3d predicted =
        eig.eigenvectors() * decay.asDiagonal() * eig.eigenvectors().transpose() * eps0;
    const Vector3d actual = s.environment.stance_force_N - r.samples[k].force_hat_N;
    worst = std::max(worst, (actual - predicted).norm());
  }
  // The foot yields a little to the unestimated force, which changes L by
  // a fraction of a percent over the window: 1% of the initial error.
  constexpr double kRelTol = 1e-2;
  EXPECT_LT(worst, kRelTol * eps0.norm());
  // And the rates are the documented ones (docs/theory.md section 6: near 150-800 1/s).
  EXPECT_GT(eig.eigenvalues().minCoeff(), 100.0);
  EXPECT_LT(eig.eigenvalues().maxCoeff(), 1000.0);
}

TEST(Simulator, StepAllocatesNothing) {
  for (bool share : {false, true}) {
    for (double rate : {0.0, 500.0}) {
      Scenario s = PaperScenario(true);
      s.schedule = FirmSchedule();
      s.controller.share_plant_model = share;
      s.controller.rate_Hz = rate;
      s.controller.torque_limits = true;
      ClosedLoop<double> loop(s, s.schedule);
      State<double> x = InitialState<double>(s), k1, next;
      x.z.setZero();
      StageOutputs<double> out;
      StageInputs<double> end;
      const long before = g_allocations.load();
      Eigen::internal::set_is_malloc_allowed(false);
      for (int k = 0; k < 100; ++k) {
        const double t = 0.2 + k * 1e-4;
        if (rate > 0.0) loop.ControlUpdate(t, 1.0 / rate, x, Vector3d::Zero(), &x.z, k == 0);
        loop.Derivative(t, t + 0.5e-4, x, &k1, &out);
        loop.Step(t, 1e-4, x, k1, &next, &end);
        x = next;
      }
      Eigen::internal::set_is_malloc_allowed(true);
      EXPECT_EQ(g_allocations.load() - before, 0) << "share " << share << " rate " << rate;
    }
  }
}

TEST(Simulator, StepsLandOnEveryPhaseSwitch) {
  Scenario s = PaperScenario(false);
  s.integration.dt_s = 3e-4;  // 0.25 s is not a multiple of it
  s.integration.duration_s = 1.2;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.ok);
  for (double switch_t : {0.25, 1.0}) {
    bool found = false;
    for (const Sample& x : r.samples) found = found || std::abs(x.t_s - switch_t) < 1e-12;
    EXPECT_TRUE(found) << "no step boundary at t = " << switch_t;
  }
  EXPECT_NEAR(r.samples.back().t_s, 1.2, 1e-12);
}

TEST(Simulator, ZeroOrderHoldHoldsTorqueBetweenTicks) {
  Scenario s = PaperScenario(true);
  s.schedule = FirmSchedule();
  s.controller.rate_Hz = 500.0;
  s.integration.duration_s = 0.1;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.ok) << r.failure;
  const double period = 1.0 / 500.0;
  for (size_t k = 1; k < r.samples.size(); ++k) {
    const long tick_prev = static_cast<long>(std::floor(r.samples[k - 1].t_s / period + 1e-9));
    const long tick = static_cast<long>(std::floor(r.samples[k].t_s / period + 1e-9));
    if (tick == tick_prev) {
      EXPECT_EQ(r.samples[k].tau_Nm, r.samples[k - 1].tau_Nm) << "t = " << r.samples[k].t_s;
    }
  }
}

TEST(Simulator, FasterControlTracksBetterUnderMassError) {
  Scenario s = PaperScenario(true);
  s.schedule = FirmSchedule();
  s.controller_model = ScaleMasses(s.plant, {1.2, 0.8, 1.1});
  s.integration.initial_position_error_m = Vector3d(0.005, 0.0, -0.005);
  double previous = 0.0;
  for (double rate : {250.0, 1000.0, 0.0}) {
    s.controller.rate_Hz = rate;
    std::string failure;
    const Metrics m = SimulateMetrics(s, &failure);
    ASSERT_TRUE(failure.empty()) << failure;
    const double force_error = m.rms_force_error_N;
    if (previous > 0.0) {
      EXPECT_LT(force_error, previous) << "rate " << rate;
    }
    previous = force_error;
  }
}

TEST(Simulator, TorqueLimitsAreNeverExceeded) {
  Scenario s = PaperScenario(true);
  s.schedule = FirmSchedule();
  s.plant.torque_limit_Nm = {3.0, 4.0, 2.5};
  s.controller_model = s.plant;
  s.controller.torque_limits = true;
  s.integration.initial_position_error_m = Vector3d(0.02, 0.01, -0.02);
  const SimulationResult r = Simulate(s);
  bool saturated = false;
  for (const Sample& x : r.samples) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(x.tau_Nm[i]), s.plant.torque_limit_Nm[i]);
      saturated = saturated || std::abs(x.tau_Nm[i]) == s.plant.torque_limit_Nm[i];
    }
  }
  EXPECT_TRUE(saturated) << "the test must drive the limits";
}

TEST(Simulator, GroundContactStartsOnTheSurface) {
  Scenario s = PaperScenario(false);
  s.schedule = FirmSchedule();
  s.environment.kind = EnvironmentKind::kGround;
  s.environment.ground = {{3000.0, -0.478}, {9000.0, -0.474}};
  s.integration.duration_s = 2.0;
  s.integration.dt_s = 5e-4;  // coarse, so that crossings fall inside steps
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.ok) << r.failure;
  int touchdowns = 0;
  for (size_t k = 1; k < r.samples.size(); ++k) {
    const bool before = r.samples[k - 1].force_N.z() > 0.0, now = r.samples[k].force_N.z() > 0.0;
    if (!before && now) {
      ++touchdowns;
      const double ground = (r.samples[k].t_s < 1.0 ? -0.478 : -0.474);
      // The step before ended on the crossing, so the first sample in contact
      // has the foot at the surface (to the accuracy of the cubic crossing
      // estimate, far below the 0.5 mm a 5e-4 s step travels).
      constexpr double kCrossingTol_m = 1e-6;
      EXPECT_NEAR(r.samples[k].foot_m.z(), ground, kCrossingTol_m) << "t = " << r.samples[k].t_s;
    }
  }
  EXPECT_GE(touchdowns, 2);
  // Per-cycle stiffness: the second cycle's harder, higher ground pushes harder.
  EXPECT_GT(r.metrics.peak_contact_force_N, 0.0);
}

TEST(Simulator, DivergenceStopsWithWhenAndWhy) {
  Scenario s = PaperScenario(false);
  s.schedule =
      ConstantSchedule(0.3 * kI, -20.0 * kI, 600.0 * kI, 1.0, 2 * M_PI);  // negative damping
  s.integration.initial_position_error_m = Vector3d(0.01, 0.0, 0.0);
  const SimulationResult r = Simulate(s);
  EXPECT_FALSE(r.ok);
  EXPECT_GT(r.failure_time_s, 0.0);
  EXPECT_LT(r.failure_time_s, s.integration.duration_s);
  EXPECT_NE(r.failure.find("t = "), std::string::npos) << r.failure;
  EXPECT_FALSE(r.samples.empty());
  EXPECT_LE(r.samples.back().t_s, r.failure_time_s);
}

TEST(Simulator, UnreachableGaitIsRejectedBeforeRunning) {
  Scenario s = PaperScenario(false);
  s.gait.z_stance_m = -0.9;  // below l2 + l3 = 0.732 m
  try {
    Simulate(s);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unreachable"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t = "), std::string::npos) << e.what();
  }
}

TEST(Simulator, InvalidScenarioNamesTheField) {
  Scenario s = PaperScenario(false);
  s.integration.dt_s = -1.0;
  EXPECT_THROW(Simulate(s), std::invalid_argument);
  std::string why;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("integration.dt_s"), std::string::npos) << why;
  s = PaperScenario(false);
  s.controller.rate_Hz = 20000.0;  // faster than the integration step
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("controller.rate_Hz"), std::string::npos) << why;
}

// The hip on its slider (environment.body_mass_kg): a paper-leg scenario on
// ground `height_m` (frame H) carrying `body_kg`.
Scenario SliderScenario(double height_m, double body_kg) {
  Scenario s = PaperScenario(false);
  s.schedule = FirmSchedule();
  s.environment.kind = EnvironmentKind::kGround;
  s.environment.ground = {{20000.0, height_m}};
  s.environment.body_mass_kg = body_kg;
  s.integration.duration_s = 2.0;
  return s;
}

// Off the ground the slider and the leg form a free system under gravity:
// in stance its vertical momentum P = m zbd + b^T thetad (m = m_s + m_leg,
// b = G / g) falls at exactly m g, whatever the joint torques do (they are
// internal). A wrong p_z, b or Schur step breaks this at 1e-3 or worse.
TEST(Simulator, OffTheGroundTheSlidersMomentumFallsAtMg) {
  const Scenario s = SliderScenario(-10.0, 2.0);  // the ground far below
  const double m = 2.0 + 0.1 + 0.3 + 0.4;
  struct Point {
    double t, P;
  };
  std::vector<Point> stance;
  auto sink = [&](double t, const State<double>& x, const StageOutputs<double>& o, double) {
    if (o.desired.swing) return;
    stance.push_back({t, m * x.zbd + o.plant.terms.gravity.dot(x.thetad) / kGravity_m_per_s2});
  };
  const RunFailure f = RunClosedLoop<double>(s, s.schedule, sink);
  ASSERT_FALSE(f.failed) << f.message;
  ASSERT_GT(stance.size(), 1000u);
  const Point& a = stance.front();
  double worst = 0.0;
  for (const Point& p : stance) {
    if (p.t > 1.0) break;  // the first stance: 0.25 to 1 s
    worst = std::max(worst, std::abs(p.P - (a.P - m * kGravity_m_per_s2 * (p.t - a.t))));
  }
  // RK4's truncation at dt = 1e-4 s over 0.75 s of a 15 m/s fall: ~1e-9 N s.
  EXPECT_LT(worst, 1e-7 * m * kGravity_m_per_s2 * 0.75) << "worst deviation " << worst << " N s";
}

// On the ground the slider carries the body. Over a stance the contact
// impulse is the weight's plus the momentum's change, int (f_z - m g) dt =
// P(end) - P(start) (with P as above: the ground's force enters the slider
// with the right sign and size); late in stance the hip has sunk (zb < 0);
// the body stays put from lift-off to mid-swing and is back at its nominal
// height after it.
TEST(Simulator, OnTheGroundTheSliderCarriesTheBody) {
  const Scenario s = SliderScenario(-0.482, 2.0);
  const double m = 2.0 + 0.8, mg = m * kGravity_m_per_s2;
  double impulse = 0.0, last_t = 0.0, last_f = 0.0, P_start = 0.0, P_end = 0.0;
  bool in_stance = false;
  auto sink = [&](double t, const State<double>& x, const StageOutputs<double>& o, double) {
    // The second stance, 1.25 s to the last step before lift-off at 2 s
    // (where the lock takes the body's momentum), by the trapezoidal rule.
    if (t < 1.25 - 1e-9 || t > 2.0 - 1e-9) return;
    const double P = m * x.zbd + o.plant.terms.gravity.dot(x.thetad) / kGravity_m_per_s2;
    const double f = o.force[2] - mg;
    if (!in_stance) {
      in_stance = true;
      P_start = P;
    } else {
      impulse += 0.5 * (f + last_f) * (t - last_t);
    }
    last_t = t;
    last_f = f;
    P_end = P;
  };
  const RunFailure failure = RunClosedLoop<double>(s, s.schedule, sink);
  ASSERT_FALSE(failure.failed) << failure.message;
  ASSERT_NEAR(last_t, 2.0, 2e-4);
  // The trapezoid's error over 0.75 s at dt = 1e-4 s: ~1e-7 N s of ~20 N s.
  EXPECT_NEAR(impulse, P_end - P_start, 1e-5 * mg * 0.75);
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.ok) << r.failure;
  double zb_at_liftoff = 1.0;
  for (const Sample& x : r.samples) {
    const double in_cycle = std::fmod(x.t_s, 1.0);
    // The body's share sinks the hip by about m g / K_z = 46 mm.
    if (x.t_s > 1.0 && in_cycle > 0.9) {
      EXPECT_LT(x.body_z_m, -0.02) << "t = " << x.t_s;
    }
    if (x.t_s > 0.5 && in_cycle < 1e-9) zb_at_liftoff = x.body_z_m;
    if (x.t_s > 0.5 && in_cycle > 1e-6 && in_cycle < 0.125 - 1e-6) {
      EXPECT_EQ(x.body_z_m, zb_at_liftoff) << "locked from lift-off, t = " << x.t_s;
    }
    if (in_cycle > 0.125 + 1e-6 && in_cycle < 0.25 - 1e-6) {
      EXPECT_EQ(x.body_z_m, 0.0) << "nominal from mid-swing, t = " << x.t_s;
    }
  }
  EXPECT_LT(zb_at_liftoff, -0.02);
}

TEST(Simulator, ABodyNeedsGroundAndAMassOfZeroOrMore) {
  Scenario s = SliderScenario(-0.482, -1.0);
  std::string why;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("environment.body_mass_kg"), std::string::npos) << why;
  s = PaperScenario(true);
  s.environment.body_mass_kg = 2.0;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("kind ground"), std::string::npos) << why;
}

TEST(Simulator, SeededNoiseIsReproducible) {
  Scenario s = PaperScenario(true);
  s.schedule = FirmSchedule();
  s.controller.rate_Hz = 1000.0;
  s.controller.angle_noise_rad = 1e-4;
  s.controller.rate_noise_rad_per_s = 1e-2;
  s.integration.duration_s = 0.3;
  const SimulationResult a = Simulate(s), b = Simulate(s);
  s.controller.noise_seed = 2;
  const SimulationResult c = Simulate(s);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t k = 0; k < a.samples.size(); ++k) ASSERT_EQ(a.samples[k].tau_Nm, b.samples[k].tau_Nm);
  EXPECT_NE(a.metrics.rms_error_m, c.metrics.rms_error_m);
}

TEST(Simulator, JetRunMatchesDoubleRunAndCarriesDerivatives) {
  // The loop is templated so the designer can differentiate a run with
  // respect to the schedule; the value part must equal the double run.
  using Jet = ceres::Jet<double, 1>;
  Scenario s = PaperScenario(true);
  s.schedule = FirmSchedule();
  s.integration.duration_s = 0.3;
  s.integration.initial_position_error_m = Vector3d(0.003, 0.0, -0.002);
  ImpedanceScheduleT<Jet> sj = s.schedule.cast<Jet>();
  sj.K.constant(2, 2).v[0] = 1.0;  // d/dK_zz
  double sum_sq = 0.0;
  Jet sum_sq_jet(0.0);
  RunClosedLoop<double>(s, s.schedule,
                        [&](double, const State<double>&, const StageOutputs<double>& o, double h) {
                          sum_sq += (o.plant.terms.foot_H - o.desired.position_H).squaredNorm() * h;
                        });
  RunClosedLoop<Jet>(s, sj, [&](double, const State<Jet>&, const StageOutputs<Jet>& o, double h) {
    sum_sq_jet += (o.plant.terms.foot_H - o.desired.position_H.cast<Jet>()).squaredNorm() * h;
  });
  EXPECT_NEAR(sum_sq_jet.a, sum_sq, 1e-12 * sum_sq);
  // Against a central difference in K_zz.
  const double step = 1e-3;
  auto cost = [&](double dk) {
    Scenario p = s;
    p.schedule.K.constant(2, 2) += dk;
    double c = 0.0;
    RunClosedLoop<double>(
        p, p.schedule, [&](double, const State<double>&, const StageOutputs<double>& o, double h) {
          c += (o.plant.terms.foot_H - o.desired.position_H).squaredNorm() * h;
        });
    return c;
  };
  const double fd = (cost(step) - cost(-step)) / (2 * step);
  EXPECT_NEAR(sum_sq_jet.v[0], fd, 1e-4 * std::abs(fd));
}

// Bounded work (issue 9): duration_s = 1e9 allocated 3.5 GB in 15 s before
// failing; beyond the step or record limits a scenario is refused before
// the first step, naming the limit.
TEST(Simulator, WorkBeyondTheLimitsIsRefusedBeforeTheFirstStep) {
  Scenario s = PaperScenario(false);
  s.integration.duration_s = 1e9;
  std::string why;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("integration: duration_s = 1e+09"), std::string::npos) << why;
  EXPECT_NE(why.find("limit"), std::string::npos) << why;
  EXPECT_THROW(Simulate(s), std::invalid_argument);
  // Within the step limit but recording every step beyond the record limit.
  s = PaperScenario(false);
  s.integration.dt_s = 1e-4;
  s.integration.duration_s = 1e-4 * (static_cast<double>(limits::kMaxRecordedSamples) + 10.0);
  EXPECT_TRUE(s.IsValid(&why)) << why;
  try {
    Simulate(s);
    ADD_FAILURE() << "recording beyond the limit was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("record_interval_s"), std::string::npos) << e.what();
  }
  s.integration.record_interval_s = 0.01;              // the same run recorded sparsely
  EXPECT_EQ(RecordedSamples(s.integration), 10001.0);  // 100.001 s every 10 ms, and t = 0
}

TEST(Simulator, ProgressIsReportedWithTheSimulatedTime) {
  Scenario s = PaperScenario(false);
  s.integration.duration_s = 0.1;
  std::vector<double> times;
  const SimulationResult r = Simulate(s, [&](double t) { times.push_back(t); });
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_FALSE(times.empty());
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
  EXPECT_LE(times.back(), 0.1);
}

}  // namespace
}  // namespace vic::sim
