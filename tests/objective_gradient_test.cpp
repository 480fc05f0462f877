// Tests of TrackingObjective::Gradient() (designer/objective_gradient.cc):
// the adjoint of the control loop against forward-mode Jets, which
// differentiate the same discrete computation and so must agree to
// round-off, for diagonal, full and switched families, with the observer,
// noise, saturation and ground damping all active, and with exact and no
// force feedback; its limit gradients; its independence of the thread
// count; and which method is chosen.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "reduced_design_problem.h"
#include "vic/designer/design_problem.h"
#include "vic/designer/objective.h"
#include "vic/designer/schedule_family.h"
#include "vic/designer/thread_pool.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/yaml_util.h"

namespace vic::design {
namespace {

// The reduced problem with a second scenario that exercises every path the
// adjoint must carry: the observer's state and the held torque across
// ticks, measurement noise, saturation, an initial error; and ground
// damping in the first (whose jump at touch-down both methods hold fixed).
// `feedback` is the second scenario's force feedback (observer, exact or
// none).
DesignProblem Problem(bool continuous_second = false, const std::string& feedback = "observer") {
  std::string yaml = vic::testing::kReducedProblem;
  const std::string marker = "search:";
  const std::string second = std::string(R"(  - name: observer and noise
    weight: 0.5
    controller_model: {mass_scale: [1.2, 0.8, 1.2]}
    environment: {kind: ground, ground: [{stiffness_N_per_m: 20000, height_m: -0.474}],
                  damping_N_s_per_m: 20}
    controller: {rate_Hz: )") +
                             (continuous_second ? "0" : "500") + ", force_feedback: " + feedback +
                             R"(, torque_limits: true,
                 noise: {angle_rad: 1.0e-4, rate_rad_per_s: 1.0e-2}, seed: 3}
    integration: {duration_s: 0.35, dt_s: 1.0e-4, initial_position_error_m: [0.002, 0, -0.002]}
)";
  yaml.insert(yaml.find(marker), second);
  // A force term and an effort term, so that every residual kind is in J.
  yaml.insert(yaml.find(marker),
              "objective: {contact_force_weight_m2_per_N2: 1.0e-8, "
              "force_error_weight_m2_per_N2: 1.0e-8, effort_weight_m2_per_N2m2: 1.0e-9}\n");
  return io::ReadDesignProblem(io::YamlNode::LoadString(yaml, "gradient_test.yaml"));
}

std::vector<double> Point(const ScheduleFamily& f, const DesignProblem& p, unsigned seed) {
  std::vector<double> x;
  EXPECT_TRUE(f.switched()
                  ? f.EncodeSwitched(
                        ConstantSchedule(0.2 * Matrix3d::Identity(), 24 * Matrix3d::Identity(),
                                         3000 * Matrix3d::Identity(), 5, p.omega_rad_per_s()),
                        ConstantSchedule(0.25 * Matrix3d::Identity(), 30 * Matrix3d::Identity(),
                                         800 * Matrix3d::Identity(), 5, p.omega_rad_per_s()),
                        &x, nullptr)
                  : f.Encode(ConstantSchedule(0.2 * Matrix3d::Identity(), 24 * Matrix3d::Identity(),
                                              3000 * Matrix3d::Identity(), 5, p.omega_rad_per_s()),
                             &x, nullptr));
  // Small harmonics and couplings, so that every coefficient matters.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int i = 0; i < f.size(); ++i) {
    if (f.names()[i] != "alpha") x[i] = std::clamp(x[i] + u(rng), f.lower()[i], f.upper()[i]);
  }
  return x;
}

struct Result {
  double J = 0.0;
  std::vector<double> gradient, limits;
  long simulations = 0;
};

