// `vic design`: search a variable gain schedule that satisfies every
// stability condition and Assumption 3 while minimising the simulated
// tracking error (docs/theory.md section 10), accept it through the certifier and a
// validation run, compare it with the best constant schedule, the switched
// baseline (one constant set in swing, another in stance) and the paper's
// Table 1 schedule, and export it.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "design_engines.h"
#include "design_records.h"
#include "vic/designer/designer.h"
#include "vic/designer/pareto.h"
#include "vic/designer/stance_stiffness.h"
#include "vic/format_number.h"
#include "vic/internal_error.h"
#include "vic/io/design_export.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/input_error.h"
#include "vic/io/input_file.h"
#include "vic/io/leg_design_problem.h"
#include "vic/io/leg_provenance.h"
#include "vic/io/ros2_params_yaml.h"
#include "vic/io/schedule_io.h"
#include "vic/limits.h"
#include "vic/output/output_set.h"
#include "vic/report/design_comparison.h"
#include "vic/report/design_html.h"
#include "vic/report/design_pareto.h"
#include "vic/report/design_plots.h"
#include "vic/report/design_report.h"

namespace vic::cli {
namespace {

struct DesignArgs {
  std::string problem_file;  // empty: the built-in default problem
  std::string out = "out/design";
  std::optional<std::uint64_t> seed;
  std::optional<int> threads;
  bool quiet = false;
  bool force = false;
  bool no_plots = false;
  bool allow_uncertified = false;
  std::optional<int> pareto;  // --pareto N: sweep the peak-force limit over N values
  io::Ros2ParamsNames ros2;   // --ros2-node; the leg's joint and frame names
  io::LegDesignRequest leg;   // --leg, --foot, --gait, --body-mass, --legs: no problem file
};

// The problem of --leg, checked against the other arguments.
io::LegDesignProblem LegProblemOf(const DesignArgs& a, const std::string& problem_path) {
  if (!a.problem_file.empty())
    throw io::InputError("", "--leg",
                         "give a problem file or --leg, not both (the problem file names its leg)");
  if (a.leg.foot_link.empty())
    throw io::InputError("", "--foot", "--leg needs --foot, the URDF link of the foot");
  return io::BuildLegDesignProblem(a.leg, problem_path);
}

// Progress on stderr: a line per finished stage; on a terminal, a line
// rewritten in place while a stage runs.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet) : quiet_(quiet), tty_(::isatty(::fileno(stderr)) != 0) {}
  /// Printed before every stage line (the sweep's "pareto 3/8").
  void SetPrefix(std::string prefix) { prefix_ = std::move(prefix); }
  /// A line of its own.
  void Line(const std::string& text) {
    if (!quiet_) std::cerr << (tty_ ? "\r\033[K" : "") << text << "\n";
  }
  void operator()(const design::SearchProgress& p) {
    if (quiet_) return;
    std::ostringstream line;
    line << "  " << prefix_ << "[" << p.label << "] " << p.stage << ": " << p.simulations
         << " simulations, best " << report::Millimetres(p.best_objective_m)
         << (p.feasible ? " (feasible)" : " (no feasible point yet)") << ", "
         << FormatNumber(p.elapsed_s, "%.1f") << " s";
    if (p.stage_done) {
      std::cerr << (tty_ ? "\r\033[K" : "") << line.str() << "\n";
    } else if (tty_) {
      std::cerr << "\r\033[K" << line.str() << std::flush;
    }
  }

