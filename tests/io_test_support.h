#pragma once
// Helpers shared by the tests of io/'s file formats: the data directory, an
// expectation on InputError messages, a leg file fixture and comparisons,
// and a synthetic simulation result. Tests only.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "vic/io/input_error.h"
#include "vic/io/leg_yaml.h"
#include "vic/io/yaml_util.h"
#include "vic/leg_model.h"
#include "vic/sim/simulator.h"
#include "vic/types.h"

namespace vic::testing {

/// The repository's data/ directory, with a trailing slash.
inline const std::string kData = std::string(VIC_SOURCE_DIR) + "/data/";

// Runs `load` and expects an InputError whose message contains every one
// of `words` (the file, the field path, what was expected).
template <typename F>
void ExpectInputError(F load, const std::vector<std::string>& words, const std::string& what) {
  try {
    load();
    ADD_FAILURE() << what << ": no InputError thrown";
  } catch (const io::InputError& e) {
    const std::string message = e.what();
    for (const std::string& w : words) {
      EXPECT_NE(message.find(w), std::string::npos)
          << what << ": \"" << message << "\" lacks \"" << w << "\"";
    }
  }
}

// A leg file in the documented format that exercises every inertia form.
inline const char* const kValidLeg = R"(name: test leg
links:
  hip:
    length_m: 0.1
    mass_kg: 1.2
    com_m: [0.01, -0.05, 0.0]
    inertia_kgm2: [2.0e-3, 3.0e-4, -1.0e-4, 1.5e-3, 2.0e-4, 1.0e-3]
  thigh:
    length_m: 0.25
    mass_kg: 0.7
    inertia_kgm2: [[4.0e-3, 1.0e-5, 0], [1.0e-5, 4.0e-3, 0], [0, 0, 2.0e-4]]
  calf:
    length_m: 0.3
    mass_kg: 0.3
    inertia_kgm2: {ixx: 2.0e-3, ixy: 0, ixz: 1.0e-5, iyy: 2.0e-3, iyz: 0, izz: 1.0e-5}
torque_limit_Nm: [30, 30, .inf]
)";

// kValidLeg with `from` replaced by `to` (which must occur).
inline std::string Edit(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture lacks \"" << from << "\"";
  std::string out = text;
  if (at != std::string::npos) out.replace(at, from.size(), to);
  return out;
}

inline LegModel LegFromText(const std::string& text, const std::string& file = "leg.yaml") {
  return io::ReadLeg(io::YamlNode::LoadString(text, file));
}

inline void ExpectSameLeg(const LegModel& a, const LegModel& b) {
  EXPECT_EQ(a.name, b.name);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.chain.segment_length_m[i], b.chain.segment_length_m[i]) << "link " << i;
    EXPECT_EQ(a.link[i].mass_kg, b.link[i].mass_kg) << "link " << i;
    EXPECT_EQ(a.link[i].com_m, b.link[i].com_m) << "link " << i;
    EXPECT_EQ(a.link[i].inertia_kgm2, b.link[i].inertia_kgm2) << "link " << i;
    EXPECT_EQ(a.torque_limit_Nm[i], b.torque_limit_Nm[i]) << "joint " << i + 1;
  }
  EXPECT_EQ(a.reference_posture_rad, b.reference_posture_rad);
}

// `n` samples 1 ms apart; errors of `error_m` (m) per axis, growing
// linearly; a run that stopped when !ok, after a blow-up of the torques in
// its last sample.
inline sim::SimulationResult SyntheticResult(int n, bool ok, double error_m = 1e-4) {
  sim::SimulationResult r;
  r.ok = ok;
  if (!ok) {
    r.failure = "joint speed 250 rad/s above the limit";
    r.failure_time_s = 1e-3 * n;
  }
  for (int i = 0; i < n; ++i) {
    sim::Sample s;
    s.t_s = 1e-3 * i;
    s.desired_foot_m = Vector3d(0.1 * i, -0.15, -0.482);
    s.error_m = error_m * Vector3d(1, 0.5, -2) * i / n;
    s.foot_m = s.desired_foot_m + s.error_m;
    s.theta_rad = Vector3d(0.01, 0.5, 1.0) * i;
    s.thetad_rad_per_s = Vector3d(1, 2, 3);
    s.tau_Nm = Vector3d(-1, 0.5, 2) * std::sin(0.3 * i);
    if (!ok && i == n - 1) s.tau_Nm *= 1e4;
    s.force_N = Vector3d(0, 0, 0.3);
    s.force_hat_N = Vector3d(0, 0, 0.29);
    s.lyapunov_V = 1e-6 * i * i;
    s.swing = i < n / 4;
    s.body_z_m = s.swing ? 0.0 : -1e-3 * (1.0 + 0.1 * i);
    r.samples.push_back(s);
  }
  return r;
}

}  // namespace vic::testing
