// `vic verify`: is this gain schedule stable, and if not, where does it
// break? Certifies the conditions of docs/theory.md section 8 over a period (docs/theory.md section
// 9) and samples Assumption 3 and Theorem 1 along the desired gait.
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "commands.h"
#include "vic/certifier.h"
#include "vic/format_number.h"
#include "vic/gain_table.h"
#include "vic/gait.h"
#include "vic/io/certificate_check.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/exit_codes.h"
#include "vic/io/input_error.h"
#include "vic/io/leg_yaml.h"
#include "vic/io/scenario_yaml.h"
#include "vic/io/schedule_io.h"
#include "vic/leg_model.h"
#include "vic/limits.h"
#include "vic/output/output_set.h"
#include "vic/report/verify_html.h"
#include "vic/report/verify_report.h"
#include "vic/schedule.h"
#include "vic/stability_conditions.h"
#include "vic/verify.h"

namespace vic::cli {
namespace {

struct VerifyArgs {
  std::string schedule_file;  // empty: the paper's schedule (or --table)
  std::string table_file;
  std::optional<double> alpha;
  std::string conditions = ConditionSetName(ConditionSet::kRederived);
  double eps = 0.0;
  std::string leg_file;
  std::string foot_link;  // the foot link of a URDF --leg
  std::string gait_file;
  std::string problem_file;     // a design problem's leg and gait instead
  double observer_gain = 0.01;  // X = x I, s/kg (docs/theory.md section 6 default)
  double horizon_s = 0.0;
  int harmonics = -1;
  bool json = false;
  std::string plot_file;
  std::string report_file;  // --report F.html
  bool force = false;
  bool quiet = false;    // no progress on stderr
  bool exact = false;    // the exact path for every schedule condition
  bool sampled = false;  // the fast mode: Assumption 3 and Theorem 1 sampled
  double tube_m = 0.0;   // the tube's radius, m
  double tube_velocity_mps = 0.0;
  std::string certificate_file;  // re-check an exported certificate instead
};

void CheckArgs(const VerifyArgs& a) {
  if (!a.schedule_file.empty() && !a.table_file.empty()) {
    throw io::InputError("", "--table", "give a schedule file or --table, not both");
  }
  if (a.alpha && a.table_file.empty()) {
    throw io::InputError("", "--alpha",
                         "applies to a gain table only (--table); a schedule file states alpha");
  }
  if (a.alpha && !std::isfinite(*a.alpha)) {
    throw io::InputError("", "--alpha", "expected a finite number in 1/s");
  }
  if (!(std::isfinite(a.eps) && a.eps >= 0.0)) {
    throw io::InputError("", "--eps",
                         "expected a finite number >= 0, got " + std::to_string(a.eps));
  }
  if (!(std::isfinite(a.horizon_s) && a.horizon_s >= 0.0)) {
    throw io::InputError(
        "", "--horizon",
        "expected a finite number >= 0 in s (0 = one period), got " + std::to_string(a.horizon_s));
  }
  if (!(std::isfinite(a.observer_gain) && a.observer_gain > 0.0)) {
    throw io::InputError(
        "", "--X",
        "expected a finite number > 0 in s/kg (X = x I), got " + std::to_string(a.observer_gain));
  }
  if (a.harmonics < -1 || a.harmonics > limits::kMaxFitHarmonics) {
    throw io::InputError("", "--harmonics",
                         "expected -1 (automatic) or a count 0 .. " +
                             std::to_string(limits::kMaxFitHarmonics) +
                             " (src/vic/limits.h), got " + std::to_string(a.harmonics));
  }
  if (a.harmonics != -1 && a.table_file.empty()) {
    throw io::InputError("", "--harmonics",
                         "applies to a gain table only (--table); a schedule file states its "
                         "harmonics");
  }
  if (!a.problem_file.empty() && (!a.leg_file.empty() || !a.gait_file.empty())) {
    throw io::InputError("", "--problem",
                         "takes the leg and gait from the design problem: give "
                         "--problem or --leg/--gait, not both");
  }
  if (!a.certificate_file.empty() && (!a.schedule_file.empty() || !a.table_file.empty() ||
                                      !a.plot_file.empty() || !a.report_file.empty() || a.json)) {
    throw io::InputError("", "--certificate",
                         "re-checks the files beside the certificate: give no schedule, "
                         "--table, --plot, --report or --json with it");
  }
}

// `vic verify --certificate FILE`: exit 0 only if everything agrees.
void RunCertificateRecheck(const VerifyArgs& args) {
  const io::CertificateRecheck r = io::RecheckCertificate(args.certificate_file, ExactOptions{});
  std::cout << io::FormatCertificateRecheck(args.certificate_file, r);
  ExitCode() = r.passes() ? io::kExitOk : io::kExitViolated;
}

// The files of --plot and --report, opened before the work: a clash or an
// unwritable folder is reported at once. A plot and a report in one folder
// are one set (output_set.h).
struct VerifyOutputs {
  std::optional<output::OutputSet> plot, own_html;
  output::OutputSet* html = nullptr;  // the report's set: own_html, or plot's

