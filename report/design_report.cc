#include "vic/report/design_report.h"

#include <cmath>
#include <sstream>

#include "vic/format_number.h"
#include "vic/io/json_number.h"

namespace vic::report {
namespace {

std::string Verdicts(const design::Assessment& a) {
  std::ostringstream o;
  int certified = 0, sampled = 0, failing = 0;
  for (const ConditionResult& r : a.results) {
    if (r.verdict == Verdict::kCertified)
      ++certified;
    else if (r.verdict == Verdict::kSampledOk)
      ++sampled;
    else
      ++failing;
  }
  o << certified << " conditions certified for all t";
  if (sampled)
    o << ", " << sampled << " sampled ok (the fast mode: nothing proven between samples)";
  if (failing) o << ", " << failing << " FAILING";
  return o.str();
}

// "[a, b, c]", 4 significant digits.
std::string Triple(const Vector3d& v) {
  return "[" + FormatNumber(v[0], "%.4g") + ", " + FormatNumber(v[1], "%.4g") + ", " +
         FormatNumber(v[2], "%.4g") + "]";
}

std::string Torques(const std::array<double, 3>& tau) {
  auto one = [](double v) { return std::isfinite(v) ? FormatNumber(v, "%.3g") : "none"; };
  return "[" + one(tau[0]) + ", " + one(tau[1]) + ", " + one(tau[2]) + "] N m";
}

// The terms of the objective and the limits, each on its own line.
void PrintScore(std::ostream& o, const ScheduleScore& s) {
  o << "    swing tracking error (RMS, all axes)      " << Millimetres(s.swing_rms_error_m) << "\n"
    << "    stance error along the ground (RMS)       "
    << Millimetres(s.stance_tangential_rms_error_m) << "\n"
    << "    peak contact force                        " << Newtons(s.peak_contact_force_N) << "\n"
    << "    max |tau|                                 " << Torques(s.max_torque_Nm) << "\n"
    << "    objective sqrt(J)                         " << Millimetres(s.objective_m) << "\n";
}

// One set of constant gains, diagonals: the mean of a Fourier schedule
// (`phase` ""), or one phase of a switched one.
void PrintGains(std::ostream& o, const ImpedanceSchedule& g, const std::string& phase) {
  o << "    " << (phase.empty() ? "" : phase + ": ") << "alpha = " << FormatNumber(g.alpha, "%.4g")
    << " 1/s; H" << (phase.empty() ? "0" : "") << " diag = " << Triple(g.H.constant.diagonal())
    << " kg, D" << (phase.empty() ? "0" : "") << " diag = " << Triple(g.D.constant.diagonal())
    << " N s/m, K" << (phase.empty() ? "0" : "") << " diag = " << Triple(g.K.constant.diagonal())
    << " N/m\n";
}

void PrintFamily(std::ostream& o, const design::DesignProblem& problem, const std::string& name,
                 const design::FamilyDesign& f) {
  o << FamilyLabel(name) << " schedule (" << FamilyText(f.family) << ", " << f.decision_variables
    << " decision variables):\n";
  for (const design::StageReport& s : f.stages) {
    o << "    " << s.stage << " (" << s.algorithm << "): " << s.simulations << " simulations";
    if (s.cheap_evaluations) o << ", " << s.cheap_evaluations << " cheap-constraint evaluations";
    o << ", " << Millimetres(s.objective_before_m) << " -> " << Millimetres(s.objective_after_m)
      << ", " << FormatNumber(s.seconds, "%.2f") << " s: " << s.stop_reason << "\n";
  }
  if (!f.feasible) {
    o << "    INFEASIBLE: no schedule of this family within the bounds satisfies every "
         "constraint.\n"
      << "    Binding at the least-violating schedule found:\n";
    for (const std::string& b : f.binding) o << "      - " << b << "\n";
    return;
  }
  const design::Assessment& a = f.assessment;
  o << "    objective " << Millimetres(f.validation_objective_m())
    << " (validation, each scenario's own dt; " << Millimetres(f.design_objective_m)
    << " at the design step)\n";
  PrintScore(o, ScoreOf(name, f));
  if (a.stance_schedule) {
    PrintGains(o, a.schedule, "swing");
    PrintGains(o, *a.stance_schedule, "stance");
  } else {
    PrintGains(o, a.schedule, "");
  }
  if (!Certifiable(f)) {
    o << "    certification: not certifiable (its gains jump at lift-off and touchdown, which "
         "the stability conditions do not allow; docs/theory.md section 10): simulated and "
         "compared only\n";
  } else {
    o << "    certification: " << Verdicts(a);
    if (f.tightening_rounds)
      o << " (after " << f.tightening_rounds << " tightening round"
        << (f.tightening_rounds == 1 ? "" : "s") << ")";
    o << "\n";
  }
  for (const std::string& t : f.tightenings) o << "      - " << t << "\n";
  for (std::size_t i = 0; i < a.validation.runs.size(); ++i) {
    const design::ScenarioRun& r = a.validation.runs[i];
    const std::string scenario = RunName(problem, i);
    o << "    validation run " << i + 1;
    if (!scenario.empty()) o << " '" << scenario << "'";
    o << ": " << (r.ok ? "" : "FAILED, ") << "rms |e| " << Millimetres(r.rms_error_m) << ", max "
      << Millimetres(r.max_error_m) << ", peak contact force " << Newtons(r.peak_contact_force_N)
      << ", max |tau| " << Torques(r.max_torque_Nm) << "\n";
  }
  // The acceptance's remarks: whether the tube covers these runs, ...
  for (const std::string& n : a.notes) o << "    note: " << n << "\n";
  if (!Certifiable(f)) {
    for (const std::string& why : a.reasons) o << "      - " << why << "\n";
  } else if (!f.accepted) {
    o << "    NOT ACCEPTED:\n";
    for (const std::string& why : a.reasons) o << "      - " << why << "\n";
  }
}

std::string Percent(double fraction) { return FormatNumber(100.0 * fraction, "%.1f") + " %"; }

// The price of the certificate: the designed (certified) schedule against
// the switched baseline (not certifiable), under the same limits.
void PrintPriceOfCertificate(std::ostream& o, const ScheduleScore& designed,
                             const ScheduleScore& switched, double ratio) {
  const double d = designed.objective_m, s = switched.objective_m;
  o << "  price of the certificate (designed against switched, which is not certifiable):\n";
  if (!std::isfinite(d) || !std::isfinite(s) || !std::isfinite(ratio)) {
    o << "    not measured: " << (std::isfinite(d) ? "the switched" : "the designed")
      << " schedule has no objective under these limits\n";
    return;
  }
  if (ratio > 1.0) {
    o << "    the certified schedule's objective is " << Millimetres(d - s) << " ("
      << Percent(ratio - 1.0) << ") above the switched one's: that is what the guarantee of "
      << "stability for all t costs here\n";
  } else {
    o << "    none: the certified schedule's objective is " << Millimetres(s - d) << " ("
      << Percent(1.0 - ratio) << ") below the switched one's\n";
  }
  o << "    swing error " << Millimetres(designed.swing_rms_error_m) << " against "
    << Millimetres(switched.swing_rms_error_m) << ", stance error along the ground "
    << Millimetres(designed.stance_tangential_rms_error_m) << " against "
    << Millimetres(switched.stance_tangential_rms_error_m) << ", peak contact force "
    << Newtons(designed.peak_contact_force_N) << " against "
    << Newtons(switched.peak_contact_force_N) << "\n";
}

}  // namespace

std::vector<std::string> DesignSummary::FamilyNames() const {
  std::vector<std::string> names;
  for (const std::string& name : ComparisonScheduleNames()) {
    if (Family(name) != nullptr) names.push_back(name);
  }
  return names;
}

const design::FamilyDesign* DesignSummary::Family(const std::string& name) const {
  if (name == "designed") return &result->designed;
  if (name == "constant") return result->constant ? &*result->constant : nullptr;
  if (name == "switched") return result->switched ? &*result->switched : nullptr;
  return nullptr;
}

std::string FamilyLabel(const std::string& name) {
  if (name == "designed") return "designed variable";
  return "best " + name;
}

std::string FamilyText(const design::ScheduleFamilyOptions& o) {
  std::ostringstream t;
  if (o.switched) {
    t << "one constant set in swing, another in stance, switched at lift-off and touchdown, "
      << design::StructureName(o.structure);
    return t.str();
  }
  t << o.harmonics << " harmonic" << (o.harmonics == 1 ? "" : "s") << ", "
    << design::StructureName(o.structure);
  return t.str();
}

std::string RunName(const design::DesignProblem& problem, std::size_t i) {
  return i < problem.scenarios.size() ? problem.scenarios[i].scenario.name : std::string();
}

std::string Millimetres(double m) {
  return std::isfinite(m) ? FormatNumber(m * 1e3, "%.4f") + " mm" : "none";
}

std::string Newtons(double f) { return std::isfinite(f) ? FormatNumber(f, "%.3g") + " N" : "none"; }

std::string FormatDesignReport(const DesignSummary& s) {
  const design::DesignProblem& p = *s.problem;
  const design::DesignResult& r = *s.result;
  std::ostringstream o;
  o << "problem: " << p.name << " (" << s.source << ")\n"
    << "  leg '" << p.leg.name << "', gait period " << FormatNumber(p.gait.period_s, "%.4g")
    << " s, " << p.scenarios.size() << " scenarios, eps = " << FormatNumber(p.eps, "%.3g")
    << ", seed " << p.search.seed << "\n";
  o << "  limits: peak contact force " << Newtons(p.limits.peak_contact_force_N) << ", max |tau| "
    << Torques(p.limits.max_torque_Nm) << "\n";
  // Baselines first, the designed schedule last, as the search runs them.
  for (const char* name : {"constant", "switched", "designed"}) {
    if (const design::FamilyDesign* f = s.Family(name)) PrintFamily(o, p, name, *f);
  }
  if (r.paper) {
    o << "paper Table 1 schedule: " << (r.paper->accepted() ? "accepted" : "INFEASIBLE") << "\n";
    for (const std::string& why : r.paper->reasons) o << "    - " << why << "\n";
    for (const std::string& note : r.paper->notes) o << "    note: " << note << "\n";
  } else {
    o << "paper Table 1 schedule: not assessed (chosen for the paper's leg and gait, not this "
         "problem's)\n";
  }
  o << "result:\n";
  const design::FamilyDesign* designed = s.Family("designed");
  const design::FamilyDesign* constant = s.Family("constant");
  const design::FamilyDesign* switched = s.Family("switched");
  auto line = [&](const char* what, const std::string& name, const design::FamilyDesign& f) {
    o << "  " << what << Millimetres(ScoreOf(name, f).objective_m) << "  "
      << (!Certifiable(f) ? "not certifiable"
          : f.accepted    ? "certified"
                          : "NOT certified")
      << "\n";
  };
  if (designed && designed->accepted) {
    line("designed variable schedule  ", "designed", *designed);
    if (constant && constant->feasible) line("best constant schedule      ", "constant", *constant);
    if (switched && switched->feasible) line("best switched schedule      ", "switched", *switched);
    if (constant)
      o << "  ratio designed / constant   " << FormatNumber(r.ratio_to_constant, "%.4f") << "\n";
    if (switched)
      o << "  ratio designed / switched   " << FormatNumber(r.ratio_to_switched, "%.4f") << "\n";
    if (switched)
      PrintPriceOfCertificate(o, ScoreOf("designed", *designed), ScoreOf("switched", *switched),
                              r.ratio_to_switched);
  } else {
    o << "  no certified schedule\n";
  }
  o << "  " << r.simulations << " scenario simulations in " << FormatNumber(r.seconds, "%.2f")
    << " s\n";
  for (const std::string& n : r.notes) o << "  note: " << n << "\n";
  return o.str();
}

nlohmann::json DesignReportJson(const DesignSummary& s) {
  const design::DesignResult& r = *s.result;
  auto family = [](const std::string& name, const design::FamilyDesign& f) {
    nlohmann::json stages = nlohmann::json::array();
    for (const design::StageReport& st : f.stages) {
      stages.push_back({{"stage", st.stage},
                        {"algorithm", st.algorithm},
                        {"simulations", st.simulations},
                        {"cheap_evaluations", st.cheap_evaluations},
                        {"objective_before_m", io::FiniteOrNull(st.objective_before_m)},
                        {"objective_after_m", io::FiniteOrNull(st.objective_after_m)},
                        {"seconds", st.seconds},
                        {"stop", st.stop_reason}});
    }
    const nlohmann::json score = ComparisonJson({{ScoreOf(name, f)}, {}, {}, {}})["schedules"][0];
    const bool certifiable = Certifiable(f);
    return nlohmann::json{{"label", FamilyLabel(name)},
                          {"family", FamilyText(f.family)},
                          {"decision_variables", f.decision_variables},
                          {"certifiable", certifiable},
                          {"feasible", f.feasible},
                          {"accepted", f.accepted},
                          {"score", score},
                          {"validation_objective_m",
                           f.accepted || !certifiable ? io::FiniteOrNull(f.validation_objective_m())
                                                      : nlohmann::json(nullptr)},
                          {"design_objective_m", f.feasible ? io::FiniteOrNull(f.design_objective_m)
                                                            : nlohmann::json(nullptr)},
                          {"tightening_rounds", f.tightening_rounds},
                          {"tightenings", f.tightenings},
                          {"design_samples", f.design_samples},
                          {"simulations", f.simulations},
                          {"seconds", f.seconds},
                          {"stages", stages}};
  };
  nlohmann::json j = {{"seed", s.problem->search.seed},
                      {"design_dt_s", s.problem->search.design_dt_s},
                      {"paper_table1", r.paper ? nlohmann::json{{"accepted", r.paper->accepted()},
                                                                {"reasons", r.paper->reasons},
                                                                {"notes", r.paper->notes}}
                                               : nlohmann::json(nullptr)},
                      {"simulations", r.simulations},
                      {"seconds", r.seconds}};
  for (const std::string& name : s.FamilyNames()) j[name] = family(name, *s.Family(name));
  j["ratio_designed_to_constant"] = io::FiniteOrNull(r.ratio_to_constant);
  j["ratio_designed_to_switched"] = io::FiniteOrNull(r.ratio_to_switched);
  return j;
}

DesignComparison ComparisonOf(const DesignSummary& s) {
  DesignComparison c;
  for (const std::string& name : s.FamilyNames())
    c.schedules.push_back(ScoreOf(name, *s.Family(name)));
  c.ratio_designed_to_constant = s.result->ratio_to_constant;
  c.ratio_designed_to_switched = s.result->ratio_to_switched;
  return c;
}

}  // namespace vic::report
