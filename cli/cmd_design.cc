// `vic design`: search a variable gain schedule that satisfies every
// stability condition and Assumption 3 while minimising the simulated
// tracking error (SPEC 10), accept it through the certifier and a
// validation run, compare it with the best constant schedule and the
// paper's Table 1 schedule, and export it.
#include <unistd.h>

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
#include "vic/designer/designer.h"
#include "vic/io/atomic_file.h"
#include "vic/io/design_export.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/input_error.h"
#include "vic/io/schedule_io.h"

#ifndef VIC_VERSION
#define VIC_VERSION "unknown"
#endif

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
};

std::string Fmt(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

std::string Mm(double m) { return std::isfinite(m) ? Fmt("%.4f", m * 1e3) + " mm" : "none"; }

// Progress on stderr: a line per finished stage; on a terminal, a line
// rewritten in place while a stage runs.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet) : quiet_(quiet), tty_(::isatty(::fileno(stderr)) != 0) {}
  void operator()(const design::SearchProgress& p) {
    if (quiet_) return;
    std::ostringstream line;
    line << "  [" << p.label << "] " << p.stage << ": " << p.simulations << " simulations, best "
         << Mm(p.best_objective_m) << (p.feasible ? " (feasible)" : " (no feasible point yet)")
         << ", " << Fmt("%.1f", p.elapsed_s) << " s";
    if (p.stage_done) {
      std::cerr << (tty_ ? "\r\033[K" : "") << line.str() << "\n";
    } else if (tty_) {
      std::cerr << "\r\033[K" << line.str() << std::flush;
    }
  }

 private:
  bool quiet_, tty_;
};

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
  o << certified << " conditions certified for all t, " << sampled << " sampled ok";
  if (failing) o << ", " << failing << " FAILING";
  return o.str();
}

void PrintFamily(std::ostream& o, const design::FamilyDesign& f) {
  o << f.label << " schedule (" << f.family.harmonics << " harmonic"
    << (f.family.harmonics == 1 ? "" : "s") << ", " << design::StructureName(f.family.structure)
    << ", " << f.decision_variables << " decision variables):\n";
  for (const design::StageReport& s : f.stages) {
    o << "    " << s.stage << " (" << s.algorithm << "): " << s.simulations << " simulations";
    if (s.cheap_rejections) o << ", " << s.cheap_rejections << " rejected without one";
    o << ", " << Mm(s.objective_before_m) << " -> " << Mm(s.objective_after_m) << ", "
      << Fmt("%.2f", s.seconds) << " s: " << s.stop_reason << "\n";
  }
  if (!f.feasible) {
    o << "    INFEASIBLE: no schedule of this family within the bounds satisfies every "
         "constraint.\n"
      << "    Binding at the least-violating schedule found:\n";
    for (const std::string& b : f.binding) o << "      - " << b << "\n";
    return;
  }
  const ImpedanceSchedule& s = f.assessment.schedule;
  o << "    objective " << Mm(f.validation_objective_m())
    << " (validation, each scenario's own dt; " << Mm(f.design_objective_m)
    << " at the design step)\n"
    << "    alpha = " << Fmt("%.4g", s.alpha) << " 1/s; H0 diag = ["
    << Fmt("%.4g", s.H.constant(0, 0)) << ", " << Fmt("%.4g", s.H.constant(1, 1)) << ", "
    << Fmt("%.4g", s.H.constant(2, 2)) << "] kg, D0 diag = [" << Fmt("%.4g", s.D.constant(0, 0))
    << ", " << Fmt("%.4g", s.D.constant(1, 1)) << ", " << Fmt("%.4g", s.D.constant(2, 2))
    << "] N s/m, K0 diag = [" << Fmt("%.4g", s.K.constant(0, 0)) << ", "
    << Fmt("%.4g", s.K.constant(1, 1)) << ", " << Fmt("%.4g", s.K.constant(2, 2)) << "] N/m\n";
  o << "    certification: " << Verdicts(f.assessment);
  if (f.tightening_rounds)
    o << " (after " << f.tightening_rounds << " tightening round"
      << (f.tightening_rounds == 1 ? "" : "s") << ")";
  o << "\n";
  for (std::size_t i = 0; i < f.assessment.validation.runs.size(); ++i) {
    const design::ScenarioRun& r = f.assessment.validation.runs[i];
    o << "    validation run " << i + 1 << ": " << (r.ok ? "" : "FAILED, ") << "rms |e| "
      << Mm(r.rms_error_m) << ", max " << Mm(r.max_error_m) << ", peak contact force "
      << Fmt("%.3g", r.peak_contact_force_N) << " N, max |tau| [" << Fmt("%.3g", r.max_torque_Nm[0])
      << ", " << Fmt("%.3g", r.max_torque_Nm[1]) << ", " << Fmt("%.3g", r.max_torque_Nm[2])
      << "] N m\n";
  }
  if (!f.accepted) {
    o << "    NOT ACCEPTED:\n";
    for (const std::string& why : f.assessment.reasons) o << "      - " << why << "\n";
  }
}

