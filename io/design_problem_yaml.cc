#include "vic/io/design_problem_yaml.h"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "vic/gain_table.h"
#include "vic/io/input_error.h"
#include "vic/io/leg_yaml.h"
#include "vic/io/scenario_yaml.h"
#include "vic/limits.h"
#include "vic/stability_conditions.h"

namespace vic::io {
namespace {

using design::DesignProblem;

// A [lower, upper] pair of positive numbers in `unit`.
design::PositiveRange ReadRange(const YamlNode& node, const std::string& unit) {
  const std::vector<YamlNode> e = node.Elements();
  if (e.size() != 2) node.Fail("expected [lower, upper] in " + unit + ", got " + node.Describe());
  design::PositiveRange r{e[0].Positive(unit), e[1].Positive(unit)};
  if (r.lower > r.upper) {
    node.Fail("expected lower <= upper, got [" + FormatYamlNumber(r.lower) + ", " +
              FormatYamlNumber(r.upper) + "] " + unit);
  }
  return r;
}

double ReadFraction(const YamlNode& node) {
  const double v = node.NonNegative("");
  if (!(v < 1.0)) node.Fail("expected a fraction 0 <= value < 1, got " + FormatYamlNumber(v));
  return v;
}

int ReadCount(const YamlNode& node, std::uint64_t max) {
  const std::uint64_t v = node.Unsigned();
  if (v > max) node.Fail("expected at most " + std::to_string(max) + ", got " + std::to_string(v));
  return static_cast<int>(v);
}

LegModel ReadLegPart(const YamlNode& node) {
  if (node.IsScalar()) return LoadLegYaml(ResolveIncludePath(node.file(), node.String()));
  return ReadLeg(node);
}

GaitParameters ReadGaitPart(const YamlNode& node) {
  if (node.IsScalar()) return LoadGaitYaml(ResolveIncludePath(node.file(), node.String()));
  return ReadGait(node);
}

void ReadBounds(const YamlNode& node, design::DesignBounds* b) {
  node.CheckKeys({"H_kg", "D_N_s_per_m", "K_N_per_m", "alpha_per_s", "max_relative_harmonic",
                  "max_relative_coupling"});
  if (const auto v = node.Optional("H_kg")) b->H_kg = ReadRange(*v, "kg");
  if (const auto v = node.Optional("D_N_s_per_m")) b->D_N_s_per_m = ReadRange(*v, "N s/m");
  if (const auto v = node.Optional("K_N_per_m")) b->K_N_per_m = ReadRange(*v, "N/m");
  if (const auto v = node.Optional("alpha_per_s")) b->alpha_per_s = ReadRange(*v, "1/s");
  if (const auto v = node.Optional("max_relative_harmonic"))
    b->max_relative_harmonic = ReadFraction(*v);
  if (const auto v = node.Optional("max_relative_coupling"))
    b->max_relative_coupling = ReadFraction(*v);
}

void ReadLimits(const YamlNode& node, design::ScenarioLimits* l) {
  node.CheckKeys({"max_torque_Nm", "peak_contact_force_N"});
  if (const auto v = node.Optional("max_torque_Nm")) {
    if (v->IsSequence()) {
      const std::vector<YamlNode> e = v->Elements();
      if (e.size() != 3) v->Fail("expected 3 limits in N m (joints 1-3) or one for all");
      for (int i = 0; i < 3; ++i) l->max_torque_Nm[i] = e[i].PositiveOrInfinity("N m");
    } else {
      const double t = v->PositiveOrInfinity("N m");
      l->max_torque_Nm = {t, t, t};
    }
  }
  if (const auto v = node.Optional("peak_contact_force_N")) {
    l->peak_contact_force_N = v->PositiveOrInfinity("N");
  }
}

design::StartGains ReadStart(const YamlNode& node) {
  node.CheckKeys({"H_kg", "D_N_s_per_m", "K_N_per_m", "alpha_per_s"});
  design::StartGains s;
  s.H_kg = node.Required("H_kg").Positive("kg");
  s.D_N_s_per_m = node.Required("D_N_s_per_m").Positive("N s/m");
  s.K_N_per_m = node.Required("K_N_per_m").Positive("N/m");
  s.alpha_per_s = node.Required("alpha_per_s").Positive("1/s");
  return s;
}

void ReadSearch(const YamlNode& node, design::SearchOptions* o) {
  node.CheckKeys({"seed", "gradient_method", "gradient_evaluations", "best_point_restarts",
                  "screening_evaluations", "random_starts", "local_evaluations", "threads",
                  "design_dt_s", "max_seconds"});
  if (const auto v = node.Optional("seed")) o->seed = v->Unsigned();
  if (const auto v = node.Optional("gradient_method")) {
    std::vector<std::string> names;
    for (design::GradientMethod m : design::kGradientMethods)
      names.push_back(design::GradientMethodName(m));
    design::ParseGradientMethod(v->OneOf(names), &o->gradient_method);
  }
  if (const auto v = node.Optional("best_point_restarts"))
    o->best_point_restarts = ReadCount(*v, design::kMaxBestPointRestarts);
  if (const auto v = node.Optional("screening_evaluations"))
    o->screening_evaluations = ReadCount(*v, design::kMaxScreeningEvaluations);
  if (const auto v = node.Optional("gradient_evaluations"))
    o->gradient_evaluations = ReadCount(*v, design::kMaxGradientEvaluations);
  if (const auto v = node.Optional("random_starts"))
    o->random_starts = ReadCount(*v, design::kMaxRandomStarts);
  if (const auto v = node.Optional("local_evaluations"))
    o->local_evaluations = ReadCount(*v, design::kMaxLocalEvaluations);
  if (const auto v = node.Optional("threads")) o->threads = ReadCount(*v, design::kMaxThreads);
  if (const auto v = node.Optional("design_dt_s")) o->design_dt_s = v->NonNegative("s");
  if (const auto v = node.Optional("max_seconds")) o->max_seconds = v->NonNegative("s");
}

void ReadAcceptance(const YamlNode& node, design::AcceptanceOptions* a) {
  node.CheckKeys({"certifier_intervals", "max_tightening_rounds", "tube_m", "tube_velocity_mps"});
  // The tube Assumption 3 and Theorem 1 are certified over (CertifierOptions
  // checks the range: IsValid of the problem).
  if (const auto v = node.Optional("tube_m")) {
    a->certifier.tube_radius_m = v->NonNegative("m");
    if (a->certifier.tube_radius_m > 0.1) v->Fail("expected a tube of at most 0.1 m");
  }
  if (const auto v = node.Optional("tube_velocity_mps")) {
    a->certifier.tube_velocity_mps = v->NonNegative("m/s");
    if (a->certifier.tube_velocity_mps > 10.0) v->Fail("expected at most 10 m/s");
  }
  if (const auto v = node.Optional("certifier_intervals")) {
    a->certifier.initial_intervals = ReadCount(*v, limits::kMaxCertifierIntervals);
    if (a->certifier.initial_intervals < 1) v->Fail("expected at least 1 interval");
  }
  if (const auto v = node.Optional("max_tightening_rounds"))
    a->max_tightening_rounds = ReadCount(*v, design::kMaxTighteningRounds);
}

// validation: {engines: [vic, mujoco]}: our engine (which acceptance rests
// on) must be listed; MuJoCo may be; each once.
void ReadValidation(const YamlNode& node, design::ValidationOptions* v) {
  node.CheckKeys({"engines", "mujoco_contact_impedance"});
  const YamlNode engines = node.Required("engines");
  bool vic = false;
  for (const YamlNode& e : engines.Elements(1)) {
    const std::string name = e.OneOf({"vic", "mujoco"});
    bool& listed = name == "vic" ? vic : v->mujoco;
    if (listed) e.Fail("'" + name + "' is listed twice");
    listed = true;
  }
  if (!vic) {
    engines.Fail(
        "expected vic in the list: a design is accepted on our engine's validation runs, and "
        "MuJoCo's are compared with them (e.g. [vic, mujoco])");
  }
  if (const auto d = node.Optional("mujoco_contact_impedance")) {
    if (!v->mujoco) d->Fail("has no effect unless engines lists mujoco; remove it or add mujoco");
    v->mujoco_contact_impedance = d->Positive("");
    if (!(v->mujoco_contact_impedance >= 0.0001 && v->mujoco_contact_impedance <= 0.9999)) {
      d->Fail("expected solimp's impedance d in [0.0001, 0.9999] (MuJoCo's range), got " +
              FormatYamlNumber(v->mujoco_contact_impedance));
    }
  }
}

// A design scenario is a scenario file's fields without leg, gait and
// schedule (the problem's), plus a weight. It is read by the scenario
// reader with the problem's leg and gait put in, so that both files share
// one definition of every field.
design::DesignScenario ReadDesignScenario(const YamlNode& node, const YamlNode& root) {
  node.CheckKeys({"name", "weight", "controller_model", "environment", "controller", "integration",
                  "leg", "gait", "schedule"});
  for (const char* key : {"leg", "gait", "schedule"}) {
    if (const auto v = node.Optional(key)) {
      v->Fail(std::string("a design scenario takes the problem's ") + key +
              (std::string(key) == "schedule" ? " (the one being designed)"
                                              : " (top-level `" + std::string(key) + "`)") +
              "; remove it here");
    }
  }
  design::DesignScenario d;
  YAML::Node merged(YAML::NodeType::Map);
  for (const auto& kv : node.node()) {
    const std::string key = kv.first.as<std::string>();
    if (key != "weight") merged[key] = kv.second;
  }
  merged["leg"] = root.node()["leg"];
  merged["gait"] = root.node()["gait"];
  d.scenario = ReadScenario(YamlNode(merged, node.file(), node.path()));
  if (!node.Has("name")) d.scenario.name = node.path();
  if (const auto w = node.Optional("weight")) d.weight = w->NonNegative("");
  return d;
}

}  // namespace

DesignProblem ReadDesignProblem(const YamlNode& root) {
  root.CheckKeys({"name",
                  "leg",
                  "gait",
                  "family",
                  "bounds",
                  "eps",
                  "conditions",
                  "design_samples",
                  "trajectory_step_s",
                  "objective",
                  "limits",
                  "start",
                  "scenarios",
                  "search",
                  "acceptance",
                  "validation",
                  "constant_baseline",
                  "switched_baseline",
                  "export_rate_Hz",
                  "body"});
  DesignProblem p;
  if (const auto v = root.Optional("name")) p.name = v->Name();
  p.leg = ReadLegPart(root.Required("leg"));
  p.gait = ReadGaitPart(root.Required("gait"));
  if (const auto f = root.Optional("family")) {
    f->CheckKeys({"harmonics", "structure"});
    if (const auto h = f->Optional("harmonics"))
      p.family.harmonics = ReadCount(*h, design::kMaxFamilyHarmonics);
    if (const auto s = f->Optional("structure")) {
      p.family.structure = s->OneOf({"diagonal", "full"}) == "full"
                               ? design::MatrixStructure::kFull
                               : design::MatrixStructure::kDiagonal;
    }
  }
  if (const auto b = root.Optional("bounds")) {
    ReadBounds(*b, &p.bounds);
    const auto coupling = b->Optional("max_relative_coupling");
    if (coupling && p.family.structure == design::MatrixStructure::kDiagonal) {
      coupling->Fail(
          "has no effect with family.structure: diagonal (the default): it bounds the "
          "off-diagonal entries of full matrices; remove it or set structure: full");
    }
  }
  if (const auto v = root.Optional("eps")) p.eps = v->NonNegative("the unit of each condition");
  if (const auto v = root.Optional("conditions")) {
    const std::string set = v->OneOf(ConditionSetNames());
    if (set != ConditionSetName(ConditionSet::kRederived)) {
      v->Fail(
          "only 'rederived' can be designed for: the paper's C4p is a total time derivative "
          "and fails somewhere in every period of every periodic schedule "
          "(docs/theory.md section 8)");
    }
  }
  if (const auto v = root.Optional("design_samples")) {
    p.design_samples = ReadCount(*v, design::kMaxDesignSamples);
    if (p.design_samples < 8) v->Fail("expected at least 8 samples per period");
  }
  if (const auto v = root.Optional("trajectory_step_s")) p.trajectory_step_s = v->Positive("s");
  if (const auto o = root.Optional("objective")) {
    o->CheckKeys({"stance_weight", "force_error_weight_m2_per_N2", "contact_force_weight_m2_per_N2",
                  "effort_weight_m2_per_N2m2", "continuous_sample_interval_s"});
    if (const auto v = o->Optional("stance_weight")) p.weights.stance_weight = v->NonNegative("");
    if (const auto v = o->Optional("force_error_weight_m2_per_N2"))
      p.weights.force_error_m2_per_N2 = v->NonNegative("m^2/N^2");
    if (const auto v = o->Optional("contact_force_weight_m2_per_N2"))
      p.weights.contact_force_m2_per_N2 = v->NonNegative("m^2/N^2");
    if (const auto v = o->Optional("effort_weight_m2_per_N2m2"))
      p.weights.effort_m2_per_N2m2 = v->NonNegative("m^2/(N m)^2");
    if (const auto v = o->Optional("continuous_sample_interval_s"))
      p.weights.continuous_sample_interval_s = v->Positive("s");
  }
  if (const auto l = root.Optional("limits")) ReadLimits(*l, &p.limits);
  if (const auto s = root.Optional("start")) p.start = ReadStart(*s);
  const YamlNode scenarios = root.Required("scenarios");
  std::map<std::string, std::string> seen_names;  // name -> field path of its first use
  for (const YamlNode& s : scenarios.Elements(1)) {
    p.scenarios.push_back(ReadDesignScenario(s, root));
    // Reports, validation metrics and the certificate list scenarios by name.
    const std::string& name = p.scenarios.back().scenario.name;
    const auto [first, inserted] = seen_names.emplace(name, s.path());
    if (!inserted) {
      (s.Has("name") ? s.Required("name") : s)
          .Fail("scenario name '" + name + "' is used twice (first by " + first->second +
                "); reports and the certificate tell scenarios apart by name");
    }
  }
  if (const auto b = root.Optional("body")) {
    b->CheckKeys({"mass_kg", "legs_in_stance", "max_sag_m"});
    design::BodyLoad body;
    body.body_mass_kg = b->Required("mass_kg").Positive("kg");
    body.legs_in_stance = b->Required("legs_in_stance").Positive("");
    body.max_sag_m = b->Required("max_sag_m").Positive("m");
    p.body = body;
    // The body section sets the stance force: a scenario that states its
    // own would be silently overridden.
    for (const YamlNode& s : scenarios.Elements(1)) {
      const auto env = s.Optional("environment");
      if (env && env->Has("stance_force_N"))
        env->Required("stance_force_N")
            .Fail(
                "is set by the body section (the body's share, body.mass_kg x 9.81 / "
                "body.legs_in_stance, up at the foot in stance); remove it");
      if (env && env->Has("body_mass_kg"))
        env->Required("body_mass_kg")
            .Fail(
                "is set by the body section (the body's share, body.mass_kg / "
                "body.legs_in_stance, on the hip's slider in stance); remove it");
    }
    design::ApplyBodyLoad(&p);
  }
  if (const auto s = root.Optional("search")) ReadSearch(*s, &p.search);
  if (const auto a = root.Optional("acceptance")) ReadAcceptance(*a, &p.acceptance);
  if (const auto v = root.Optional("validation")) ReadValidation(*v, &p.validation);
  if (const auto v = root.Optional("constant_baseline")) p.constant_baseline = v->Bool();
  if (const auto v = root.Optional("switched_baseline")) p.switched_baseline = v->Bool();
  if (const auto v = root.Optional("export_rate_Hz")) {
    p.export_rate_Hz = v->Positive("Hz");
    // A designed schedule has the gait's period: rate x period rows.
    std::string why;
    if (GainTableRowCount(p.export_rate_Hz, p.gait.period_s, &why) == 0) v->Fail(why);
  }
  if (p.name == "design" && !root.file().empty()) p.name = root.file();
  std::string why;
  if (!p.IsValid(&why)) throw InputError(root.file(), "", why);
  return p;
}

DesignProblem LoadDesignProblemYaml(const std::string& path) {
  return ReadDesignProblem(YamlNode::LoadFile(path));
}

DesignProblem DefaultDesignProblem() {
  return ReadDesignProblem(
      YamlNode::LoadString(DefaultDesignProblemText(), kDefaultDesignProblemName));
}

}  // namespace vic::io