Result GradientAt(const DesignProblem& p, const ScheduleFamily& f, const std::vector<double>& x,
                  TrackingObjective::GradientMode mode, int threads) {
  ThreadPool pool(threads);
  TrackingObjective obj(p, 1e-3, &pool);
  obj.set_gradient_mode(mode);
  Result r;
  r.gradient.resize(f.size());
  Evaluation e;
  EXPECT_TRUE(obj.Gradient(f, x.data(), &r.J, r.gradient.data(), &e, &r.limits));
  EXPECT_TRUE(e.ok);
  r.simulations = obj.simulations();
  return r;
}

double Scale(const std::vector<double>& v, std::size_t begin, std::size_t end) {
  double s = 0.0;
  for (std::size_t i = begin; i < end; ++i) s = std::max(s, std::abs(v[i]));
  return s;
}

// `peak_varies`: the scenario whose peak contact force depends on the gains
// (a real test of that row).
void ExpectSameGradient(const DesignProblem& p, const ScheduleFamily& f, unsigned seed,
                        int peak_varies = 0) {
  const std::vector<double> x = Point(f, p, seed);
  const Result fwd = GradientAt(p, f, x, TrackingObjective::GradientMode::kForward, 2);
  const Result adj = GradientAt(p, f, x, TrackingObjective::GradientMode::kAdjoint, 2);
  EXPECT_EQ(adj.J, fwd.J);  // the same runs
  const double scale = Scale(fwd.gradient, 0, fwd.gradient.size());
  ASSERT_GT(scale, 0.0);
  for (int j = 0; j < f.size(); ++j)
    EXPECT_NEAR(adj.gradient[j], fwd.gradient[j], 1e-9 * scale) << f.names()[j];
  const int n = f.size();
  ASSERT_EQ(adj.limits.size(), fwd.limits.size());
  for (std::size_t row = 0; row < adj.limits.size() / n; ++row) {
    const double s = Scale(fwd.limits, row * n, (row + 1) * n);
    for (int j = 0; j < n; ++j)
      EXPECT_NEAR(adj.limits[row * n + j], fwd.limits[row * n + j], 1e-9 * s + 1e-300)
          << "limit row " << row << ", " << f.names()[j];
  }
  // The peak force does depend on the gains (a real test of that row).
  const std::size_t peak_row = 4 * static_cast<std::size_t>(peak_varies);
  EXPECT_GT(Scale(fwd.limits, peak_row * n, (peak_row + 1) * n), 0.0);
}

TEST(ObjectiveGradient, AdjointEqualsForwardModeOnADiagonalHarmonicFamily) {
  const DesignProblem p = Problem();
  ExpectSameGradient(
      p, ScheduleFamily({2, MatrixStructure::kDiagonal}, p.bounds, p.omega_rad_per_s()), 5);
}

TEST(ObjectiveGradient, AdjointEqualsForwardModeOnAFullFamily) {
  const DesignProblem p = Problem();
  ExpectSameGradient(p, ScheduleFamily({1, MatrixStructure::kFull}, p.bounds, p.omega_rad_per_s()),
                     6);
}

TEST(ObjectiveGradient, AdjointEqualsForwardModeOnASwitchedFamily) {
  const DesignProblem p = Problem();
  ScheduleFamilyOptions o{0, MatrixStructure::kDiagonal};
  o.switched = true;
  ExpectSameGradient(p, ScheduleFamily(o, p.bounds, p.omega_rad_per_s()), 7);
}

// kExact feedback holds the plant's contact force at the tick, a function
// of the measured state that the adjoint's update Jacobian must carry.
TEST(ObjectiveGradient, AdjointEqualsForwardModeWithExactForceFeedback) {
  const DesignProblem p = Problem(false, "exact");
  ASSERT_EQ(p.scenarios[1].scenario.controller.force_feedback, sim::ForceFeedback::kExact);
  ExpectSameGradient(
      p, ScheduleFamily({1, MatrixStructure::kDiagonal}, p.bounds, p.omega_rad_per_s()), 10);
  ExpectSameGradient(p, ScheduleFamily({1, MatrixStructure::kFull}, p.bounds, p.omega_rad_per_s()),
                     11);
}

