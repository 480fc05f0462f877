#pragma once
// The closed-loop simulator: plant in joint space with the contact force
// through J^T (docs/theory.md section 2, 4), the impedance controller (docs/theory.md section 5) on
// its own model copy, and the disturbance observer (docs/theory.md section 6). Fixed-step RK4 with
// a step boundary on every gait phase switch, control update and contact event.

#include <functional>
#include <string>
#include <vector>

#include "vic/sim/scenario.h"

namespace vic::sim {

/// One recorded instant. Positions in m, forces in N, frame H.
struct Sample {
  double t_s = 0.0;
  Vector3d desired_foot_m, foot_m, error_m;  ///< q_ed, q_e, e = q_e - q_ed
  Vector3d theta_rad, thetad_rad_per_s;
  Vector3d tau_Nm;          ///< joint torque applied (after any saturation)
  Vector3d force_N;         ///< true contact force on the foot
  Vector3d force_hat_N;     ///< the controller's estimate f_hat
  double lyapunov_V = 0.0;  ///< V(t) of docs/theory.md section 8 [24], J-like units (kg m^2/s^2)
  bool swing = false;
  double body_z_m = 0.0;  ///< the hip's height above its nominal one (the slider), m; 0 when held
};

/// Summary figures of a run.
struct Metrics {
  double rms_error_m = 0.0;        ///< RMS of |e| over the run (time-weighted)
  double max_error_m = 0.0;        ///< max |e|
  double rms_force_error_N = 0.0;  ///< RMS of |f - f_hat|
  double peak_contact_force_N = 0.0;
  double max_torque_Nm = 0.0;  ///< max |tau_i|
  double rms_torque_Nm = 0.0;
  int steps = 0;
};

struct SimulationResult {
  bool ok = true;       ///< false: diverged or failed; see `failure`
  std::string failure;  ///< when and why it stopped early
  double failure_time_s = 0.0;
  std::vector<Sample> samples;
  Metrics metrics;
};

/// Samples a run of `in` records: one per record interval (or per step when
/// record_interval_s = 0) plus the first, as a double estimate.
double RecordedSamples(const IntegrationOptions& in);

/// Called now and then (every few hundred steps) with the simulated time in
/// s, for a progress display. Must not throw.
using SimulationProgress = std::function<void(double t_s)>;

/// Runs `scenario`. Throws std::invalid_argument if !scenario.IsValid() (its
/// step count within limits::kMaxSimulationSteps included), if it would
/// record more than limits::kMaxRecordedSamples samples (RecordedSamples),
/// or if the desired gait is out of the leg's reach (the message names the
/// time and target); all before the first step. Divergence (NaN, runaway
/// speed, singular pose) is not an exception: the result has ok = false,
/// the samples up to that point, and `failure` saying when and why.
/// `progress`, when set, is called during the run.
SimulationResult Simulate(const Scenario& scenario, const SimulationProgress& progress = {});

/// As Simulate, without recording samples (metrics only): the designer's path.
Metrics SimulateMetrics(const Scenario& scenario, std::string* failure);

}  // namespace vic::sim
