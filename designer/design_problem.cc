#include "vic/designer/design_problem.h"

#include <cmath>

#include "vic/format_number.h"
#include "vic/gain_table.h"
#include "vic/limits.h"

namespace vic::design {
namespace {

bool SameLeg(const LegModel& a, const LegModel& b) {
  if (!SameChain(a, b)) return false;
  for (int i = 0; i < 3; ++i) {
    if (a.joint[i].armature_kgm2 != b.joint[i].armature_kgm2 ||
        a.link[i].mass_kg != b.link[i].mass_kg || a.link[i].com_m != b.link[i].com_m ||
        a.link[i].inertia_kgm2 != b.link[i].inertia_kgm2 ||
        a.torque_limit_Nm[i] != b.torque_limit_Nm[i]) {
      return false;
    }
  }
  return true;
}

bool SameGait(const GaitParameters& a, const GaitParameters& b) {
  return a.period_s == b.period_s && a.swing_s == b.swing_s && a.x_start_m == b.x_start_m &&
         a.x_end_m == b.x_end_m && a.z_stance_m == b.z_stance_m && a.height_m == b.height_m &&
         a.y_m == b.y_m && a.stance == b.stance;
}

// docs/theory.md section 10: with an exact model, exact (or no) contact, continuous unlimited
// control and zero initial error, e = 0 for every schedule.
bool GainsMatter(const sim::Scenario& s) {
  const sim::ControllerOptions& c = s.controller;
  bool limited = false;
  for (double l : s.plant.torque_limit_Nm) limited = limited || std::isfinite(l);
  return !SameLeg(s.plant, s.controller_model) || !c.continuous() || (c.torque_limits && limited) ||
         c.angle_noise_rad > 0.0 || c.rate_noise_rad_per_s > 0.0 ||
         s.integration.initial_position_error_m.norm() > 0.0 ||
         s.integration.initial_velocity_error_m_per_s.norm() > 0.0 ||
         s.environment.kind != sim::EnvironmentKind::kFree;
}

bool CheckRange(const PositiveRange& r, const char* field, const char* unit, std::string* error) {
  if (std::isfinite(r.lower) && std::isfinite(r.upper) && r.lower > 0.0 && r.lower <= r.upper) {
    return true;
  }
  if (error) {
    *error = std::string("bounds.") + field + " = [" + FormatNumber(r.lower) + ", " +
             FormatNumber(r.upper) + "], expected 0 < lower <= upper (finite, in " + unit + ")";
  }
  return false;
}

}  // namespace

const char* StructureName(MatrixStructure s) {
  return s == MatrixStructure::kDiagonal ? "diagonal" : "full";
}

bool ScenarioLimits::any() const {
  bool out = std::isfinite(peak_contact_force_N);
  for (double t : max_torque_Nm) out = out || std::isfinite(t);
  return out;
}

namespace {

// Each gradient method's YAML name and its NLopt algorithm, as reports name it.
struct GradientMethodNames {
  GradientMethod method;
  const char* name;
  const char* algorithm;
};
constexpr GradientMethodNames kGradientMethodNames[] = {
    {GradientMethod::kCcsaq, "ccsaq", "NLopt LD_CCSAQ"},
    {GradientMethod::kSlsqp, "slsqp", "NLopt LD_SLSQP"},
    {GradientMethod::kMma, "mma", "NLopt LD_MMA"},
};

const GradientMethodNames& NamesOf(GradientMethod m) {
  for (const GradientMethodNames& n : kGradientMethodNames) {
    if (n.method == m) return n;
  }
  return kGradientMethodNames[0];
}

}  // namespace

const char* GradientMethodName(GradientMethod m) { return NamesOf(m).name; }

const char* GradientMethodAlgorithm(GradientMethod m) { return NamesOf(m).algorithm; }

bool ParseGradientMethod(const std::string& name, GradientMethod* out) {
  for (const GradientMethodNames& n : kGradientMethodNames) {
    if (name == n.name) {
      *out = n.method;
      return true;
    }
  }
  return false;
}

bool SearchOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = "search." + m;
    return false;
  };
  auto count = [&](const char* field, int v, int max, const char* note) {
    return v >= 0 && v <= max ? true
                              : fail(std::string(field) + " = " + std::to_string(v) +
                                     ", expected 0 to " + std::to_string(max) + note);
  };
  if (!count("gradient_evaluations", gradient_evaluations, kMaxGradientEvaluations, "") ||
      !count("random_starts", random_starts, kMaxRandomStarts, "") ||
      !count("local_evaluations", local_evaluations, kMaxLocalEvaluations, "") ||
      !count("best_point_restarts", best_point_restarts, kMaxBestPointRestarts, "") ||
      !count("screening_evaluations", screening_evaluations, kMaxScreeningEvaluations,
             " (0 = no screening)") ||
      !count("threads", threads, kMaxThreads, " (0 = all cores)"))
    return false;
  if (!(std::isfinite(design_dt_s) && design_dt_s >= 0.0))
    return fail("design_dt_s = " + FormatNumber(design_dt_s) +
                ", expected >= 0 s (0 = each scenario's dt)");
  if (!(std::isfinite(max_seconds) && max_seconds >= 0.0))
    return fail("max_seconds = " + FormatNumber(max_seconds) + ", expected >= 0 s (0 = no limit)");
  return true;
}

