#include "vic/report/design_html.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vic/format_number.h"
#include "vic/io/sha256.h"
#include "vic/output/write_file.h"
#include "vic/report/design_plots.h"
#include "vic/stability_conditions.h"

namespace vic::report {
namespace {

constexpr double kMm = 1000.0;  // mm per m

report::ScheduleKind KindOf(const std::string& name) {
  if (name == "constant") return report::ScheduleKind::kConstant;
  if (name == "switched") return report::ScheduleKind::kSwitched;
  return report::ScheduleKind::kDesigned;
}

// The schedule's name with its line sample: the same colour and dash as in
// every plot.
std::string Named(const std::string& name) {
  return LineSample(report::ScheduleKindStyle(KindOf(name))) + " " + Escape(name);
}

std::string Mm(double m) { return Escape(Num(kMm * m) + " mm"); }

std::string YesNo(bool b, const char* yes = "yes", const char* no = "no") {
  return std::string("<span class=\"") + (b ? "ok\">" : "bad\">") + (b ? yes : no) + "</span>";
}

std::string Diagonal(const Vector3d& v) {
  return Escape(Num(v[0]) + ", " + Num(v[1]) + ", " + Num(v[2]));
}

void VerdictSection(const DesignHtmlInput& in, HtmlPage* page) {
  page->Section("verdict", "Verdict");
  const design::FamilyDesign* designed = in.summary.Family("designed");
  const bool certified = in.certificate.is_object()
                             ? in.certificate.value("certified", false)
                             : designed != nullptr && designed->assessment.accepted();
  if (certified) {
    // Only what was proved is said to hold for all t: a condition checked
    // at samples (the fast mode) is named as such.
    std::vector<std::string> sampled;
    if (designed != nullptr) {
      for (const ConditionResult& r : designed->assessment.results) {
        if (r.verdict == Verdict::kSampledOk) sampled.push_back(ConditionName(r.id));
      }
    }
    std::string holds = "every condition holds for all t";
    if (!sampled.empty()) {
      std::string names;
      for (const std::string& n : sampled) names += (names.empty() ? "" : ", ") + n;
      holds = "every condition holds for all t except " + names +
              ", which hold at every sample (checked at samples only, not between them)";
    }
    page->Raw("<p class=\"verdict ok\">CERTIFIED: " + Escape(holds) +
              ", with margin ε = " + Escape(Num(in.summary.problem->eps)) +
              ", and every validation run stays within its limits</p>");
  } else {
    page->Raw("<p class=\"verdict bad\">NOT CERTIFIED</p>");
    if (designed != nullptr) {
      for (const std::string& r : designed->assessment.reasons) page->Paragraph(r, "bad");
    }
  }
  if (designed != nullptr) {
    std::vector<std::vector<std::string>> rows;
    for (const ConditionResult& r : designed->assessment.results) {
      rows.push_back({Escape(ConditionName(r.id)), Escape(ConditionFormula(r.id)),
                      YesNo(r.verdict == Verdict::kCertified || r.verdict == Verdict::kSampledOk,
                            VerdictName(r.verdict), VerdictName(r.verdict)),
                      Escape(Num(r.eps) + " " + ConditionUnit(r.id))});
    }
    page->Table({"condition", "formula", "verdict", "ε"}, rows,
                "The conditions of the designed schedule");
  }
  std::vector<std::vector<std::string>> files;
  if (in.certificate.is_object() && in.certificate.contains("files")) {
    for (const auto& [key, f] : in.certificate["files"].items()) {
      const std::string file = f.value("file", nlohmann::json()).is_string()
                                   ? f["file"].get<std::string>()
                                   : std::string("(not written)");
      files.push_back({Escape(key), Escape(file),
                       "<span class=\"hash\">" + Escape(f.value("sha256", "")) + "</span>"});
    }
  }
  if (files.empty()) {
    page->Paragraph("No exports were written, so there are no hashes.", "note");
  } else {
    page->Table({"export", "file", "SHA-256"}, files,
                "The exports the certificate vouches for (certificate.json)");
  }
}

// The validation runs in both engines (engine_comparison.h), when run.
void EnginesTable(const std::vector<report::EngineScore>& engines, HtmlPage* page) {
  if (engines.empty()) return;
  std::vector<std::vector<std::string>> rows;
  for (const report::EngineScore& e : engines) {
    const std::string scenario = Escape(e.scenario.empty() ? "all" : e.scenario);
    if (!e.completed) {
      rows.push_back({Named(e.schedule), Escape(report::EngineLabel(e.engine)), scenario,
                      Escape("did not complete: " + e.failure), "", "", "", ""});
      continue;
    }
    rows.push_back({Named(e.schedule), Escape(report::EngineLabel(e.engine)), scenario,
                    Mm(e.swing_rms_error_m), Mm(e.stance_tangential_rms_error_m),
                    Escape(Num(e.peak_contact_force_N) + " N"),
                    Escape(Num(e.observer_rms_error_N) + " N"), Mm(e.objective_m)});
  }
  for (const std::string& engine : report::EngineNames()) {
    const double ratio = report::EngineRatioToConstant(engines, engine);
    if (std::isfinite(ratio)) {
      rows.push_back({"designed / constant", Escape(report::EngineLabel(engine)), "all", "", "", "",
                      "", Escape(Num(ratio))});
    }
  }
  page->Table(
      {"schedule", "engine", "scenario", "swing error, RMS", "stance error along the ground, RMS",
       "peak contact force", "observer error |f − f̂|, RMS", "objective √J"},
      rows,
      "Validation runs in our engine and in MuJoCo: the same schedules, controller and "
      "scenarios (docs/mujoco.md explains the contact models)");
}

void ComparisonSection(const DesignHtmlInput& in, HtmlPage* page) {
  page->Section("comparison", "Comparison: designed, constant and switched schedules");
  std::vector<std::vector<std::string>> rows;
  for (const std::string& name : in.summary.FamilyNames()) {
    const design::FamilyDesign& f = *in.summary.Family(name);
    const report::ScheduleScore s = ScoreOf(name, f);
    rows.push_back({Named(s.name), Escape(FamilyText(f.family)),
                    Certifiable(f) ? YesNo(s.certified) : "not certifiable (gains jump)",
                    Mm(s.objective_m), Mm(s.swing_rms_error_m), Mm(s.stance_tangential_rms_error_m),
                    Escape(Num(s.peak_contact_force_N) + " N"),
                    Escape(Num(s.max_torque_Nm[0]) + ", " + Num(s.max_torque_Nm[1]) + ", " +
                           Num(s.max_torque_Nm[2]) + " N m")});
  }
  page->Table({"schedule", "family", "certified", "objective √J", "swing error, RMS",
               "stance error along the ground, RMS", "peak contact force",
               "max |τ<sub>1</sub>|, |τ<sub>2</sub>|, |τ<sub>3</sub>|"},
              rows, "Scores under the same scenarios, limits and budget");
  // Ratios to 4 decimals, as report.txt prints them: 1.0004 is not "1".
  auto ratio = [](double v) {
    return Escape(std::isfinite(v) ? FormatNumber(v, "%.4f") : std::string("–"));
  };
  const double to_constant = in.summary.result->ratio_to_constant;
  const double to_switched = in.summary.result->ratio_to_switched;
  page->Table({"ratio", "value", "reads"},
              {{"designed / constant objective", ratio(to_constant),
                std::isfinite(to_constant)
                    ? Escape(to_constant < 1.0 ? "the designed schedule tracks better"
                                               : "the constant schedule tracks as well or better")
                    : "not measured"},
               {"designed / switched objective (the price of the certificate)", ratio(to_switched),
                std::isfinite(to_switched)
                    ? Escape(to_switched > 1.0
                                 ? "the certificate costs " + Num(100.0 * (to_switched - 1.0)) +
                                       " % of objective against the switched schedule, which "
                                       "is not certifiable"
                                 : "the certified schedule tracks as well as the switched one "
                                   "or better: the certificate costs nothing")
                    : "not measured"}},
              "Ratios (below 1: the designed schedule is better)");
  EnginesTable(in.engines, page);
}

void GainsSection(const DesignHtmlInput& in, const std::vector<std::string>& svgs, HtmlPage* page) {
  page->Section("gains", "Gains over one gait cycle");
  Figures(svgs.empty() ? svgs : std::vector<std::string>{svgs[0]},
          {"H, D and K per axis (rows H, D, K; columns x, y, z) for every schedule; swing "
           "shaded; on H the band between λmin(Me) and λmax(Me) that Assumption 3 asks H to "
           "stay in."},
          page);
  std::vector<std::vector<std::string>> rows;
  for (const std::string& name : in.summary.FamilyNames()) {
    const design::Assessment& a = in.summary.Family(name)->assessment;
    auto row = [&](const ImpedanceSchedule& g, const std::string& phase) {
      rows.push_back({Named(name), Escape(phase.empty() ? "mean over the cycle" : phase),
                      Escape(Num(g.alpha) + " 1/s"), Diagonal(g.H.constant.diagonal()),
                      Diagonal(g.D.constant.diagonal()), Diagonal(g.K.constant.diagonal())});
    };
    if (a.stance_schedule) {
      row(a.schedule, "swing");
      row(*a.stance_schedule, "stance");
    } else {
      row(a.schedule, "");
    }
  }
  page->Table({"schedule", "gains", "α", "H<sub>11</sub>, H<sub>22</sub>, H<sub>33</sub> (kg)",
               "D (N s/m)", "K (N/m)"},
              rows, "Mean gains (diagonal entries)");
}

void MarginsSection(const DesignHtmlInput& in, const std::vector<std::string>& svgs,
                    HtmlPage* page) {
  page->Section("margins", "Every condition's margin over the cycle");
  Figures(svgs.size() > 1 ? std::vector<std::string>{svgs[1]} : std::vector<std::string>{},
          {"λmin(S(t)) of each condition's matrix over the cycle, on a log scale where it stays "
           "positive so that the margin near ε reads; the required level ε dashed, the worst "
           "instant marked, violated intervals shaded."},
          page);
  const design::FamilyDesign* designed = in.summary.Family("designed");
  if (designed != nullptr) ConditionTable(designed->assessment.results, page);
}

void RunRows(const std::string& who, const design::DesignProblem& problem,
             const design::Assessment& a, std::vector<std::vector<std::string>>* rows) {
  for (std::size_t i = 0; i < a.validation.runs.size(); ++i) {
    const design::ScenarioRun& r = a.validation.runs[i];
    rows->push_back({who, Escape(RunName(problem, i)),
                     r.ok ? YesNo(true, "completed") : Escape(r.failure), Mm(r.rms_error_m),
                     Mm(r.max_error_m), Escape(Num(r.peak_contact_force_N) + " N"),
                     Escape(Num(r.rms_force_error_N) + " N"),
                     Escape(Num(r.max_torque_Nm[0]) + ", " + Num(r.max_torque_Nm[1]) + ", " +
                            Num(r.max_torque_Nm[2]) + " N m")});
  }
}

void ValidationSection(const DesignHtmlInput& in, const std::vector<std::string>& svgs,
                       HtmlPage* page) {
  page->Section("validation", "Validation runs");
  Figures(
      svgs.size() > 2 ? std::vector<std::string>{svgs[2]} : std::vector<std::string>{},
      {std::string("Per scenario: the foot tracking error |e| (each curve labelled with its "
                   "own RMS), the contact force |f| and the observer's estimate |f̂|; swing "
                   "shaded.") +
       (in.summary.result->paper ? " Last: the paper's Table 1 schedule on its own scale." : "")},
      page);
  std::vector<std::vector<std::string>> rows;
  const design::DesignProblem& problem = *in.summary.problem;
  for (const std::string& name : in.summary.FamilyNames())
    RunRows(Named(name), problem, in.summary.Family(name)->assessment, &rows);
  if (in.summary.result->paper) {
    RunRows(LineSample(report::ScheduleKindStyle(report::ScheduleKind::kPaper)) + " paper Table 1",
            problem, *in.summary.result->paper, &rows);
  }
  // The run's RMS is the error the objective counts (stance: along the
  // ground only), not the RMS of the |e| plotted, whose key gives that.
  page->Table({"schedule", "scenario", "run", "counted error, RMS (objective)", "|e| max",
               "peak |f|", "|f − f̂| RMS", "max |τ<sub>i</sub>|"},
              rows, "Every validation run");
}

void ParetoSection(const DesignHtmlInput& in, const std::vector<std::string>& svgs,
                   HtmlPage* page) {
  if (in.pareto.empty()) return;
  page->Section("pareto", "Pareto front over the peak-force limit");
  Figures(svgs.size() > 3 ? std::vector<std::string>{svgs[3]} : std::vector<std::string>{},
          {"Swing tracking error against the measured peak contact force: only computed points, "
           "each labelled with its force limit; filled certified, open not."},
          page);
  std::vector<std::vector<std::string>> rows;
  for (const report::ParetoRow& r : in.pareto) {
    const bool measured = std::isfinite(r.score.objective_m);
    rows.push_back({Escape(Num(r.force_limit_N) + " N"), Named(r.score.name),
                    measured ? YesNo(r.score.certified) : "–",
                    measured ? Mm(r.score.swing_rms_error_m) : "no feasible schedule",
                    Mm(r.score.stance_tangential_rms_error_m),
                    Escape(Num(r.score.peak_contact_force_N) + " N"), Mm(r.score.objective_m)});
  }
  page->Table({"force limit", "schedule", "certified", "swing error, RMS", "stance error, RMS",
               "peak contact force", "objective √J"},
              rows);
}

void LegSection(const DesignHtmlInput& in, HtmlPage* page) {
  page->Section("leg", "The leg");
  const LegModel& leg = in.leg;
  page->Paragraph(leg.name + ", from " + in.leg_source);
  page->Raw("<p>SHA-256 of the source file: <span class=\"hash\">" +
            Escape(in.leg_sha256.empty() ? "(not readable)" : in.leg_sha256) + "</span></p>");
  // The chain as the leg's file or URDF states it (leg_model.h): each joint's
  // origin in its parent link's frame, its axis in its own frame, the link
  // it moves.
  static const char* const kJoint[3] = {"hip roll", "hip pitch", "knee"};
  std::vector<std::vector<std::string>> rows;
  double total_mass_kg = 0.0;
  for (int i = 0; i < 3; ++i) {
    const JointModel& j = leg.joint[i];
    const LinkInertia& l = leg.link[i];
    total_mass_kg += l.mass_kg;
    std::string origin = Diagonal(j.origin_xyz_m);
    if (!j.origin_rpy_rad.isZero()) origin += ", rpy " + Diagonal(j.origin_rpy_rad) + " rad";
    rows.push_back({Escape(std::to_string(i + 1) + ", " + (j.name.empty() ? kJoint[i] : j.name)),
                    origin, Diagonal(j.axis), Escape(Num(j.armature_kgm2)),
                    Escape(Num(l.mass_kg) + " kg"), Diagonal(l.com_m),
                    Diagonal(l.inertia_kgm2.diagonal()),
                    Escape(Num(leg.torque_limit_Nm[i]) + " N m")});
  }
  page->Table(
      {"joint", "origin (m, parent link frame)", "axis (joint frame)", "armature (kg m²)",
       "link mass", "centre of mass (m, link frame)", "inertia diagonal (kg m²)", "torque limit"},
      rows, "The chain, hip to foot");
  page->Paragraph("foot point " + Num(leg.foot_m[0]) + ", " + Num(leg.foot_m[1]) + ", " +
                  Num(leg.foot_m[2]) + " m in link 3's frame; total mass of the three links " +
                  Num(total_mass_kg) + " kg" +
                  (leg.chain.paper ? " (the paper's chain)" : " (a general three-joint chain)"));
}

nlohmann::json PageData(const DesignHtmlInput& in) {
  nlohmann::json pareto = nlohmann::json::array();
  for (const report::ParetoRow& r : in.pareto) {
    nlohmann::json row = report::ComparisonJson({{r.score}, NAN, NAN, {}})["schedules"][0];
    row["force_limit_N"] = r.force_limit_N;
    pareto.push_back(row);
  }
  return {{"format", "vic-design-report"},
          {"format_version", 1},
          {"comparison", in.comparison},
          {"certificate", in.certificate},
          {"design", report::DesignReportJson(in.summary)},
          {"pareto", pareto},
          {"leg", {{"name", in.leg.name}, {"source", in.leg_source}, {"sha256", in.leg_sha256}}},
          {"problem", {{"source", in.problem_source}, {"sha256", io::Sha256Hex(in.problem_yaml)}}},
          {"run",
           {{"command_line", in.run.command_line},
            {"tool", in.run.tool},
            {"seconds", in.run.seconds}}}};
}

}  // namespace

std::string DesignHtmlPath(const std::string& dir) {
  return (std::filesystem::path(dir) / "report.html").string();
}

void LegSourceOf(const std::string& source, const std::string& yaml, std::string* leg_source,
                 std::string* sha256) {
  *leg_source = source;
  *sha256 = io::Sha256Hex(yaml);
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception&) {
    return;  // the problem was read already: this does not happen
  }
  if (!root.IsMap() || !root["leg"] || !root["leg"].IsScalar()) return;
  const std::filesystem::path path =
      std::filesystem::path(source).parent_path() / root["leg"].as<std::string>();
  *leg_source = path.string();
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  *sha256 = in ? io::Sha256Hex(bytes.str()) : std::string();
}

