#pragma once
// What one closed-loop simulation runs: the plant leg, the controller's own
// model of it, the desired gait, the gain schedule, the environment, how the
// controller runs, and the integration settings. Every field has a default;
// IsValid() says which field is wrong and why.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vic/gait.h"
#include "vic/leg_model.h"
#include "vic/schedule.h"

namespace vic::sim {

/// docs/theory.md section 4.
enum class EnvironmentKind {
  kFree,         ///< no contact force
  kStanceForce,  ///< a constant force F during the gait's stance phase, 0 in swing
  kGround,       ///< a compliant ground plane (spring-damper, normal force only)
};

/// Ground of one gait cycle; a list of them repeats cycle after cycle
/// (terrain of inconsistent stiffness and height). Entry k is under the foot
/// from the middle of cycle k's swing to the middle of the next swing, so the
/// terrain never changes under a planted foot.
struct GroundCycle {
  double stiffness_N_per_m = 2000.0;
  double height_m = -0.482;  ///< z_g in frame H
};

struct EnvironmentOptions {
  EnvironmentKind kind = EnvironmentKind::kFree;
  /// kStanceForce: the force the environment applies at the foot, N, frame H.
  Vector3d stance_force_N = Vector3d(0.0, 0.0, 0.3);
  /// kGround: per-cycle stiffness and height (at least one entry).
  std::vector<GroundCycle> ground{GroundCycle{}};
  /// kGround: normal damping c_g, N s/m; force = k_g pen + c_g pen_rate, clamped >= 0.
  double ground_damping_N_s_per_m = 20.0;
  /// kGround: optional viscous tangential friction, N s/m (0 = frictionless).
  double ground_tangential_damping_N_s_per_m = 0.0;
  /// kGround: the body's share m_s, kg, riding with the hip on a vertical
  /// slider in the gait's stance phase (docs/theory.md section 4, "The hip
  /// on a slider"); 0 = the hip held fixed. In swing the other legs hold
  /// the body: the slider is locked at lift-off and set back to its
  /// nominal height at mid-swing, when the terrain changes.
  double body_mass_kg = 0.0;
  /// True when the hip rides on the slider.
  bool slider() const { return kind == EnvironmentKind::kGround && body_mass_kg > 0.0; }
};

/// Where the controller's force estimate f_hat comes from.
enum class ForceFeedback {
  kObserver,  ///< the disturbance observer of docs/theory.md section 6 (no force sensor; default)
  kExact,     ///< the true contact force (an ideal force sensor)
  kNone,      ///< f_hat = 0
};

struct ControllerOptions {
  /// Control rate in Hz; 0 = continuous (evaluated at every integration stage).
  /// At a fixed rate the torque is held (zero-order hold) between updates and
  /// the observer is integrated by implicit Euler over each control period.
  double rate_Hz = 0.0;
  /// True when the controller runs at every integration stage (rate_Hz = 0).
  bool continuous() const { return !(rate_Hz > 0.0); }
  /// The control period 1 / rate_Hz, s; 0 when continuous.
  double period_s() const { return continuous() ? 0.0 : 1.0 / rate_Hz; }
  ForceFeedback force_feedback = ForceFeedback::kObserver;
  /// Observer gain X of docs/theory.md section 6, s/kg (constant, invertible).
  Matrix3d observer_gain_X = 0.01 * Matrix3d::Identity();
  /// Saturate joint torques at the plant leg's torque_limit_Nm.
  bool torque_limits = false;
  /// The controller uses the plant's own dynamics evaluation (exact model,
  /// no second evaluation). Only valid when controller_model equals plant.
  bool share_plant_model = false;
  /// Gaussian measurement noise (standard deviations), drawn at every
  /// control update (every step when continuous) from a seeded generator.
  double angle_noise_rad = 0.0;
  double rate_noise_rad_per_s = 0.0;
  std::uint64_t noise_seed = 1;
};

struct IntegrationOptions {
  double duration_s = 1.0;  ///< simulated time, s
  double dt_s = 1e-4;       ///< fixed RK4 step, s (shortened to land on every event)
  /// Spacing of recorded samples, s; 0 = every step.
  double record_interval_s = 0.0;
  /// Initial foot error q_e(0) - q_ed(0), m, and rate error, m/s (frame H).
  Vector3d initial_position_error_m = Vector3d::Zero();
  Vector3d initial_velocity_error_m_per_s = Vector3d::Zero();
  /// A joint speed above this counts as divergence (runaway), rad/s.
  double max_joint_speed_rad_per_s = 200.0;
};

struct Scenario {
  std::string name = "scenario";
  LegModel plant;             ///< the real leg
  LegModel controller_model;  ///< the controller's copy (may carry mass errors)
  GaitParameters gait;
  ImpedanceSchedule schedule;
  EnvironmentOptions environment;
  ControllerOptions controller;
  IntegrationOptions integration;

  /// Checks every field, and that duration / dt stays within
  /// limits::kMaxSimulationSteps; on failure says which one and why (when
  /// error is not null).
  bool IsValid(std::string* error) const;
};

/// The paper's scenarios (docs/theory.md section 3-8, Table 1): paper leg and schedule, exact
/// controller model, continuous control, observer feedback, 1 s.
/// `stance_force` selects Figs. 8-11 (0.3 N in stance), else Figs. 4-7 (free).
Scenario PaperScenario(bool stance_force);

}  // namespace vic::sim