std::string Report(const design::DesignProblem& problem, const std::string& source,
                   const design::DesignResult& r) {
  std::ostringstream o;
  o << "problem: " << problem.name << " (" << source << ")\n"
    << "  leg '" << problem.leg.name << "', gait period " << Fmt("%.4g", problem.gait.period_s)
    << " s, " << problem.scenarios.size() << " scenarios, eps = " << Fmt("%.3g", problem.eps)
    << ", seed " << problem.search.seed << "\n";
  if (r.constant) PrintFamily(o, *r.constant);
  PrintFamily(o, r.variable);
  o << "paper Table 1 schedule: " << (r.paper.accepted() ? "accepted" : "INFEASIBLE") << "\n";
  for (const std::string& why : r.paper.reasons) o << "    - " << why << "\n";
  for (const std::string& note : r.paper.notes) o << "    note: " << note << "\n";
  o << "result:\n";
  if (r.constant && r.constant->accepted && r.variable.accepted) {
    o << "  designed variable schedule  " << Mm(r.variable.validation_objective_m())
      << "  certified\n"
      << "  best constant schedule      " << Mm(r.constant->validation_objective_m())
      << "  certified\n"
      << "  ratio variable / constant   " << Fmt("%.4f", r.ratio) << "\n";
  } else if (r.variable.accepted) {
    o << "  designed schedule " << Mm(r.variable.validation_objective_m()) << "  certified\n";
  } else {
    o << "  no certified schedule\n";
  }
  o << "  " << r.simulations << " scenario simulations in " << Fmt("%.2f", r.seconds) << " s\n";
  for (const std::string& n : r.notes) o << "  note: " << n << "\n";
  return o.str();
}

nlohmann::json DesignJson(const design::DesignProblem& problem, const design::DesignResult& r) {
  auto family = [](const design::FamilyDesign& f) {
    nlohmann::json stages = nlohmann::json::array();
    for (const design::StageReport& s : f.stages) {
      stages.push_back({{"stage", s.stage},
                        {"algorithm", s.algorithm},
                        {"simulations", s.simulations},
                        {"cheap_rejections", s.cheap_rejections},
                        {"objective_before_m", std::isfinite(s.objective_before_m)
                                                   ? nlohmann::json(s.objective_before_m)
                                                   : nlohmann::json(nullptr)},
                        {"objective_after_m", std::isfinite(s.objective_after_m)
                                                  ? nlohmann::json(s.objective_after_m)
                                                  : nlohmann::json(nullptr)},
                        {"seconds", s.seconds},
                        {"stop", s.stop_reason}});
    }
    return nlohmann::json{
        {"harmonics", f.family.harmonics},
        {"structure", design::StructureName(f.family.structure)},
        {"decision_variables", f.decision_variables},
        {"accepted", f.accepted},
        {"validation_objective_m",
         f.accepted ? nlohmann::json(f.validation_objective_m()) : nlohmann::json(nullptr)},
        {"design_objective_m",
         f.feasible ? nlohmann::json(f.design_objective_m) : nlohmann::json(nullptr)},
        {"tightening_rounds", f.tightening_rounds},
        {"design_samples", f.design_samples},
        {"simulations", f.simulations},
        {"seconds", f.seconds},
        {"stages", stages}};
  };
  nlohmann::json j = {
      {"seed", problem.search.seed},
      {"design_dt_s", problem.search.design_dt_s},
      {"variable", family(r.variable)},
      {"paper_table1",
       {{"accepted", r.paper.accepted()}, {"reasons", r.paper.reasons}, {"notes", r.paper.notes}}},
      {"simulations", r.simulations},
      {"seconds", r.seconds}};
  if (r.constant) {
    j["constant"] = family(*r.constant);
    j["ratio_variable_over_constant"] =
        std::isfinite(r.ratio) ? nlohmann::json(r.ratio) : nlohmann::json(nullptr);
  }
  return j;
}