HtmlPage DesignHtml(const DesignHtmlInput& in, const std::vector<std::string>& svgs) {
  const design::DesignProblem& problem = *in.summary.problem;
  HtmlPage page("vic design: " + problem.name);
  page.Paragraph("Leg " + problem.leg.name + " · problem " + in.problem_source + " · seed " +
                     std::to_string(problem.search.seed),
                 "note");
  VerdictSection(in, &page);
  ComparisonSection(in, &page);
  GainsSection(in, svgs, &page);
  MarginsSection(in, svgs, &page);
  ValidationSection(in, svgs, &page);
  ParetoSection(in, svgs, &page);
  LegSection(in, &page);
  page.Section("problem", "The problem");
  page.Raw("<p>From " + Escape(in.problem_source) + ", SHA-256 <span class=\"hash\">" +
           Escape(io::Sha256Hex(in.problem_yaml)) + "</span></p>");
  page.Details("The design problem (YAML)", in.problem_yaml);
  RunInfoSection(in.run, &page);
  page.Data(PageData(in));
  return page;
}

void WriteDesignHtml(const std::string& path, const DesignHtmlInput& in, bool overwrite) {
  output::CheckWritable(path, overwrite);
  WritePage(path, DesignHtml(in, InlineFigures(in.figures, path)), overwrite);
}

}  // namespace vic::report
