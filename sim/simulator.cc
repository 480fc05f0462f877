#include "vic/sim/simulator.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "vic/format_number.h"
#include "vic/limits.h"
#include "vic/sim/closed_loop.h"
#include "vic/sim/run_recorder.h"
#include "vic/stability_conditions.h"

namespace vic::sim {
namespace {

// The desired gait is checked for reach at this spacing over one cycle, s.
constexpr double kReachCheckSpacing_s = 1e-3;

void CheckGaitReachable(const Scenario& s) {
  const CycloidGait gait(s.gait);
  const int n = static_cast<int>(std::ceil(s.gait.period_s / kReachCheckSpacing_s));
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(i * kReachCheckSpacing_s, s.gait.period_s);
    Vector3d theta;
    std::string why;
    if (!InverseKinematics(s.plant, gait.Evaluate(t).position_H, &theta, &why)) {
      throw std::invalid_argument("gait: the desired foot path is unreachable for leg '" +
                                  s.plant.name + "' at t = " + FormatNumber(t) + " s: " + why);
    }
  }
}

}  // namespace

bool Scenario::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  std::string why;
  if (!plant.IsValid(&why)) return fail("leg: " + why);
  if (!controller_model.IsValid(&why)) return fail("controller_model: " + why);
  if (!SameChain(plant, controller_model)) {
    return fail(
        "controller_model: the joint chain (origins, axes, foot point) must equal the "
        "plant's (only the mass model may differ)");
  }
  if (!gait.IsValid(&why)) return fail("gait: " + why);
  if (!IsValidSchedule(schedule, &why)) return fail(why);
  const IntegrationOptions& in = integration;
  if (!(std::isfinite(in.duration_s) && in.duration_s > 0.0))
    return fail("integration.duration_s = " + FormatNumber(in.duration_s) + ", expected > 0 s");
  if (!(std::isfinite(in.dt_s) && in.dt_s > 0.0 && in.dt_s <= in.duration_s))
    return fail("integration.dt_s = " + FormatNumber(in.dt_s) +
                ", expected 0 < dt_s <= duration_s");
  if (!limits::CheckCount(std::ceil(in.duration_s / in.dt_s),
                          static_cast<double>(limits::kMaxSimulationSteps),
                          "integration: duration_s = " + FormatNumber(in.duration_s) +
                              " s at dt_s = " + FormatNumber(in.dt_s) + " s",
                          "steps", "a step costs a few microseconds", &why))
    return fail(why);
  if (!(in.record_interval_s >= 0.0))
    return fail("integration.record_interval_s = " + FormatNumber(in.record_interval_s) +
                ", expected >= 0 s");
  if (!in.initial_position_error_m.allFinite() || !in.initial_velocity_error_m_per_s.allFinite())
    return fail("integration: initial errors must be finite");
  if (!(in.max_joint_speed_rad_per_s > 0.0))
    return fail("integration.max_joint_speed_rad_per_s must be > 0");
  const ControllerOptions& c = controller;
  if (!(std::isfinite(c.rate_Hz) && c.rate_Hz >= 0.0))
    return fail("controller.rate_Hz = " + FormatNumber(c.rate_Hz) +
                ", expected >= 0 Hz (0 = continuous)");
  if (!c.continuous() && c.period_s() < in.dt_s * (1.0 - 1e-9))
    return fail("controller.rate_Hz = " + FormatNumber(c.rate_Hz) +
                ": the control period is shorter than "
                "integration.dt_s = " +
                FormatNumber(in.dt_s) + " s");
  if (!c.observer_gain_X.allFinite() || std::abs(c.observer_gain_X.determinant()) < 1e-300)
    return fail("controller.observer_gain_X: expected a finite invertible 3x3 matrix (s/kg)");
  if (!(c.angle_noise_rad >= 0.0 && c.rate_noise_rad_per_s >= 0.0))
    return fail("controller: noise standard deviations must be >= 0");
  if (c.share_plant_model) {
    for (int i = 0; i < 3; ++i) {
      const LinkInertia &a = plant.link[i], &b = controller_model.link[i];
      if (a.mass_kg != b.mass_kg || a.com_m != b.com_m || a.inertia_kgm2 != b.inertia_kgm2)
        return fail("controller.share_plant_model: the controller model differs from the plant");
    }
  }
  const EnvironmentOptions& e = environment;
  if (!e.stance_force_N.allFinite()) return fail("environment.stance_force_N must be finite");
  if (e.kind == EnvironmentKind::kGround) {
    if (e.ground.empty()) return fail("environment.ground: expected at least one cycle entry");
    for (size_t i = 0; i < e.ground.size(); ++i) {
      if (!(e.ground[i].stiffness_N_per_m > 0.0 && std::isfinite(e.ground[i].stiffness_N_per_m)))
        return fail("environment.ground[" + std::to_string(i) + "].stiffness_N_per_m = " +
                    FormatNumber(e.ground[i].stiffness_N_per_m) + ", expected > 0 N/m");
      if (!std::isfinite(e.ground[i].height_m))
        return fail("environment.ground[" + std::to_string(i) + "].height_m must be finite");
    }
    if (!(e.ground_damping_N_s_per_m >= 0.0))
      return fail("environment.ground_damping_N_s_per_m must be >= 0");
    if (!(e.ground_tangential_damping_N_s_per_m >= 0.0))
      return fail("environment.ground_tangential_damping_N_s_per_m must be >= 0");
  }
  if (!(std::isfinite(e.body_mass_kg) && e.body_mass_kg >= 0.0))
    return fail("environment.body_mass_kg = " + FormatNumber(e.body_mass_kg) +
                ", expected a mass >= 0 kg");
  if (e.body_mass_kg > 0.0 && e.kind != EnvironmentKind::kGround)
    return fail(
        "environment.body_mass_kg: the slider carries the body on ground only (kind ground)");
  return true;
}

