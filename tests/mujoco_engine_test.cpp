// The MuJoCo engine (docs/mujoco.md): the same controller on MuJoCo's plant.
// Where the physics is the same (free swing, the stance force: no contact)
// the two engines agree step for step; MuJoCo's Euler integrator converges
// to the same run at first order; on the ground MuJoCo's contact force is
// the scenario's spring-damper by the solref rule.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>

#include "vic/gait.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/scenario_yaml.h"
#include "vic/leg_dynamics.h"
#include "vic/mujoco/engine.h"
#include "vic/mujoco/mujoco_leg.h"
#include "vic/schedule.h"
#include "vic/sim/simulator.h"

namespace vic {
namespace {

// A schedule that varies over the gait cycle: the default problem's start
// gains (H 0.2 kg, D 24 N s/m, K 800 N/m, alpha 5 1/s) with K +-50 % and
// D +-25 % in one harmonic.
ImpedanceSchedule VaryingSchedule(double period_s) {
  const Matrix3d I = Matrix3d::Identity();
  ImpedanceSchedule a = ConstantSchedule(0.2 * I, 24.0 * I, 800.0 * I, 5.0, 2.0 * M_PI / period_s);
  a.H.cos_coeff = {Matrix3d::Zero()};
  a.H.sin_coeff = {Matrix3d::Zero()};
  a.D.cos_coeff = {6.0 * I};
  a.D.sin_coeff = {Matrix3d::Zero()};
  a.K.cos_coeff = {Matrix3d::Zero()};
  a.K.sin_coeff = {400.0 * I};
  return a;
}

// The default design problem's scenario `index` (500 Hz, mass errors,
// noise, saturation, initial error) with VaryingSchedule().
// The hip held fixed, as the MuJoCo engine holds it (the default problem's
// ground scenario puts it on the body's slider, which is ours only).
sim::Scenario DefaultProblemScenario(int index) {
  sim::Scenario s = io::DefaultDesignProblem().scenarios.at(index).scenario;
  s.environment.body_mass_kg = 0.0;
  s.schedule = VaryingSchedule(s.gait.period_s);
  s.integration.record_interval_s = 0.0;
  return s;
}

sim::Scenario FreeSwing() {
  sim::Scenario s = DefaultProblemScenario(0);
  s.name = "default problem, free swing";
  s.environment.kind = sim::EnvironmentKind::kFree;
  return s;
}

sim::Scenario StanceForce() {
  sim::Scenario s = DefaultProblemScenario(0);
  EXPECT_EQ(s.environment.kind, sim::EnvironmentKind::kStanceForce);
  return s;
}

struct EngineDifference {
  double rms_foot_m = 0.0;        // RMS over the matching steps of |foot_ours - foot_mj|
  double worst_torque_rel = 0.0;  // max over steps of |tau_ours - tau_mj| / |tau_ours|
  double rms_error_ours_m = 0.0;  // the run's own RMS tracking error, for scale
};

EngineDifference Compare(const sim::SimulationResult& a, const sim::SimulationResult& b) {
  EXPECT_TRUE(a.ok) << a.failure;
  EXPECT_TRUE(b.ok) << b.failure;
  EXPECT_EQ(a.samples.size(), b.samples.size());
  EngineDifference d;
  const size_t n = std::min(a.samples.size(), b.samples.size());
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const sim::Sample &x = a.samples[i], &y = b.samples[i];
    EXPECT_EQ(x.t_s, y.t_s);
    sum += (x.foot_m - y.foot_m).squaredNorm();
    const double scale = x.tau_Nm.norm();
    if (scale > 0.0) {
      d.worst_torque_rel = std::max(d.worst_torque_rel, (x.tau_Nm - y.tau_Nm).norm() / scale);
    }
  }
  d.rms_foot_m = n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
  d.rms_error_ours_m = a.metrics.rms_error_m;
  return d;
}

void ExpectAgreement(const sim::Scenario& s) {
  const sim::SimulationResult ours = sim::Simulate(s);
  const sim::SimulationResult theirs = mujoco::SimulateInMujoco(s);
  const EngineDifference d = Compare(ours, theirs);
  std::printf(
      "%s: %zu steps, foot difference %.3e m RMS, torque %.3e relative at worst, "
      "tracking error %.4g mm RMS\n",
      s.name.c_str(), ours.samples.size(), d.rms_foot_m, d.worst_torque_rel,
      1e3 * d.rms_error_ours_m);
  EXPECT_LE(d.rms_foot_m, 1e-6);
  EXPECT_LE(d.worst_torque_rel, 1e-6);
  // The runs are not trivially equal: the foot does move off its path.
  EXPECT_GT(d.rms_error_ours_m, 1e-4);
  EXPECT_NEAR(ours.metrics.rms_error_m, theirs.metrics.rms_error_m, 1e-6);
}

TEST(MujocoEngine, AgreesInFreeSwing) { ExpectAgreement(FreeSwing()); }

TEST(MujocoEngine, AgreesWithTheStanceForce) { ExpectAgreement(StanceForce()); }

// data/go1_ground.yaml (500 Hz, Go1's leg, noise, limits) without its ground.
sim::Scenario Go1(sim::EnvironmentKind kind) {
  sim::Scenario s = io::LoadScenarioYaml(std::string(VIC_SOURCE_DIR) + "/data/go1_ground.yaml");
  s.environment.kind = kind;
  s.name = kind == sim::EnvironmentKind::kFree ? "Go1, free swing" : "Go1, stance force";
  s.schedule = VaryingSchedule(s.gait.period_s);
  s.integration.record_interval_s = 0.0;
  return s;
}

TEST(MujocoEngine, AgreesOnGo1InFreeSwing) { ExpectAgreement(Go1(sim::EnvironmentKind::kFree)); }

TEST(MujocoEngine, AgreesOnGo1WithTheStanceForce) {
  ExpectAgreement(Go1(sim::EnvironmentKind::kStanceForce));
}

// Convergence, not a tuned tolerance: with RK4 the engines agree to
// round-off at every step size; with MuJoCo's semi-implicit Euler the
// difference halves with the step (first order) towards the same run.
TEST(MujocoEngine, EulerConvergesAtFirstOrderAndRk4AgreesAtEveryStep) {
  sim::Scenario s = StanceForce();
  s.integration.duration_s = 0.5;
  mujoco::EngineOptions euler;
  euler.rk4 = false;
  double last = 0.0;
  for (const double dt : {2e-4, 1e-4, 5e-5}) {
    s.integration.dt_s = dt;
    const sim::SimulationResult ours = sim::Simulate(s);
    const EngineDifference rk4 = Compare(ours, mujoco::SimulateInMujoco(s));
    EXPECT_LE(rk4.rms_foot_m, 1e-9) << "dt " << dt;
    const EngineDifference e = Compare(ours, mujoco::SimulateInMujoco(s, euler));
    std::printf("dt %.0e s: RK4 %.3e m RMS, Euler %.3e m RMS\n", dt, rk4.rms_foot_m, e.rms_foot_m);
    EXPECT_GT(e.rms_foot_m, 1e3 * rk4.rms_foot_m) << "dt " << dt;
    if (last > 0.0) {
      const double ratio = last / e.rms_foot_m;
      EXPECT_GT(ratio, 1.7) << "dt " << dt;
      EXPECT_LT(ratio, 2.3) << "dt " << dt;
    }
    last = e.rms_foot_m;
  }
}

TEST(MujocoEngine, ContinuousControlIsRejected) {
  sim::Scenario s = FreeSwing();
  s.controller.rate_Hz = 0.0;
  EXPECT_THROW(mujoco::SimulateInMujoco(s), std::invalid_argument);
}

// Our ground's optional viscous tangential friction has no counterpart in
// the frictionless contact: an error, not a silently different ground.
TEST(MujocoEngine, TangentialGroundDampingIsRejected) {
  sim::Scenario s = DefaultProblemScenario(1);
  s.environment.ground_tangential_damping_N_s_per_m = 5.0;
  EXPECT_THROW(mujoco::SimulateInMujoco(s), std::invalid_argument);
}

// The hip on the body's slider is our engine's only: refused, by name.
TEST(MujocoEngine, TheHipOnASliderIsRejected) {
  sim::Scenario s = DefaultProblemScenario(1);
  s.environment.body_mass_kg = 0.787;
  try {
    mujoco::SimulateInMujoco(s);
    ADD_FAILURE() << "a slider scenario ran in MuJoCo";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("environment.body_mass_kg"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vic

namespace vic {
namespace {

// The default problem's terrain scenario (scenarios[1]) on its first cycle.
sim::Scenario Terrain() { return DefaultProblemScenario(1); }

// |MuJoCo's normal force - k_g pen - c_g pen_rate| / (k_g pen + c_g pen_rate)
// with the foot `pen_m` into the ground, sinking at `rate_m_per_s`, no torque.
double ContactForceError(const sim::Scenario& s, double impedance, double pen_m,
                         double rate_m_per_s) {
  mujoco::EngineOptions o;
  o.contact_impedance = impedance;
  mujoco::MujocoLeg leg = mujoco::MujocoLeg::FromXml(mujoco::ScenarioToMjcf(s, o), s.name);
  const sim::GroundCycle& g = s.environment.ground.front();
  Vector3d foot = CycloidGait(s.gait).Evaluate(0.6).position_H;
  foot[2] = g.height_m - pen_m;
  Vector3d theta;
  EXPECT_TRUE(InverseKinematics(s.plant, foot, &theta, nullptr));
  const Vector3d thetad =
      FootJacobian(s.plant, theta).partialPivLu().solve(Vector3d(0.0, 0.0, -rate_m_per_s));
  leg.SetState(theta, thetad);
  mj_forward(leg.model(), leg.data());
  EXPECT_EQ(leg.data()->ncon, 1);
  // The rule's weight is MuJoCo's own diagonal approximation of the contact.
  EXPECT_EQ(leg.data()->efc_diagApprox[0],
            leg.model()->body_invweight0[2 * leg.model()->site_bodyid[leg.foot_site()]]);
  const Vector3d f = mujoco::FootContactForce(leg);
  const double ours =
      g.stiffness_N_per_m * pen_m + s.environment.ground_damping_N_s_per_m * rate_m_per_s;
  EXPECT_NEAR(f[0], 0.0, 1e-12 * ours);
  EXPECT_NEAR(f[1], 0.0, 1e-12 * ours);
  return std::abs(f[2] - ours) / ours;
}

// MuJoCo's soft contact is a constraint: its force also cancels the
// fraction d (solimp's impedance) of the foot's free acceleration, so it
// differs from the spring-damper in proportion to d; at MuJoCo's smallest
// d it is the spring-damper to about 1e-4.
TEST(MujocoContact, NormalForceIsTheSpringDamperUpToTheImpedance) {
  const sim::Scenario s = Terrain();
  const double e4 = ContactForceError(s, 1e-4, 2e-3, 0.1);
  const double e3 = ContactForceError(s, 1e-3, 2e-3, 0.1);
  const double e2 = ContactForceError(s, 1e-2, 2e-3, 0.1);
  std::printf("contact force vs k pen + c pen_rate: d 1e-4 %.3e, 1e-3 %.3e, 1e-2 %.3e\n", e4, e3,
              e2);
  EXPECT_LT(e4, 1e-3);
  EXPECT_NEAR(e3 / e4, 10.0, 1.0);
  EXPECT_NEAR(e2 / e3, 10.0, 1.0);
}

// On the ground the runs are the same until the first touch-down (no
// contact yet), then differ: MuJoCo's contact is evaluated at each stage
// of a fixed step, ours ends the step at the touch-down.
TEST(MujocoContact, GroundRunsAgreeUntilTheFirstTouchDown) {
  const sim::Scenario s = Terrain();
  const sim::SimulationResult ours = sim::Simulate(s);
  const sim::SimulationResult theirs = mujoco::SimulateInMujoco(s);
  ASSERT_TRUE(ours.ok) << ours.failure;
  ASSERT_TRUE(theirs.ok) << theirs.failure;
  size_t first_contact = 0;
  while (first_contact < ours.samples.size() && ours.samples[first_contact].force_N.norm() == 0.0)
    ++first_contact;
  ASSERT_GT(first_contact, 100u);
  ASSERT_LT(first_contact, ours.samples.size());
  double worst = 0.0;
  for (size_t i = 0; i < first_contact; ++i) {
    ASSERT_EQ(ours.samples[i].t_s, theirs.samples[i].t_s);
    EXPECT_EQ(theirs.samples[i].force_N.norm(), 0.0);
    worst = std::max(worst, (ours.samples[i].foot_m - theirs.samples[i].foot_m).norm());
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_GT(theirs.metrics.peak_contact_force_N, 0.0);
  std::printf(
      "terrain: ours rms %.4g mm peak %.4g N observer %.4g N; MuJoCo rms %.4g mm peak "
      "%.4g N observer %.4g N\n",
      1e3 * ours.metrics.rms_error_m, ours.metrics.peak_contact_force_N,
      ours.metrics.rms_force_error_N, 1e3 * theirs.metrics.rms_error_m,
      theirs.metrics.peak_contact_force_N, theirs.metrics.rms_force_error_N);
}

}  // namespace
}  // namespace vic