void RunDesign(const DesignArgs& a) {
  const std::string source =
      a.problem_file.empty() ? io::kDefaultDesignProblemName : a.problem_file;
  design::DesignProblem problem = a.problem_file.empty()
                                      ? io::DefaultDesignProblem()
                                      : io::LoadDesignProblemYaml(a.problem_file);
  if (a.seed) problem.search.seed = *a.seed;
  if (a.threads) {
    if (*a.threads < 0)
      throw io::InputError("", "--threads", "expected a count >= 0 (0 = all cores)");
    problem.search.threads = *a.threads;
  }
  const io::ExportPaths exports = io::ExportPathsInDirectory(a.out);
  const std::string constant_path =
      (std::filesystem::path(a.out) / "constant_schedule.yaml").string();
  const std::string report_path = (std::filesystem::path(a.out) / "report.txt").string();
  std::vector<std::string> outputs = exports.Selected({"all"});
  outputs.push_back(constant_path);
  outputs.push_back(report_path);
  if (!a.no_plots) {
    for (const std::string& p : io::DesignPlotPaths(a.out)) outputs.push_back(p);
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec)
    throw io::InputError(a.out, "--out", "cannot create the output directory: " + ec.message());
  // Before the search: a clash is reported at once, not after it.
  for (const std::string& p : outputs) io::CheckWritable(p, a.force);

  if (!a.quiet) std::cerr << "vic design: " << problem.name << " (" << source << ")\n";
  ProgressPrinter printer(a.quiet);
  design::DesignResult r;
  try {
    r = design::Design(problem, [&](const design::SearchProgress& p) { printer(p); });
  } catch (const std::invalid_argument& e) {
    throw io::InputError(a.problem_file.empty() ? source : a.problem_file, "", e.what());
  }
  const std::string report = Report(problem, source, r);
  std::cout << report;

  if (!r.variable.feasible) {
    std::cerr << "vic: error: the design problem is infeasible: no schedule within the bounds "
                 "satisfies every constraint. Binding:\n";
    for (const std::string& b : r.variable.binding) std::cerr << "  - " << b << "\n";
    std::cerr << "vic: nothing was written\n";
    ExitCode() = kViolated;
    return;
  }
  const bool accepted = r.variable.accepted;
  if (!accepted && !a.allow_uncertified) {
    std::cerr << "vic: error: the designed schedule is NOT CERTIFIED (reasons above); nothing was "
                 "written. --allow-uncertified writes it anyway, marked NOT CERTIFIED.\n";
    ExitCode() = kViolated;
    return;
  }
  std::vector<sim::Scenario> scenarios;
  for (const design::DesignScenario& d : problem.scenarios) scenarios.push_back(d.scenario);
  io::ExportRecord record = io::MakeExportRecord(problem, r.variable.assessment, scenarios,
                                                 std::string("vic ") + VIC_VERSION,
                                                 "vic design (" + source + ")", source);
  record.design = DesignJson(problem, r);
  std::vector<std::string> written;
  if (!a.no_plots) {
    // First: gnuplot is the likeliest to fail, and then nothing else is written.
    io::WriteDesignPlots(a.out, problem, r, a.force);
    for (const std::string& p : io::DesignPlotPaths(a.out)) written.push_back(p);
  }
  for (const std::string& w : io::WriteExports(exports, {"all"}, r.variable.assessment.schedule,
                                               problem.export_rate_Hz, record, a.force)) {
    written.push_back(w);
  }
  if (r.constant && r.constant->feasible) {
    io::WriteScheduleYaml(constant_path, r.constant->assessment.schedule, a.force,
                          "The best constant-gain schedule found by the same search (vic design, " +
                              source + "), for comparison.");
    written.push_back(constant_path);
  }
  io::WriteFileAtomically(report_path, report, a.force);
  written.push_back(report_path);
  for (const std::string& w : written) std::cout << "wrote " << w << "\n";
  if (!accepted) {
    std::cerr << "vic: WARNING: the exported schedule is NOT CERTIFIED; every file says so.\n";
    ExitCode() = kViolated;
    return;
  }
  ExitCode() = kOk;
}

}  // namespace

void RegisterDesignCommand(CLI::App& app) {
  auto args = std::make_shared<DesignArgs>();
  CLI::App* cmd = app.add_subcommand(
      "design",
      "Design a variable gain schedule (SPEC 10): search H(t), D(t), K(t) and alpha that satisfy "
      "every stability condition and Assumption 3 while minimising the simulated tracking error, "
      "accept it through the certifier of `vic verify` and a validation run, and export it with "
      "the best constant schedule and the paper's Table 1 for comparison. Without a problem file "
      "it runs the built-in default problem (data/default_design.yaml). Writes DIR/schedule.yaml, "
      "gain_table.csv, robot_params.yaml, gain_table.h, certificate.json, constant_schedule.yaml, "
      "report.txt and schedule.png, margins.png, validation.png. Exit codes: 0 certified and "
      "exported; 1 infeasible or not certified (nothing written unless --allow-uncertified); 2 bad "
      "input or an output that exists without --force.");
  cmd->add_option("problem", args->problem_file,
                  "design problem YAML file (default: the built-in data/default_design.yaml)");
  cmd->add_option("--out", args->out, "output directory")->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the global stage (default: the problem's, 1)");
  cmd->add_option(
      "--threads", args->threads,
      "worker threads, 0 = all cores (default: the problem's); results do not depend on it");
  cmd->add_flag("--quiet", args->quiet, "no progress on stderr");
  cmd->add_flag("--force", args->force, "overwrite existing output files");
  cmd->add_flag("--no-plots", args->no_plots, "skip the PNG plots");
  cmd->add_flag("--allow-uncertified", args->allow_uncertified,
                "write the exports even if the schedule is not certified (every file is marked "
                "NOT CERTIFIED and the exit code is 1)");
  cmd->callback([args] { RunDesign(*args); });
}

}  // namespace vic::cli