Scenario PaperScenario(bool stance_force) {
  Scenario s;
  s.name = stance_force ? "paper: 0.3 N in stance (Figs. 8-11)" : "paper: free (Figs. 4-7)";
  s.plant = PaperLeg();
  s.controller_model = s.plant;
  s.schedule = PaperSchedule();
  s.environment.kind = stance_force ? EnvironmentKind::kStanceForce : EnvironmentKind::kFree;
  return s;
}

namespace {

void Prepare(const Scenario& scenario) {
  std::string why;
  if (!scenario.IsValid(&why)) throw std::invalid_argument(why);
  CheckGaitReachable(scenario);
}

// Steps between two progress calls: about a millisecond of work.
constexpr long kProgressEverySteps = 256;

}  // namespace

double RecordedSamples(const IntegrationOptions& in) {
  if (!(in.dt_s > 0.0 && in.duration_s > 0.0)) return 0.0;
  const double steps = std::ceil(in.duration_s / in.dt_s);
  return in.record_interval_s > 0.0
             ? std::min(steps, std::floor(in.duration_s / in.record_interval_s)) + 1.0
             : steps + 1.0;
}

void PrepareRecordedRun(const Scenario& scenario) {
  Prepare(scenario);
  std::string why;
  if (!limits::CheckCount(
          RecordedSamples(scenario.integration), static_cast<double>(limits::kMaxRecordedSamples),
          "recording integration.duration_s = " + FormatNumber(scenario.integration.duration_s) +
              " s every " +
              (scenario.integration.record_interval_s > 0.0
                   ? FormatNumber(scenario.integration.record_interval_s) + " s"
                   : "step (record_interval_s = 0)"),
          "samples",
          "about 500 bytes each in memory and in the CSV; raise "
          "integration.record_interval_s",
          &why)) {
    throw std::invalid_argument(why);
  }
}

void RunRecorder::Record(double t, const State<double>& x, const StageOutputs<double>& out,
                         double h) {
  const Vector3d e = out.plant.terms.foot_H - out.desired.position_H;
  acc_.Add(e, out.force, out.force_hat, out.tau, h);
  if (progress_ && ++steps_ % kProgressEverySteps == 0) progress_(t);
  const double interval = s_.integration.record_interval_s;
  if (interval > 0.0 && t < next_record_ - 1e-9 * s_.integration.dt_s && h > 0.0) return;
  next_record_ += interval;
  Sample sample;
  sample.t_s = t;
  sample.desired_foot_m = out.desired.position_H;
  sample.foot_m = out.plant.terms.foot_H;
  sample.error_m = e;
  sample.theta_rad = x.theta;
  sample.thetad_rad_per_s = x.thetad;
  sample.tau_Nm = out.tau;
  sample.force_N = out.force;
  sample.force_hat_N = out.force_hat;
  // V(t) of docs/theory.md section 8 at the true error (the library's, as the conditions).
  sample.lyapunov_V = LyapunovFunction(
      s_.schedule, t, e, Vector3d(out.plant.terms.foot_velocity_H - out.desired.velocity_H));
  sample.swing = out.desired.swing;
  sample.body_z_m = x.zb;
  result_.samples.push_back(sample);
}

SimulationResult RunRecorder::Finish(const RunFailure& f) {
  result_.ok = !f.failed;
  result_.failure = f.message;
  result_.failure_time_s = f.t_s;
  result_.metrics = acc_.Finish();
  return std::move(result_);
}

SimulationResult Simulate(const Scenario& scenario, const SimulationProgress& progress) {
  PrepareRecordedRun(scenario);
  RunRecorder recorder(scenario, progress);
  auto sink = [&](double t, const State<double>& x, const StageOutputs<double>& out, double h) {
    recorder.Record(t, x, out, h);
  };
  return recorder.Finish(RunClosedLoop<double>(scenario, scenario.schedule, sink));
}

Metrics SimulateMetrics(const Scenario& scenario, std::string* failure) {
  Prepare(scenario);
  internal::MetricsAccumulator acc;
  auto sink = [&](double, const State<double>&, const StageOutputs<double>& out, double h) {
    acc.Add(out.plant.terms.foot_H - out.desired.position_H, out.force, out.force_hat, out.tau, h);
  };
  const RunFailure f = RunClosedLoop<double>(scenario, scenario.schedule, sink);
  if (failure) *failure = f.failed ? f.message : std::string();
  return acc.Finish();
}

}  // namespace vic::sim