  explicit VerifyOutputs(const VerifyArgs& args) {
    const bool together =
        !args.plot_file.empty() && !args.report_file.empty() &&
        output::OutputFolder(args.plot_file) == output::OutputFolder(args.report_file);
    if (!args.plot_file.empty()) {
      std::vector<output::OutputFile> files = {{args.plot_file}};
      if (together) files.push_back({args.report_file});
      plot.emplace(files, args.force, "--plot");
    }
    if (!args.report_file.empty() && !together)
      own_html.emplace(std::vector<output::OutputFile>{{args.report_file}}, args.force, "--report");
    html = together ? &*plot : own_html ? &*own_html : nullptr;
  }
  VerifyOutputs(const VerifyOutputs&) = delete;
  VerifyOutputs& operator=(const VerifyOutputs&) = delete;
};

// The schedule to verify, and what came with it: the leg and gait a
// schedule file was certified for, a gain table's rows and fit.
struct ScheduleToVerify {
  std::optional<LegModel> carried_leg;  // the schedule's certified_for
  std::optional<GaitParameters> carried_gait;
  GainTable table;  // a gain table's rows and fit, for its own verdict
  GainTableFit table_fit;
};

// The gain table's summary for the report.
io::TableSummary TableSummaryOf(const std::string& path, const io::GainTableFile& file,
                                const GainTableFit& fit, const GainTableFitOptions& fit_options) {
  io::TableSummary t;
  t.file = path;
  t.rows_read = file.rows_read;
  t.closing_row_dropped = file.closing_row_dropped;
  t.period_s = file.table.period_s;
  t.period_from_header = file.period_from_header;
  t.alpha_from_header = file.alpha_from_header;
  t.harmonics = fit.harmonics;
  t.harmonic_cap = fit.harmonic_cap;
  t.tolerance_met = fit.tolerance_met;
  t.relative_tolerance = fit_options.relative_tolerance;
  t.residual = fit.residual;
  t.largest_gap_s = fit.largest_gap_s;
  t.covers_period = fit.covers_period;
  return t;
}

// --table (fitted), the schedule file, or the paper's schedule, into `in`.
ScheduleToVerify ReadScheduleToVerify(const VerifyArgs& args, io::VerifyInputs* in) {
  ScheduleToVerify read;
  if (!args.table_file.empty()) {
    const io::GainTableFile file = [&] {
      try {
        return io::LoadGainTableCsv(args.table_file, args.alpha);
      } catch (const io::InputError& e) {
        if (args.alpha || e.field() != "alpha") throw;
        throw io::InputError(e.file(), e.field(), e.message() + " or pass --alpha A");
      }
    }();
    GainTableFitOptions fit_options;
    fit_options.harmonics = args.harmonics;
    GainTableFit fit;
    std::string why;
    if (!FitGainTable(file.table, fit_options, &fit, &why)) {
      throw io::InputError(args.table_file, "", why);
    }
    in->schedule = fit.schedule;
    in->schedule_source = args.table_file + " (gain table, fitted)";
    in->table = TableSummaryOf(args.table_file, file, fit, fit_options);
    read.table = file.table;
    read.table_fit = fit;
  } else if (!args.schedule_file.empty()) {
    const io::ScheduleFile file = io::LoadScheduleFile(args.schedule_file);
    in->schedule = file.schedule;
    in->schedule_source = args.schedule_file;
    read.carried_leg = file.leg;
    read.carried_gait = file.gait;
  } else {
    in->schedule = PaperSchedule();
    in->schedule_source = "built-in: the paper's Table 1 schedule (as data/paper_schedule.yaml)";
  }
  return read;
}

// The verify options of the command line, checked against `s`.
VerifyOptions VerifyOptionsOf(const VerifyArgs& args, ConditionSet set,
                              const ImpedanceSchedule& s) {
  VerifyOptions options;
  options.conditions = set;
  options.certifier.eps = args.eps;
  options.certifier.horizon_s = args.horizon_s;
  options.certifier.certify_trajectory = !args.sampled;
  options.certifier.tube_radius_m = args.tube_m;
  options.certifier.tube_velocity_mps = args.tube_velocity_mps;
  if ((args.tube_m > 0.0 || args.tube_velocity_mps > 0.0) && args.sampled) {
    throw io::InputError("", "--tube",
                         "a tube is certified for all t, not sampled: drop --sampled");
  }
  if (args.exact) {
    options.exact.use = ExactUse::kAlways;
    if (args.horizon_s > 0.0 && args.horizon_s < s.period_s() * (1.0 - 1e-12)) {
      throw io::InputError("", "--horizon",
                           "--exact decides whole periods; the horizon " +
                               std::to_string(args.horizon_s) + " s is shorter than the period " +
                               std::to_string(s.period_s()) + " s");
    }
  }
  std::string why;
  if (!options.IsValid(&why)) throw io::InputError("", "", why);
  return options;
}

// The leg and gait of the trajectory-dependent checks, and where each came from.
struct LegAndGait {
  LegModel leg = PaperLeg();
  GaitParameters gait;
  std::string leg_source = "built-in", gait_source = "built-in: the paper's Table 1 gait";
};

// --leg/--gait, else --problem's, else what the schedule was certified
// for, else the paper's.
LegAndGait ChooseLegAndGait(const VerifyArgs& args, const ScheduleToVerify& read) {
  LegAndGait c;
  if (!args.problem_file.empty()) {
    const design::DesignProblem problem = io::LoadDesignProblemYaml(args.problem_file);
    c.leg = problem.leg;
    c.gait = problem.gait;
    c.leg_source = c.gait_source = "the design problem " + args.problem_file;
  } else if (read.carried_leg && read.carried_gait && args.leg_file.empty() &&
             args.gait_file.empty()) {
    c.leg = *read.carried_leg;
    c.gait = *read.carried_gait;
    c.leg_source = c.gait_source = "certified_for in " + args.schedule_file;
  }
  if (!args.leg_file.empty()) {
    c.leg = io::LoadLeg(args.leg_file, args.foot_link);
    c.leg_source = args.leg_file;
  }
  if (!args.gait_file.empty()) {
    c.gait = io::LoadGaitYaml(args.gait_file);
    c.gait_source = args.gait_file;
  }
  std::string why;
  if (!c.gait.IsValid(&why)) {
    throw io::InputError(args.gait_file, "", why);
  }
  return c;
}

// Progress on stderr once the run has taken more than a second: each
// condition as it is decided (a long sampled check is legitimate up to
// limits::kMaxSampledCheckSamples).
std::function<void(const ConditionResult&)> ProgressAfterASecond(
    std::chrono::steady_clock::time_point start) {
  return [start](const ConditionResult& c) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed < 1.0) return;
    std::cerr << "vic: verify: " << ConditionName(c.id) << " " << VerdictName(c.verdict) << " ("
              << c.samples << " samples; " << FormatNumber(elapsed, "%.1f") << " s elapsed)\n";
  };
}