TEST(ObjectiveGradient, AdjointEqualsForwardModeWithoutForceFeedback) {
  const DesignProblem p = Problem(false, "none");
  ASSERT_EQ(p.scenarios[1].scenario.controller.force_feedback, sim::ForceFeedback::kNone);
  ScheduleFamilyOptions o{1, MatrixStructure::kDiagonal};
  o.switched = true;
  ExpectSameGradient(p, ScheduleFamily(o, p.bounds, p.omega_rad_per_s()), 12);
}

// Torque limits below what the controllers ask for: the held torque
// saturates at some ticks (a clipped entry of an update has no derivative)
// and the max torque rows sit at the limit.
TEST(ObjectiveGradient, AdjointEqualsForwardModeWhileTheTorqueSaturates) {
  DesignProblem p = Problem();
  const ScheduleFamily f({1, MatrixStructure::kDiagonal}, p.bounds, p.omega_rad_per_s());
  const std::vector<double> x = Point(f, p, 13);
  std::array<double, 3> unsaturated{};
  {
    ThreadPool pool(1);
    const Evaluation e = TrackingObjective(p, 1e-3, &pool).Evaluate(f, x.data());
    ASSERT_TRUE(e.ok);
    unsaturated = e.max_torque_Nm;
  }
  // The leg's limits, which every scenario's plant shares.
  for (int j = 0; j < 3; ++j) p.leg.torque_limit_Nm[j] = 0.8 * unsaturated[j];
  for (auto& d : p.scenarios) d.scenario.plant.torque_limit_Nm = p.leg.torque_limit_Nm;
  {
    ThreadPool pool(1);
    const Evaluation e = TrackingObjective(p, 1e-3, &pool).Evaluate(f, x.data());
    ASSERT_TRUE(e.ok);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(e.max_torque_Nm[j], p.leg.torque_limit_Nm[j]);
  }
  ExpectSameGradient(p, f, 13);
}

// The default problem (its two 500 Hz observer scenarios at the 1 ms step,
// 5 s in all): the default harmonic family and the switched baseline, the
// two families `vic design` differentiates by the adjoint. Its first
// scenario's contact force is a constant; the second's peak varies.
TEST(ObjectiveGradient, AdjointEqualsForwardModeOnTheDefaultProblem) {
  const DesignProblem p = io::DefaultDesignProblem();
  ExpectSameGradient(p, ScheduleFamily(p.family, p.bounds, p.omega_rad_per_s()), 14, 1);
  ScheduleFamilyOptions o{0, MatrixStructure::kDiagonal};
  o.switched = true;
  ExpectSameGradient(p, ScheduleFamily(o, p.bounds, p.omega_rad_per_s()), 15, 1);
}

// With a body the ground scenario's hip rides on the slider: its zb and zbd
// are lanes of P_k, locked and reset inside the intervals, and kExact
// feedback reads the slider's height at the tick.
TEST(ObjectiveGradient, AdjointEqualsForwardModeWithTheHipOnItsSlider) {
  for (const char* feedback : {"observer", "exact"}) {
    DesignProblem p = Problem(false, feedback);
    p.body = BodyLoad{2.4, 3.0, 0.0146};
    ApplyBodyLoad(&p);
    // Ground 8 mm below the stance path, so that the body drops onto it and
    // the impact (the peak force) depends on the gains; the run goes past
    // lift-off (the slider locks) and mid-swing (it is reset).
    p.scenarios[1].scenario.environment.ground[0].height_m = p.gait.z_stance_m - 0.008;
    p.scenarios[1].scenario.integration.duration_s = p.gait.period_s + 0.6 * p.gait.swing_s;
    std::string why;
    ASSERT_TRUE(p.IsValid(&why)) << why;
    ASSERT_TRUE(p.scenarios[1].scenario.environment.slider()) << feedback;
    ExpectSameGradient(
        p, ScheduleFamily({1, MatrixStructure::kDiagonal}, p.bounds, p.omega_rad_per_s()), 16, 1);
  }
}