bool IsValidFamily(const ScheduleFamilyOptions& family, const DesignBounds& bounds,
                   std::string* error) {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (family.harmonics < 0 || family.harmonics > kMaxFamilyHarmonics)
    return fail("family.harmonics = " + std::to_string(family.harmonics) +
                ", expected 0 (constant) to " + std::to_string(kMaxFamilyHarmonics));
  if (family.structure != MatrixStructure::kDiagonal && family.structure != MatrixStructure::kFull)
    return fail("family.structure: expected diagonal or full");
  if (!CheckRange(bounds.H_kg, "H_kg", "kg", error)) return false;
  if (!CheckRange(bounds.D_N_s_per_m, "D_N_s_per_m", "N s/m", error)) return false;
  if (!CheckRange(bounds.K_N_per_m, "K_N_per_m", "N/m", error)) return false;
  if (!CheckRange(bounds.alpha_per_s, "alpha_per_s", "1/s", error)) return false;
  if (!(bounds.max_relative_harmonic >= 0.0 && bounds.max_relative_harmonic < 1.0))
    return fail("bounds.max_relative_harmonic = " + FormatNumber(bounds.max_relative_harmonic) +
                ", expected 0 <= value < 1");
  if (!(bounds.max_relative_coupling >= 0.0 && bounds.max_relative_coupling < 1.0))
    return fail("bounds.max_relative_coupling = " + FormatNumber(bounds.max_relative_coupling) +
                ", expected 0 <= value < 1");
  return true;
}

double DesignProblem::omega_rad_per_s() const { return 2.0 * M_PI / gait.period_s; }