// The margin plot and the HTML report, staged and committed.
void WriteVerifyFiles(const VerifyArgs& args, const io::VerifyInputs& in,
                      const VerifyResult& verified, const Matrix3d& X,
                      std::chrono::steady_clock::time_point start, VerifyOutputs* outputs) {
  const std::vector<ConditionResult>& results = verified.results;
  std::vector<report::MarginCurveData> curves(outputs->plot || outputs->html ? results.size() : 0);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    MarginCurve(in.schedule, &verified.profile, X, results[i], 1000, &curves[i].time_s,
                &curves[i].margin);
  }
  if (outputs->plot) {
    report::WriteVerifyPlot(outputs->plot->Staged(args.plot_file), in, results, curves, false);
  }
  if (outputs->html) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report::WriteVerifyHtml(outputs->html->Staged(args.report_file), in, results, curves,
                            {report::CommandLine(), ToolVersion(), seconds}, false);
  }
  if (outputs->plot) outputs->plot->Commit();
  if (outputs->own_html) outputs->own_html->Commit();
}

void RunVerify(const VerifyArgs& args) {
  CheckArgs(args);
  if (!args.certificate_file.empty()) {
    RunCertificateRecheck(args);
    return;
  }
  VerifyOutputs outputs(args);
  io::VerifyInputs in;
  const ScheduleToVerify read = ReadScheduleToVerify(args, &in);
  ConditionSet set = ConditionSet::kRederived;
  FindConditionSet(args.conditions, &set);  // CLI11 checked the name
  in.condition_set = args.conditions;
  in.eps = args.eps;
  VerifyOptions options = VerifyOptionsOf(args, set, in.schedule);
  const LegAndGait lg = ChooseLegAndGait(args, read);
  // The work, estimated before it starts: a period of 1e16 s or a horizon
  // of 1e19 s is refused here with the limit, not sampled into nothing.
  std::string why;
  if (!CheckVerifyWork(in.schedule, lg.gait, options, &why)) {
    if (args.horizon_s > 0.0) throw io::InputError("", "--horizon", why);
    const std::string& source = !args.table_file.empty() ? args.table_file : args.schedule_file;
    throw io::InputError(source, "", why);
  }
  const auto start = std::chrono::steady_clock::now();
  if (!args.quiet) options.on_result = ProgressAfterASecond(start);
  const Matrix3d X = args.observer_gain * Matrix3d::Identity();
  VerifyResult verified;
  if (!VerifySchedule(in.schedule, lg.leg, CycloidGait(lg.gait), {X}, options, &verified, &why)) {
    throw io::InputError(args.gait_file.empty() ? args.leg_file : args.gait_file, "gait",
                         why + " (leg '" + lg.leg.name + "')");
  }
  const std::vector<ConditionResult>& results = verified.results;
  in.observer_gain_X = X;
  in.leg = "'" + lg.leg.name + "' (" + lg.leg_source + ")";
  std::ostringstream gait_text;
  gait_text << lg.gait_source << ", period " << lg.gait.period_s << " s";
  if (args.sampled)
    gait_text << ", sampled every " << verified.profile.step_s * 1e3 << " ms (--sampled)";
  in.gait = gait_text.str();
  in.notes.insert(in.notes.end(), verified.notes.begin(), verified.notes.end());
  if (in.table) {
    // The rows themselves, the fit's tolerance and coverage (gain_table.h).
    in.table->rows = CheckGainTableRows(read.table, read.table_fit, set, args.eps);
    in.table->verdict =
        GainTableVerdict(read.table_fit, in.table->rows, verified.overall, &in.table->reasons);
  }
  const Verdict overall = io::ReportedOverall(in, results);

  if (args.json) {
    std::cout << io::VerifyReportJson(in, results).dump(2) << "\n";
  } else {
    std::cout << report::FormatVerifyReport(in, results);
  }
  WriteVerifyFiles(args, in, verified, X, start, &outputs);
  ExitCode() = io::VerifyExitCode(overall);
}

}  // namespace