TEST(ObjectiveGradient, DoesNotDependOnTheThreadCount) {
  const DesignProblem p = Problem();
  const ScheduleFamily f({2, MatrixStructure::kDiagonal}, p.bounds, p.omega_rad_per_s());
  const std::vector<double> x = Point(f, p, 8);
  const Result one = GradientAt(p, f, x, TrackingObjective::GradientMode::kCheapest, 1);
  const Result three = GradientAt(p, f, x, TrackingObjective::GradientMode::kCheapest, 3);
  EXPECT_EQ(one.J, three.J);
  EXPECT_EQ(one.gradient, three.gradient);
  EXPECT_EQ(one.limits, three.limits);
}

// kCheapest: the adjoint costs ceil(14 / 8) = 2 passes per fixed-rate
// scenario whatever the family (its lanes are the 14 numbers a control
// update holds), forward mode ceil(n / 8); each pass counts one simulation,
// and a tie goes to forward mode. A continuous controller has no ticks:
// forward mode always.
TEST(ObjectiveGradient, TakesTheMethodWithFewerPasses) {
  const DesignProblem p = Problem();
  const ScheduleFamily big({4, MatrixStructure::kDiagonal}, p.bounds, p.omega_rad_per_s());
  const ScheduleFamily constant({0, MatrixStructure::kDiagonal}, p.bounds, p.omega_rad_per_s());
  ScheduleFamilyOptions o{0, MatrixStructure::kDiagonal};
  o.switched = true;
  const ScheduleFamily switched(o, p.bounds, p.omega_rad_per_s());
  ASSERT_EQ(big.size(), 82);
  ASSERT_EQ(constant.size(), 10);
  ASSERT_EQ(switched.size(), 20);
  // Passes per scenario: the adjoint's over the 14 post-update lanes, and
  // forward mode's over the decision variables; the adjoint only when it
  // needs fewer (kJacobianLanes 8: 2 against 11, 2 and 3).
  auto chunks = [](int lanes) { return (lanes + kJacobianLanes - 1) / kJacobianLanes; };
  const int adjoint = chunks(14);
  auto cheapest = [&](const ScheduleFamily& f) { return std::min(adjoint, chunks(f.size())); };
  EXPECT_EQ(GradientAt(p, big, Point(big, p, 9), TrackingObjective::GradientMode::kCheapest, 2)
                .simulations,
            2 * cheapest(big));
  EXPECT_EQ(
      GradientAt(p, constant, Point(constant, p, 9), TrackingObjective::GradientMode::kCheapest, 2)
          .simulations,
      2 * cheapest(constant));
  EXPECT_EQ(
      GradientAt(p, switched, Point(switched, p, 9), TrackingObjective::GradientMode::kCheapest, 2)
          .simulations,
      2 * cheapest(switched));
  {
    ThreadPool pool(1);
    TrackingObjective obj(p, 1e-3, &pool);
    EXPECT_EQ(obj.DescribeGradient(big), "adjoint of the control loop");
    EXPECT_EQ(obj.DescribeGradient(switched), "adjoint of the control loop");
    EXPECT_EQ(obj.DescribeGradient(constant), "forward-mode AD");
  }
  const DesignProblem mixed = Problem(/*continuous_second=*/true);
  const Result r =
      GradientAt(mixed, big, Point(big, mixed, 9), TrackingObjective::GradientMode::kAdjoint, 2);
  EXPECT_EQ(r.simulations, adjoint + chunks(big.size()));  // the continuous one is forward
  const Result fwd =
      GradientAt(mixed, big, Point(big, mixed, 9), TrackingObjective::GradientMode::kForward, 2);
  const double scale = Scale(fwd.gradient, 0, fwd.gradient.size());
  for (int j = 0; j < big.size(); ++j)
    EXPECT_NEAR(r.gradient[j], fwd.gradient[j], 1e-9 * scale) << big.names()[j];
}

}  // namespace
}  // namespace vic::design