 private:
  bool quiet_, tty_;
  std::string prefix_;
};

// "designed 0.4123 mm certified, constant ..., switched ... not certifiable".
std::string PointSummary(const design::ParetoPoint& p) {
  std::string out;
  for (std::size_t i = 0; i < p.scores.size(); ++i) {
    const design::FamilyScore& s = p.scores[i];
    if (!std::isfinite(s.objective_m)) {
      out += (out.empty() ? "" : ", ") + s.name + " infeasible or not measured";
      continue;
    }
    out += (out.empty() ? "" : ", ") + s.name + " swing " +
           report::Millimetres(s.swing_rms_error_m) + " at " +
           report::Newtons(s.peak_contact_force_N) +
           (s.name == "switched" ? " (not certifiable)"
            : s.certified        ? " (certified)"
                                 : " (NOT certified)");
    if (i < p.origins.size() && p.origins[i] != "its own starts") out += " from " + p.origins[i];
  }
  return out;
}

// report.html, staged with the other files: the page shows what they hold
// (the certificate and comparison.json as written, the figures as drawn).
void WriteReportHtml(const output::OutputSet& out, const std::string& html_path,
                     const io::ExportPaths& exports, const design::DesignProblem& problem,
                     const std::string& problem_file, const std::string* problem_text,
                     const std::string& source, const report::DesignSummary& summary,
                     const report::DesignComparison& comparison,
                     std::vector<report::PlotFigure> figures,
                     const std::vector<report::ParetoRow>& pareto,
                     std::chrono::steady_clock::time_point start) {
  report::DesignHtmlInput in;
  in.summary = summary;
  in.comparison = report::ComparisonJson(comparison);
  in.engines = comparison.engines;
  const std::string certificate = out.Staged(exports.certificate_json);
  if (std::filesystem::exists(certificate)) {
    in.certificate = nlohmann::json::parse(
        io::ReadInputFile(certificate, limits::kMaxYamlFileBytes, "JSON"), nullptr, false);
  }
  in.figures = std::move(figures);
  in.pareto = pareto;
  in.leg = problem.leg;
  in.problem_source = source;
  try {
    in.problem_yaml = problem_text ? *problem_text
                      : problem_file.empty()
                          ? io::DefaultDesignProblemText()
                          : io::ReadInputFile(problem_file, limits::kMaxYamlFileBytes, "YAML");
  } catch (const io::InputError& e) {  // a pipe read once already
    in.problem_yaml = std::string("(the problem file cannot be read again: ") + e.what() + ")";
  }
  report::LegSourceOf(source, in.problem_yaml, &in.leg_source, &in.leg_sha256);
  in.run = {report::CommandLine(), ToolVersion(),
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
  report::WriteDesignHtml(out.Staged(html_path), in, false);
}

// The problem of `a` (--leg's, a file's, or the built-in default), with
// the command line's seed and thread count.
design::DesignProblem LoadProblem(const DesignArgs& a,
                                  const std::optional<io::LegDesignProblem>& leg_problem) {
  design::DesignProblem problem = leg_problem ? leg_problem->problem
                                  : a.problem_file.empty()
                                      ? io::DefaultDesignProblem()
                                      : io::LoadDesignProblemYaml(a.problem_file);
  if (a.seed) problem.search.seed = *a.seed;
  if (a.threads) {
    if (*a.threads < 0)
      throw io::InputError("", "--threads", "expected a count >= 0 (0 = all cores)");
    problem.search.threads = *a.threads;
  }
  return problem;
}

// The force limits of the --pareto sweep (empty without it). A bad count or
// a problem without a finite force limit is reported before any work.
std::vector<double> ParetoLimitsOf(const DesignArgs& a, const design::DesignProblem& problem,
                                   const std::string& source) {
  if (!a.pareto) return {};
  if (*a.pareto < design::kMinParetoPoints || *a.pareto > design::kMaxParetoPoints)
    throw io::InputError("", "--pareto",
                         "expected a count of peak-force limits from " +
                             std::to_string(design::kMinParetoPoints) + " to " +
                             std::to_string(design::kMaxParetoPoints) + ", got " +
                             std::to_string(*a.pareto));
  try {
    return design::ParetoForceLimits(problem, *a.pareto);
  } catch (const PreconditionError&) {
    throw;  // a bug, not bad input (vic/internal_error.h)
  } catch (const std::invalid_argument& e) {
    throw io::InputError(source, "", e.what());
  }
}

std::string ProblemPath(const std::string& dir) {
  return (std::filesystem::path(dir) / "problem.yaml").string();
}

// Every file a design can write, in DIR.
struct DesignOutputs {
  io::ExportPaths exports;
  std::string constant_path, report_path, comparison_path, html_path;
  std::string problem_path;  // --leg: the problem built, DIR/problem.yaml
  std::vector<std::string> pareto_paths;
  std::vector<output::OutputFile> files;
  std::size_t export_files = 0;  // files[export_files..]: hashed by the certificate
};

DesignOutputs PlanOutputs(const std::string& dir, bool with_problem) {
  DesignOutputs o;
  o.exports = io::ExportPathsInDirectory(dir);
  o.constant_path = (std::filesystem::path(dir) / "constant_schedule.yaml").string();
  o.report_path = (std::filesystem::path(dir) / "report.txt").string();
  o.comparison_path = report::ComparisonPath(dir);
  o.html_path = report::DesignHtmlPath(dir);
  o.files = o.exports.Outputs({"all"});
  o.export_files = o.files.size();
  o.files.push_back({o.constant_path});
  o.files.push_back({o.comparison_path});
  o.files.push_back({o.report_path});
  o.files.push_back({o.html_path});
  if (with_problem) {
    o.problem_path = ProblemPath(dir);
    o.files.push_back({o.problem_path});
  }
  // Every file a design can write belongs to the set, written this time or
  // not: with --force the set replaces them all (no earlier plot is left).
  for (const std::string& p : report::DesignPlotPaths(dir)) o.files.push_back({p});
  o.pareto_paths = report::ParetoPaths(dir);
  for (const std::string& p : o.pareto_paths) o.files.push_back({p});
  return o;
}

// report.txt: the design report, and the designed stance stiffness against
// the body's share when the problem has a body (theory section 10).
std::string DesignReportText(const design::DesignProblem& problem,
                             const report::DesignSummary& summary, const design::DesignResult& r,
                             const std::optional<io::LegDesignProblem>& leg_problem,
                             const std::string& engines_text) {
  std::string report = report::FormatDesignReport(summary) + engines_text;
  if (problem.body && r.designed.feasible) {
    report += "stance stiffness of the designed schedule:\n";
    for (const std::string& line : design::DescribeStanceStiffness(
             design::StanceStiffnessOf(problem, r.designed.assessment.schedule,
                                       r.designed.assessment.validation.max_body_sag_m)))
      report += "  " + line + "\n";
  }
  if (leg_problem) {
    report += "the problem, derived from the leg (written as problem.yaml):\n";
    for (const std::string& line : leg_problem->derivations) report += "  " + line + "\n";
  }
  return report;
}

// True, with the exit code set and the reason on stderr, if nothing is to
// be written: no feasible design, or one not certified without
// --allow-uncertified.
bool RefuseToWrite(const design::DesignResult& r, bool allow_uncertified) {
  if (!r.designed.feasible) {
    std::cerr << "vic: error: the design problem is infeasible: no schedule within the bounds "
                 "satisfies every constraint. Binding:\n";
    for (const std::string& b : r.designed.binding) std::cerr << "  - " << b << "\n";
    std::cerr << "vic: nothing was written\n";
    ExitCode() = io::kExitViolated;
    return true;
  }
  if (!r.designed.accepted && !allow_uncertified) {
    std::cerr << "vic: error: the designed schedule is NOT CERTIFIED (reasons above); nothing was "
                 "written. --allow-uncertified writes it anyway, marked NOT CERTIFIED.\n";
    ExitCode() = io::kExitViolated;
    return true;
  }
  return false;
}

// The --pareto sweep: one whole design per limit, the same seed and
// budgets; pareto.csv (and its figure, appended to `figures`, unless
// --no-plots) staged in `out`.
std::vector<report::ParetoRow> RunParetoSweep(
    const DesignArgs& a, const design::DesignProblem& problem, const std::vector<double>& limits,
    const DesignOutputs& plan, const output::OutputSet& out, ProgressPrinter* printer,
    std::vector<report::PlotFigure>* figures) {
  printer->Line("vic design: Pareto sweep of the peak contact force limit over " +
                std::to_string(*a.pareto) + " values from " + report::Newtons(limits.front()) +
                " to " + report::Newtons(limits.back()));
  const std::vector<design::ParetoPoint> sweep =
      design::SweepParetoFronts(problem, *a.pareto, [&](const design::ParetoProgress& p) {
        const std::string count =
            "pareto " + std::to_string(p.index + 1) + "/" + std::to_string(p.count);
        if (p.stage) {
          (*printer)(*p.stage);
        } else if (p.done) {
          printer->Line("  " + count + ": limit " + report::Newtons(p.force_limit_N) + ": " +
                        PointSummary(*p.done) + ", " + FormatNumber(p.done->seconds, "%.1f") +
                        " s");
        } else {
          printer->SetPrefix(count + " ");
          printer->Line("  " + count + ": limit " + report::Newtons(p.force_limit_N));
        }
      });
  std::vector<report::ParetoRow> rows = report::ParetoRowsOf(sweep);
  if (a.no_plots) {
    out.Write(plan.pareto_paths[0], report::ParetoCsv(problem.name, rows));
  } else {
    figures->push_back(report::ParetoOutputFigure(problem.name, problem.leg.name, rows));
    report::WriteParetoOutputs(out.StagingFolder(), problem.name, rows, figures->back(), false);
  }
  return rows;
}

// The certificate's entries for the staged files beyond the exports, but
// report.html, which is written last because it embeds certificate.json
// (its verdict, its hashes, the whole file in its data island): a
// certificate cannot hash a page that holds the certificate.
nlohmann::json OtherFileEntries(const DesignOutputs& plan, const output::OutputSet& out) {
  nlohmann::json others = nlohmann::json::object();
  for (std::size_t i = plan.export_files; i < plan.files.size(); ++i) {
    if (plan.files[i].path == plan.html_path) continue;
    const std::string staged = out.Staged(plan.files[i].path);
    if (!std::filesystem::exists(staged)) continue;  // not written (no feasible constant)
    const std::string name = std::filesystem::path(plan.files[i].path).filename().string();
    others[name] =
        io::CertificateFileEntry(name, io::ReadInputFile(staged, limits::kMaxCsvFileBytes, ""));
  }
  return others;
}

void RunDesign(const DesignArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  if (a.leg.urdf_path.empty() &&
      !(a.leg.foot_link.empty() && a.leg.gait_path.empty() && !a.leg.body_mass_kg && !a.leg.legs))
    throw io::InputError("", "--leg", "--foot, --gait, --body-mass and --legs need --leg");
  const std::optional<io::LegDesignProblem> leg_problem =
      a.leg.urdf_path.empty()
          ? std::nullopt
          : std::optional<io::LegDesignProblem>(LegProblemOf(a, ProblemPath(a.out)));
  const std::string source = leg_problem              ? ProblemPath(a.out)
                             : a.problem_file.empty() ? io::kDefaultDesignProblemName
                                                      : a.problem_file;
  const design::DesignProblem problem = LoadProblem(a, leg_problem);
  CheckValidationEngines(problem, source);
  const std::vector<double> pareto_limits = ParetoLimitsOf(a, problem, source);
  const DesignOutputs plan = PlanOutputs(a.out, leg_problem.has_value());
  // Before the search: a clash or an unwritable folder is reported at once,
  // not after it. The files appear together at the end, or not at all.
  output::OutputSet out(plan.files, a.force, "--out");

  if (!a.quiet) std::cerr << "vic design: " << problem.name << " (" << source << ")\n";
  ProgressPrinter printer(a.quiet);
  design::DesignResult r;
  try {
    r = design::Design(problem, [&](const design::SearchProgress& p) { printer(p); });
  } catch (const PreconditionError&) {
    throw;  // a bug, not bad input (vic/internal_error.h)
  } catch (const std::invalid_argument& e) {
    throw io::InputError(a.problem_file.empty() ? source : a.problem_file, "", e.what());
  }
  const report::DesignSummary summary{&problem, source, &r};
  report::DesignComparison comparison = report::ComparisonOf(summary);
  if (problem.validation.mujoco && r.designed.feasible) {
    printer.Line("vic design: the validation runs in MuJoCo (validation.engines)");
    comparison.engines = ValidationInEngines(problem, r);
  }
  const std::string report = DesignReportText(problem, summary, r, leg_problem,
                                              report::FormatEngineComparison(comparison.engines));
  std::cout << report;
  for (const std::string& n : r.designed.assessment.notes) {
    if (n.rfind(design::kNeverTouchesPrefix, 0) == 0) std::cerr << "vic: " << n << "\n";
  }
  if (RefuseToWrite(r, a.allow_uncertified)) return;

  io::ExportRecord record = ExportRecordOf(problem, r.designed.assessment, ToolVersion(),
                                           "vic design (" + source + ")", source);
  record.design = report::DesignReportJson(summary);
  record.certified_for_yaml = io::CertifiedForYaml(problem.leg, problem.gait);
  record.leg_provenance = io::LegProvenanceJson(problem.leg, a.out);
  std::vector<report::PlotFigure> figures;  // drawn as PNGs here, as SVG in report.html
  if (!a.no_plots) {
    // First: gnuplot is the likeliest to fail, and then nothing is written.
    figures = report::DesignFigures(report::DesignPlotInputOf(problem, r));
    report::WriteDesignPlots(out.StagingFolder(), figures, false);
  }
  if (r.constant && r.constant->feasible) {
    io::WriteScheduleYaml(out.Staged(plan.constant_path), r.constant->assessment.schedule, false,
                          "The best constant-gain schedule found by the same search (vic design, " +
                              source + "), for comparison.");
  }
  out.Write(plan.comparison_path, report::ComparisonJson(comparison).dump(2) + "\n");
  out.Write(plan.report_path, report);
  if (leg_problem) out.Write(plan.problem_path, leg_problem->yaml);
  const std::vector<report::ParetoRow> pareto_rows =
      a.pareto ? RunParetoSweep(a, problem, pareto_limits, plan, out, &printer, &figures)
               : std::vector<report::ParetoRow>{};
  // The certificate next, vouching for every other file of the set but
  // report.html (OtherFileEntries).
  io::WriteExports(out, plan.exports, {"all"}, r.designed.assessment.schedule,
                   problem.export_rate_Hz, record, a.ros2, OtherFileEntries(plan, out));
  WriteReportHtml(out, plan.html_path, plan.exports, problem, a.problem_file,
                  leg_problem ? &leg_problem->yaml : nullptr, source, summary, comparison,
                  std::move(figures), pareto_rows, start);
  for (const std::string& w : out.Commit()) std::cout << "wrote " << w << "\n";
  if (!r.designed.accepted) {
    std::cerr << "vic: WARNING: the exported schedule is NOT CERTIFIED; every file says so.\n";
    ExitCode() = io::kExitViolated;
    return;
  }
  ExitCode() = io::kExitOk;
}

}  // namespace

void RegisterDesignCommand(CLI::App& app) {
  auto args = std::make_shared<DesignArgs>();
  CLI::App* cmd = app.add_subcommand(
      "design",
      "Design a variable gain schedule (docs/theory.md section 10): search H(t), D(t), K(t) and "
      "alpha that satisfy every stability condition and Assumption 3 while minimising the "
      "simulated tracking error, "
      "accept it through the certifier of `vic verify` and a validation run, and export it with "
      "the best constant schedule and the paper's Table 1 for comparison. Without a problem file "
      "it runs the built-in default problem (data/default_design.yaml). Writes DIR/schedule.yaml, "
      "gain_table.csv, ros2_params.yaml, gain_table.h, certificate.json, constant_schedule.yaml, "
      "comparison.json, report.txt, report.html (the one page to look at: docs/report.md) and "
      "schedule.png, margins.png, validation.png. Exit codes: 0 "
      "certified and "
      "exported; 1 infeasible or not certified (nothing written unless --allow-uncertified); 2 bad "
      "input or an output that exists without --force.");
  cmd->add_option("problem", args->problem_file,
                  "design problem YAML file (default: the built-in data/default_design.yaml)");
  cmd->add_option("--out", args->out, "output directory")->capture_default_str();
  cmd->add_option("--leg", args->leg.urdf_path,
                  "design for this URDF's leg with no problem file: the default problem scaled "
                  "to the leg by the rules of docs/design.md (each number's derivation in the "
                  "report), written as DIR/problem.yaml to edit and run again");
  cmd->add_option("--foot", args->leg.foot_link, "with --leg: the URDF link of the foot");
  cmd->add_option("--gait", args->leg.gait_path,
                  "with --leg: a gait file to use instead of the scaled gait");
  cmd->add_option("--body-mass", args->leg.body_mass_kg,
                  "with --leg: the body mass the legs carry, kg (default: the URDF's root link "
                  "with the bodies fixed to it; 0 = none)");
  cmd->add_option("--legs", args->leg.legs,
                  "with --leg: the robot's legs (default: the moving joints on the URDF's body)");
  cmd->add_option("--seed", args->seed, "seed of the global stage (default: the problem's, 1)");
  cmd->add_option(
      "--threads", args->threads,
      "worker threads, 0 = all cores (default: the problem's); results do not depend on it");
  cmd->add_flag("--quiet", args->quiet, "no progress on stderr");
  cmd->add_flag("--force", args->force, "overwrite existing output files");
  cmd->add_flag("--no-plots", args->no_plots, "skip the PNG plots");
  AddRos2NodeOption(cmd, &args->ros2.node);
  cmd->add_option("--pareto", args->pareto,
                  "also sweep the peak-contact-force limit over N values (2 to 16) spaced "
                  "geometrically from half to twice the problem's limit, one whole design each "
                  "(about N times the time of one), and write pareto.csv and pareto.png: swing "
                  "tracking error against peak contact force for the designed, constant and "
                  "switched schedules, certified or not (docs/design.md)");
  cmd->add_flag("--allow-uncertified", args->allow_uncertified,
                "write the exports even if the schedule is not certified (every file is marked "
                "NOT CERTIFIED and the exit code is 1)");
  cmd->callback([args] { RunDesign(*args); });
}

}  // namespace vic::cli