void RegisterVerifyCommand(CLI::App& app) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Check a gain schedule's stability conditions (docs/theory.md sections 8-9): certify A1 and "
      "C1-C4 (or the paper's C4p), Assumption 3 and Theorem 1 for all t (--sampled: the fast "
      "mode, Assumption 3 and Theorem 1 at 1 ms samples only). "
      "Exit code 0 certified, 1 violated, 3 inconclusive, 2 bad input.");
  CLI::Option* schedule =
      cmd->add_option("schedule", args->schedule_file,
                      "schedule YAML file (default: the paper's Table 1 schedule)");
  CLI::Option* table =
      cmd->add_option("--table", args->table_file,
                      "a sampled gain table (CSV) instead, fitted by a periodic Fourier series");
  cmd->add_option("--alpha", args->alpha, "alpha in 1/s for a gain table (overrides '# alpha:')");
  cmd->add_option("--harmonics", args->harmonics,
                  "harmonics of the gain-table fit (default -1: the fewest that fit)")
      ->capture_default_str();
  cmd->add_option("--conditions", args->conditions,
                  "condition set: rederived (A1, C1-C4), paper (A1, C1-C3, C4p) or both")
      ->check(CLI::IsMember(ConditionSetNames()))
      ->capture_default_str();
  cmd->add_option("--eps", args->eps, "margin: each condition needs lambda_min >= eps")
      ->capture_default_str();
  CLI::Option* leg =
      cmd->add_option("--leg", args->leg_file,
                      "leg YAML file, or a URDF with --foot, for Assumption 3 and Theorem 1 "
                      "(default: the one the schedule file carries in "
                      "certified_for, else the paper's leg)");
  CLI::Option* gait =
      cmd->add_option("--gait", args->gait_file,
                      "gait YAML file (default: the one the schedule file carries in "
                      "certified_for, else the paper's gait)");
  CLI::Option* problem = cmd->add_option(
      "--problem", args->problem_file,
      "take the leg and gait from this design problem file (instead of --leg/--gait)");
  cmd->add_option("--foot", args->foot_link, "the foot link of a --leg URDF (e.g. FL_foot)");
  cmd->add_option("--X", args->observer_gain, "observer gain X = x I in s/kg for Theorem 1")
      ->capture_default_str();
  cmd->add_option("--horizon", args->horizon_s,
                  "checked span [0, S] in s (default 0: one schedule period; the common period "
                  "with the gait for Assumption 3, one gait period for Theorem 1, to which a "
                  "longer S is cut)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print one JSON object instead of the report");
  CLI::Option* plot = cmd->add_option("--plot", args->plot_file,
                                      "write a PNG of every condition's margin over time");
  CLI::Option* report = cmd->add_option(
      "--report", args->report_file,
      "write a self-contained HTML page: the verdict per condition, the margins over "
      "time with witnesses and violated intervals (docs/report.md)");
  cmd->add_flag("--force", args->force, "overwrite an existing plot or report file");
  cmd->add_flag("--quiet", args->quiet,
                "no progress on stderr (a run longer than a second prints each verdict there as "
                "it is decided)");
  cmd->add_flag("--exact", args->exact,
                "decide every schedule condition by the exact path (exact rational arithmetic; "
                "by default it decides only where the Weyl path is inconclusive)");
  cmd->add_flag("--sampled", args->sampled,
                "the fast mode: sample Assumption 3 and Theorem 1 every 1 ms along the desired "
                "motion (nothing proven between samples) instead of certifying them for all t");
  cmd->add_option("--tube", args->tube_m,
                  "certify Assumption 3 and Theorem 1 for every foot position within this "
                  "distance (m) of the desired one")
      ->capture_default_str();
  cmd->add_option("--tube-velocity", args->tube_velocity_mps,
                  "and every foot velocity within this (m/s) of the desired one")
      ->capture_default_str();
  CLI::Option* certificate =
      cmd->add_option("--certificate", args->certificate_file,
                      "re-check an exported certificate.json against the files beside it (SHA-256, "
                      "the schedule they hold, each verdict by the exact path); exit 0 only if "
                      "everything agrees");
  cmd->callback([args, schedule, table, leg, gait, problem, plot, report, certificate] {
    // A file name given as '' is an error, never the default it would look like.
    for (const CLI::Option* o : {schedule, table, leg, gait, problem, plot, report, certificate}) {
      if (o->count() > 0 && o->as<std::string>().empty()) {
        throw io::InputError("", o->get_name(), "an empty file name");
      }
    }
    RunVerify(*args);
  });
}

}  // namespace vic::cli