bool DesignProblem::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  std::string why;
  if (!leg.IsValid(&why)) return fail("leg: " + why);
  if (!gait.IsValid(&why)) return fail("gait: " + why);
  if (!IsValidFamily(family, bounds, error)) return false;
  if (!(std::isfinite(eps) && eps >= 0.0))
    return fail("eps = " + FormatNumber(eps) + ", expected >= 0");
  if (conditions != ConditionSet::kRederived)
    return fail(
        "conditions: only 'rederived' can be designed for; the paper's C4p is a total "
        "time derivative and fails for every periodic schedule (docs/theory.md section 8)");
  if (design_samples < 8 || design_samples > kMaxDesignSamples)
    return fail("design_samples = " + std::to_string(design_samples) + ", expected 8 to " +
                std::to_string(kMaxDesignSamples));
  if (!(std::isfinite(trajectory_step_s) && trajectory_step_s > 0.0 &&
        trajectory_step_s <= gait.period_s))
    return fail("trajectory_step_s = " + FormatNumber(trajectory_step_s) +
                ", expected 0 < step <= the gait period");
  if (!(std::isfinite(weights.stance_weight) && weights.stance_weight >= 0.0))
    return fail("objective.stance_weight = " + FormatNumber(weights.stance_weight) +
                ", expected >= 0");
  // Named as the YAML keys of the objective section (io/design_problem_yaml.cc),
  // so that a message points at the key to fix.
  if (!(std::isfinite(weights.force_error_m2_per_N2) && weights.force_error_m2_per_N2 >= 0.0))
    return fail("objective.force_error_weight_m2_per_N2 = " +
                FormatNumber(weights.force_error_m2_per_N2) + ", expected a finite value >= 0");
  if (!(std::isfinite(weights.contact_force_m2_per_N2) && weights.contact_force_m2_per_N2 >= 0.0))
    return fail("objective.contact_force_weight_m2_per_N2 = " +
                FormatNumber(weights.contact_force_m2_per_N2) + ", expected a finite value >= 0");
  if (!(std::isfinite(weights.effort_m2_per_N2m2) && weights.effort_m2_per_N2m2 >= 0.0))
    return fail("objective.effort_weight_m2_per_N2m2 = " +
                FormatNumber(weights.effort_m2_per_N2m2) + ", expected a finite value >= 0");
  if (!(std::isfinite(weights.continuous_sample_interval_s) &&
        weights.continuous_sample_interval_s > 0.0))
    return fail("objective.continuous_sample_interval_s = " +
                FormatNumber(weights.continuous_sample_interval_s) + ", expected > 0 s");
  for (int i = 0; i < 3; ++i) {
    if (!(limits.max_torque_Nm[i] > 0.0))
      return fail("limits.max_torque_Nm[" + std::to_string(i) +
                  "] = " + FormatNumber(limits.max_torque_Nm[i]) + ", expected > 0 N m (or .inf)");
  }
  if (!(limits.peak_contact_force_N > 0.0))
    return fail("limits.peak_contact_force_N = " + FormatNumber(limits.peak_contact_force_N) +
                ", expected > 0 N (or .inf)");
  if (scenarios.empty()) return fail("scenarios: expected at least one design scenario");
  double total_weight = 0.0;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const DesignScenario& d = scenarios[i];
    const std::string field = "scenarios[" + std::to_string(i) + "]";
    if (!d.scenario.IsValid(&why)) return fail(field + ": " + why);
    if (!(std::isfinite(d.weight) && d.weight >= 0.0))
      return fail(field + ".weight = " + FormatNumber(d.weight) + ", expected >= 0");
    total_weight += d.weight;
    if (!SameLeg(d.scenario.plant, leg))
      return fail(field + ": its plant is not the problem's leg");
    if (!SameGait(d.scenario.gait, gait))
      return fail(field + ": its gait is not the problem's gait");
    if (!GainsMatter(d.scenario))
      return fail(field + " ('" + d.scenario.name +
                  "'): exact controller model, continuous control without limits or noise, no "
                  "contact and no initial error: e = 0 for every schedule, so it cannot rank "
                  "schedules (docs/theory.md section 10). Add mass errors, a control rate, torque "
                  "limits, an "
                  "initial error or contact.");
    // The search's step is bounded like every scenario's own step.
    if (search.design_dt_s > 0.0 &&
        !limits::CheckCount(std::ceil(d.scenario.integration.duration_s / search.design_dt_s),
                            static_cast<double>(limits::kMaxSimulationSteps),
                            "search.design_dt_s = " + FormatNumber(search.design_dt_s) +
                                " s over the duration_s = " +
                                FormatNumber(d.scenario.integration.duration_s) + " s of " + field,
                            "steps", "a step costs a few microseconds", &why))
      return fail(why);
    if (search.design_dt_s > 0.0 && !d.scenario.controller.continuous() &&
        d.scenario.controller.period_s() < search.design_dt_s * (1.0 - 1e-9))
      return fail("search.design_dt_s = " + FormatNumber(search.design_dt_s) +
                  " s is longer than the "
                  "control period of " +
                  field);
  }
  if (!(total_weight > 0.0)) return fail("scenarios: at least one weight must be > 0");
  if (body) {
    const BodyLoad& b = *body;
    if (!(std::isfinite(b.body_mass_kg) && b.body_mass_kg > 0.0))
      return fail("body.mass_kg = " + FormatNumber(b.body_mass_kg) + ", expected > 0 kg");
    if (!(std::isfinite(b.legs_in_stance) && b.legs_in_stance > 0.0))
      return fail("body.legs_in_stance = " + FormatNumber(b.legs_in_stance) + ", expected > 0");
    if (!(std::isfinite(b.max_sag_m) && b.max_sag_m > 0.0))
      return fail("body.max_sag_m = " + FormatNumber(b.max_sag_m) + ", expected > 0 m");
    bool carried = false;
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      const sim::EnvironmentOptions& env = scenarios[i].scenario.environment;
      const std::string field = "scenarios[" + std::to_string(i) + "].environment.";
      if (env.kind == sim::EnvironmentKind::kGround) {
        carried = true;
        if (env.body_mass_kg != b.share_kg())
          return fail(field + "body_mass_kg: expected " + FormatNumber(b.share_kg()) +
                      " kg, the body's share that the body section sets");
      }
      if (env.kind != sim::EnvironmentKind::kStanceForce) continue;
      carried = true;
      if (env.stance_force_N != Vector3d(0.0, 0.0, b.share_N()))
        return fail(field + "stance_force_N: expected (0, 0, " + FormatNumber(b.share_N()) +
                    ") N, the body's share that the body section sets");
    }
    if (!carried)
      return fail(
          "body: no stance-force or ground scenario carries the body's share (docs/theory.md "
          "section 10)");
  } else {
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      if (scenarios[i].scenario.environment.body_mass_kg != 0.0)
        return fail("scenarios[" + std::to_string(i) +
                    "].environment.body_mass_kg: set by the problem's body section, which this "
                    "problem has not (expected 0)");
    }
  }
  if (start) {
    const StartGains& s = *start;
    if (!(s.H_kg > 0.0 && s.D_N_s_per_m > 0.0 && s.K_N_per_m > 0.0 && s.alpha_per_s > 0.0 &&
          std::isfinite(s.H_kg + s.D_N_s_per_m + s.K_N_per_m + s.alpha_per_s)))
      return fail("start: H_kg, D_N_s_per_m, K_N_per_m and alpha_per_s must be finite and > 0");
  }
  if (!search.IsValid(&why)) return fail(why);
  if (acceptance.certifier.initial_intervals < 1 ||
      acceptance.certifier.initial_intervals > limits::kMaxCertifierIntervals)
    return fail("acceptance.certifier_intervals = " +
                std::to_string(acceptance.certifier.initial_intervals) + ", expected 1 to " +
                std::to_string(limits::kMaxCertifierIntervals) + " (src/vic/limits.h)");
  const double tube = acceptance.certifier.tube_radius_m;
  if (!(std::isfinite(tube) && tube >= 0.0 && tube <= 0.1))
    return fail("acceptance.tube_m = " + std::to_string(tube) + ", expected 0 to 0.1 m");
  const double tube_v = acceptance.certifier.tube_velocity_mps;
  if (!(std::isfinite(tube_v) && tube_v >= 0.0 && tube_v <= 10.0))
    return fail("acceptance.tube_velocity_mps = " + std::to_string(tube_v) +
                ", expected 0 to 10 m/s");
  CertifierOptions certifier = acceptance.certifier;
  certifier.eps = eps;
  if (!certifier.IsValid(&why)) return fail("acceptance.certifier: " + why);
  if (acceptance.max_tightening_rounds < 0 ||
      acceptance.max_tightening_rounds > kMaxTighteningRounds)
    return fail(
        "acceptance.max_tightening_rounds = " + std::to_string(acceptance.max_tightening_rounds) +
        ", expected 0 to " + std::to_string(kMaxTighteningRounds));
  if (GainTableRowCount(export_rate_Hz, gait.period_s, &why) == 0)
    return fail("export_rate_Hz: " + why);
  return true;
}

double BodyLoad::share_kg() const { return body_mass_kg / legs_in_stance; }
double BodyLoad::share_N() const { return share_kg() * kGravity_m_per_s2; }

void ApplyBodyLoad(DesignProblem* p) {
  if (!p->body) return;
  for (DesignScenario& d : p->scenarios) {
    sim::EnvironmentOptions& env = d.scenario.environment;
    if (env.kind == sim::EnvironmentKind::kStanceForce)
      env.stance_force_N = Vector3d(0.0, 0.0, p->body->share_N());
    if (env.kind == sim::EnvironmentKind::kGround) env.body_mass_kg = p->body->share_kg();
  }
}

}  // namespace vic::design
