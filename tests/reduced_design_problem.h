#pragma once
// A small design problem shared by the designer's and the exports' tests.

#include "vic/designer/design_problem.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/yaml_util.h"

namespace vic::testing {

// The paper's leg with actuators, 500 Hz ZOH control, mass errors, an
// initial error and a stiff ground 3 mm above the stance height: a
// problem where the gains matter, cut to 0.4 s and small budgets.
inline constexpr const char* kReducedProblem = R"(
name: reduced test problem
leg:
  name: test leg
  links:
    hip: {length_m: 0.15, mass_kg: 0.1}
    thigh: {length_m: 0.35, mass_kg: 0.3}
    calf: {length_m: 0.382, mass_kg: 0.4}
  torque_limit_Nm: [15, 15, 15]
gait: {period_s: 1.0, swing_s: 0.25, x_start_m: -0.1, x_end_m: 0.1, z_stance_m: -0.482,
       height_m: 0.15, y_m: -0.15}
family: {harmonics: 1}
eps: 1.0e-3
limits: {max_torque_Nm: 14, peak_contact_force_N: 18}
start: {H_kg: 0.2, D_N_s_per_m: 24, K_N_per_m: 8000, alpha_per_s: 5}
scenarios:
  - name: ground
    controller_model: {mass_scale: [0.8, 1.2, 0.8]}
    environment: {kind: ground, ground: [{stiffness_N_per_m: 9000, height_m: -0.479}]}
    controller: {rate_Hz: 500, torque_limits: true}
    integration: {duration_s: 0.4, dt_s: 1.0e-4, initial_position_error_m: [0.002, 0, 0.002]}
search: {gradient_evaluations: 6, random_starts: 1}
)";

/// kReducedProblem read as the file "reduced.yaml".
inline design::DesignProblem ReducedDesignProblem() {
  return io::ReadDesignProblem(io::YamlNode::LoadString(kReducedProblem, "reduced.yaml"));
}

}  // namespace vic::testing
