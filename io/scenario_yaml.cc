#include "vic/io/scenario_yaml.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "vic/io/input_error.h"
#include "vic/io/leg_yaml.h"
#include "vic/io/schedule_io.h"
#include "vic/schedule.h"

namespace vic::io {
namespace {

using sim::EnvironmentKind;
using sim::ForceFeedback;

// A part given as `key: path.yaml` (a string) is loaded from that file,
// resolved beside the including file; otherwise it is read inline.
template <typename Read, typename Load>
auto ReadInlineOrPath(const YamlNode& node, Read read_inline, Load load_file) {
  if (node.IsScalar()) {
    const std::string path = ResolveIncludePath(node.file(), node.String());
    // Said here, so that the message names the field that refers to it.
    // The error_code form: a name the system refuses (one component over
    // 255 bytes, say) is an input error, not a filesystem_error thrown out
    // of the reader (found by fuzzing).
    std::error_code ec;
    const bool exists = std::filesystem::exists(path, ec);
    if (ec) node.Fail("cannot use " + path + " as a file name: " + ec.message());
    if (!exists) {
      node.Fail("no such file " + path + " (a relative path is taken from this file's directory)");
    }
    return load_file(path);
  }
  return read_inline(node);
}

LegModel ReadLegField(const YamlNode& node) { return ReadInlineOrPath(node, ReadLeg, LoadLegYaml); }

LegModel ReadControllerModel(const YamlNode& node, const LegModel& plant) {
  if (node.IsMap() && node.Has("mass_scale")) {
    node.CheckKeys({"mass_scale"});
    const YamlNode scale_node = node.Required("mass_scale");
    const Vector3d scale = scale_node.Vector3("");
    for (int i = 0; i < 3; ++i) {
      if (!(scale[i] > 0.0)) {
        scale_node.Fail("expected 3 mass factors > 0 (hip, thigh, calf), got " +
                        FormatYamlNumber(scale[i]) + " for the " + kLegLinkNames[i]);
      }
    }
    LegModel out = ScaleMasses(plant, {scale[0], scale[1], scale[2]});
    out.name = plant.name + " (masses x " + FormatYamlNumber(scale[0]) + ", " +
               FormatYamlNumber(scale[1]) + ", " + FormatYamlNumber(scale[2]) + ")";
    return out;
  }
  return ReadLegField(node);
}

ImpedanceSchedule ReadScheduleField(const YamlNode& node) {
  return ReadInlineOrPath(node, ReadSchedule, LoadScheduleYaml);
}

sim::EnvironmentOptions ReadEnvironment(const YamlNode& node) {
  node.CheckKeys({"kind", "stance_force_N", "ground", "damping_N_s_per_m",
                  "tangential_damping_N_s_per_m", "body_mass_kg"});
  sim::EnvironmentOptions env;
  std::string kind = "free";
  if (const auto k = node.Optional("kind")) kind = k->OneOf({"free", "stance-force", "ground"});
  env.kind = kind == "free"           ? EnvironmentKind::kFree
             : kind == "stance-force" ? EnvironmentKind::kStanceForce
                                      : EnvironmentKind::kGround;
  auto only_with = [&](const char* key, const char* needed) -> std::optional<YamlNode> {
    const auto v = node.Optional(key);
    if (v && kind != needed) {
      v->Fail(std::string("has no effect with kind ") + kind + "; it applies to kind " + needed);
    }
    return v;
  };
  if (const auto f = only_with("stance_force_N", "stance-force"))
    env.stance_force_N = f->Vector3("N");
  if (const auto g = only_with("ground", "ground")) {
    env.ground.clear();
    for (const YamlNode& cycle : g->Elements(1)) {
      cycle.CheckKeys({"stiffness_N_per_m", "height_m"});
      sim::GroundCycle c;
      c.stiffness_N_per_m = cycle.Required("stiffness_N_per_m").Positive("N/m");
      c.height_m = cycle.Required("height_m").Number("m");
      env.ground.push_back(c);
    }
  }
  if (const auto d = only_with("damping_N_s_per_m", "ground")) {
    env.ground_damping_N_s_per_m = d->NonNegative("N s/m");
  }
  if (const auto d = only_with("tangential_damping_N_s_per_m", "ground")) {
    env.ground_tangential_damping_N_s_per_m = d->NonNegative("N s/m");
  }
  if (const auto m = only_with("body_mass_kg", "ground")) env.body_mass_kg = m->NonNegative("kg");
  return env;
}

sim::ControllerOptions ReadController(const YamlNode& node, const LegModel& plant) {
  node.CheckKeys(
      {"rate_Hz", "force_feedback", "observer_gain_X_s_per_kg", "torque_limits", "noise", "seed"});
  sim::ControllerOptions c;
  if (const auto r = node.Optional("rate_Hz")) c.rate_Hz = r->NonNegative("Hz");
  std::string feedback = "observer";
  if (const auto f = node.Optional("force_feedback")) {
    feedback = f->OneOf({"observer", "exact", "none"});
  }
  c.force_feedback = feedback == "observer" ? ForceFeedback::kObserver
                     : feedback == "exact"  ? ForceFeedback::kExact
                                            : ForceFeedback::kNone;
  if (const auto x = node.Optional("observer_gain_X_s_per_kg")) {
    if (feedback != "observer") {
      x->Fail("has no effect with force_feedback " + feedback + "; it applies to observer");
    }
    c.observer_gain_X = x->ScalarDiagonalOrMatrix3("s/kg");
    if (!(std::abs(c.observer_gain_X.determinant()) > 0.0)) {
      x->Fail(
          "expected an invertible gain X in s/kg (docs/theory.md section 6), got a singular "
          "matrix");
    }
    // The estimate error decays only if X + X^T is positive definite (it must
    // exceed X^T Mdot_e X: Theorem 1, docs/theory.md section 6); a negative
    // or indefinite X makes the observer diverge.
    const Matrix3d sym = c.observer_gain_X + c.observer_gain_X.transpose();
    const double smallest = Eigen::SelfAdjointEigenSolver<Matrix3d>(sym).eigenvalues().minCoeff();
    if (!(smallest > 0.0)) {
      std::ostringstream m;
      m << "expected a gain X in s/kg with X + X^T positive definite (docs/theory.md section 6, "
           "Theorem 1), got a smallest eigenvalue of X + X^T of "
        << smallest << ": the estimate would diverge";
      x->Fail(m.str());
    }
  }
  if (const auto t = node.Optional("torque_limits")) {
    c.torque_limits = t->Bool();
    bool any_limit = false;
    for (double l : plant.torque_limit_Nm) any_limit = any_limit || std::isfinite(l);
    if (c.torque_limits && !any_limit) {
      t->Fail("is true but the leg '" + plant.name + "' has no torque_limit_Nm to saturate at");
    }
  }
  if (const auto n = node.Optional("noise")) {
    n->CheckKeys({"angle_rad", "rate_rad_per_s"});
    if (const auto a = n->Optional("angle_rad")) c.angle_noise_rad = a->NonNegative("rad");
    if (const auto r = n->Optional("rate_rad_per_s")) {
      c.rate_noise_rad_per_s = r->NonNegative("rad/s");
    }
  }
  if (const auto s = node.Optional("seed")) c.noise_seed = s->Unsigned();
  return c;
}

sim::IntegrationOptions ReadIntegration(const YamlNode& node) {
  node.CheckKeys({"duration_s", "dt_s", "record_interval_s", "initial_position_error_m",
                  "initial_velocity_error_m_per_s", "max_joint_speed_rad_per_s"});
  sim::IntegrationOptions in;
  if (const auto v = node.Optional("duration_s")) in.duration_s = v->Positive("s");
  if (const auto v = node.Optional("dt_s")) in.dt_s = v->Positive("s");
  if (const auto v = node.Optional("record_interval_s")) in.record_interval_s = v->NonNegative("s");
  if (const auto v = node.Optional("initial_position_error_m")) {
    in.initial_position_error_m = v->Vector3("m");
  }
  if (const auto v = node.Optional("initial_velocity_error_m_per_s")) {
    in.initial_velocity_error_m_per_s = v->Vector3("m/s");
  }
  if (const auto v = node.Optional("max_joint_speed_rad_per_s")) {
    in.max_joint_speed_rad_per_s = v->Positive("rad/s");
  }
  return in;
}

}  // namespace

GaitParameters ReadGait(const YamlNode& node) {
  node.CheckKeys(
      {"period_s", "swing_s", "x_start_m", "x_end_m", "z_stance_m", "height_m", "y_m", "stance"});
  GaitParameters g;
  g.period_s = node.Required("period_s").Positive("s");
  g.swing_s = node.Required("swing_s").Positive("s");
  g.x_start_m = node.Required("x_start_m").Number("m");
  g.x_end_m = node.Required("x_end_m").Number("m");
  g.z_stance_m = node.Required("z_stance_m").Number("m");
  g.height_m = node.Required("height_m").NonNegative("m");
  g.y_m = node.Required("y_m").Number("m");
  if (const auto s = node.Optional("stance")) {
    g.stance = s->OneOf({"return", "hold"}) == "hold" ? StanceMode::kHold : StanceMode::kReturn;
  }
  std::string why;
  if (!g.IsValid(&why)) throw InputError(node.file(), node.path(), why);
  return g;
}

GaitParameters LoadGaitYaml(const std::string& path) { return ReadGait(YamlNode::LoadFile(path)); }

sim::Scenario ReadScenario(const YamlNode& root) {
  root.CheckKeys({"name", "leg", "controller_model", "gait", "schedule", "environment",
                  "controller", "integration"});
  sim::Scenario s;
  if (const auto name = root.Optional("name")) {
    s.name = name->Name();
  } else if (!root.file().empty()) {
    s.name = std::filesystem::path(root.file()).stem().string();
  }
  s.plant = ReadLegField(root.Required("leg"));
  const auto model = root.Optional("controller_model");
  s.controller_model = model ? ReadControllerModel(*model, s.plant) : s.plant;
  s.gait = ReadInlineOrPath(root.Required("gait"), ReadGait, LoadGaitYaml);
  const auto schedule = root.Optional("schedule");
  s.schedule = schedule ? ReadScheduleField(*schedule) : PaperSchedule();
  if (const auto e = root.Optional("environment")) s.environment = ReadEnvironment(*e);
  if (const auto c = root.Optional("controller")) s.controller = ReadController(*c, s.plant);
  if (const auto i = root.Optional("integration")) s.integration = ReadIntegration(*i);
  std::string why;
  if (!s.IsValid(&why)) throw InputError(root.file(), root.path(), why);
  return s;
}

sim::Scenario LoadScenarioYaml(const std::string& path) {
  return ReadScenario(YamlNode::LoadFile(path));
}

}  // namespace vic::io
