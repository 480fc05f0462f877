// `vic export`: turn a schedule file into what a robot needs (a gain table
// CSV at a chosen rate, a controller parameter file, a C header) and a
// certificate saying how it was checked: the certifier of `vic verify` and
// validation runs of a design problem's scenarios.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "design_records.h"
#include "vic/designer/acceptance.h"
#include "vic/designer/objective.h"
#include "vic/designer/thread_pool.h"
#include "vic/internal_error.h"
#include "vic/io/design_export.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/input_error.h"
#include "vic/io/leg_provenance.h"
#include "vic/io/robot_gain_table.h"
#include "vic/io/ros2_params_yaml.h"
#include "vic/io/schedule_io.h"
#include "vic/output/output_set.h"

namespace vic::cli {
namespace {

struct ExportArgs {
  std::string schedule_file;
  std::optional<double> rate_Hz;
  std::string out;
  std::vector<std::string> formats = {io::kAllExportFormats};
  std::string problem_file;  // empty: the built-in default problem
  bool force = false;
  bool allow_uncertified = false;
  io::Ros2ParamsNames ros2;
};

void RunExport(const ExportArgs& a) {
  const io::ScheduleFile file = io::LoadScheduleFile(a.schedule_file);
  const ImpedanceSchedule& s = file.schedule;
  std::string problem_source =
      a.problem_file.empty() ? io::kDefaultDesignProblemName : a.problem_file;
  design::DesignProblem problem = a.problem_file.empty()
                                      ? io::DefaultDesignProblem()
                                      : io::LoadDesignProblemYaml(a.problem_file);
  if (a.problem_file.empty() && file.leg && file.gait) {
    // Checked on what it was certified for, not on the default's leg.
    problem.leg = *file.leg;
    problem.gait = *file.gait;
    problem_source += " with the leg and gait of " + a.schedule_file + " (certified_for)";
  }
  const double rate = a.rate_Hz ? *a.rate_Hz : problem.export_rate_Hz;
  try {
    (void)io::GainTableRows(s, rate);  // a bad rate is reported before any work
  } catch (const io::InputError& e) {
    if (!a.rate_Hz) throw;
    throw io::InputError("", "--rate", e.message());
  }
  const io::ExportPaths paths = io::ExportPathsForPrefix(output::OutputPrefix(a.out, "gains"));
  const std::vector<output::OutputFile> selected = paths.Outputs(a.formats);
  // Before the work: a clash or an unwritable folder is reported at once.
  // The files appear together at the end, the certificate last.
  output::OutputSet out(selected, a.force, "--out");
  const bool with_certificate = std::any_of(selected.begin(), selected.end(),
                                            [](const output::OutputFile& f) { return f.seal; });
  const bool stale_certificate = std::filesystem::exists(paths.certificate_json);
  if (!with_certificate && stale_certificate) {
    // An earlier certificate would vouch for files it no longer matches.
    if (!a.force) {
      throw io::InputError(paths.certificate_json, "--format",
                           "a certificate of an earlier export is beside these files and would "
                           "no longer match them; export the certificate too, or pass --force to "
                           "remove it");
    }
    out.RemoveOnCommit(paths.certificate_json);
  }

  TrajectoryProfile profile;
  std::string why;
  if (!ComputeTrajectoryProfile(problem.leg, CycloidGait(problem.gait), problem.trajectory_step_s,
                                &profile, &why)) {
    throw io::InputError(problem_source, "gait", why);
  }
  design::ThreadPool pool(problem.search.threads);
  const design::TrackingObjective validation(problem, 0.0, &pool);
  design::Assessment assessment;
  try {
    assessment = design::Assess(problem, s, profile, validation, a.schedule_file);
  } catch (const PreconditionError&) {
    throw;  // a bug, not bad input (vic/internal_error.h)
  } catch (const std::invalid_argument& e) {
    throw io::InputError(problem_source, "scenarios", e.what());
  }
  std::cout << "schedule: " << a.schedule_file << "\n"
            << "checked against: " << problem_source << " (leg '" << problem.leg.name << "', eps "
            << problem.eps << ", " << problem.scenarios.size() << " validation scenarios)\n"
            << "verdict: " << (assessment.accepted() ? "CERTIFIED" : "NOT CERTIFIED") << "\n";
  for (const std::string& r : assessment.reasons) std::cout << "  - " << r << "\n";
  for (const std::string& n : assessment.notes) {
    std::cout << "  note: " << n << "\n";
    if (n.rfind(design::kNeverTouchesPrefix, 0) == 0) std::cerr << "vic: " << n << "\n";
  }
  if (!assessment.accepted() && !a.allow_uncertified) {
    std::cerr << "vic: error: the schedule is NOT CERTIFIED (reasons above); nothing was written. "
                 "--allow-uncertified writes the exports anyway, marked NOT CERTIFIED.\n";
    ExitCode() = io::kExitViolated;
    return;
  }
  io::ExportRecord record =
      ExportRecordOf(problem, assessment, ToolVersion(), a.schedule_file, problem_source);
  record.certified_for_yaml = io::CertifiedForYaml(problem.leg, problem.gait);
  // Where the leg came from (its URDF and hash, the path taken from the
  // certificate's folder), as `vic design` records it.
  record.leg_provenance = io::LegProvenanceJson(
      problem.leg, std::filesystem::path(paths.certificate_json).parent_path().string());
  io::WriteExports(out, paths, a.formats, s, rate, record, a.ros2);
  for (const std::string& w : out.Commit()) std::cout << "wrote " << w << "\n";
  if (!with_certificate && stale_certificate) {
    std::cout << "removed " << paths.certificate_json
              << " (an earlier export's certificate: it no longer matched the files)\n";
  }
  if (!assessment.accepted()) {
    std::cerr << "vic: WARNING: the exported schedule is NOT CERTIFIED; every file says so.\n";
    ExitCode() = io::kExitViolated;
    return;
  }
  ExitCode() = io::kExitOk;
}

}  // namespace

void AddRos2NodeOption(CLI::App* cmd, std::string* node) {
  cmd->add_option("--ros2-node", *node,
                  "node name of the ROS 2 parameter file's ros__parameters, e.g. the controller "
                  "that loads it (docs/design.md)")
      ->capture_default_str()
      ->check(
          [](const std::string& s) {
            std::string why;
            return io::IsRos2NodeName(s, &why) ? std::string() : "--ros2-node: " + why;
          },
          "NODE");
}

void RegisterExportCommand(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Export a schedule for a robot: PREFIX.csv (gain table at --rate over one period), "
      "PREFIX_ros2_params.yaml (ROS 2 parameter file), PREFIX.h (C constant arrays), "
      "PREFIX_certificate.json (conditions, eps, method, margins and their times, the SHA-256 of "
      "the table, validation metrics) and PREFIX.yaml (the schedule itself). The schedule is "
      "certified and validated against a design problem's leg, gait and scenarios. Exit codes: "
      "0 certified and written; 1 not certified (nothing written unless --allow-uncertified); 2 "
      "bad input or an output that exists without --force.");
  cmd->add_option("schedule", args->schedule_file, "schedule YAML file (as vic verify reads)")
      ->required();
  cmd->add_option("--rate", args->rate_Hz,
                  "gain table rate in Hz; rate * period must be whole (default: the problem's "
                  "export_rate_Hz, 500)");
  cmd->add_option("--out", args->out,
                  "output prefix (its folders are created if missing; one that ends in / is a "
                  "folder, for the default name 'gains')")
      ->required();
  std::vector<std::string> formats = io::ExportFormats();
  std::string any_of;
  for (const std::string& f : formats) any_of += (any_of.empty() ? "" : ", ") + f;
  formats.insert(formats.begin(), io::kAllExportFormats);
  cmd->add_option("--format", args->formats,
                  std::string("what to write: ") + io::kAllExportFormats + ", or any of " + any_of)
      ->check(CLI::IsMember(formats))
      ->capture_default_str();
  cmd->add_option("--problem", args->problem_file,
                  "design problem whose leg, gait, eps, limits and scenarios the schedule is "
                  "checked against (default: the built-in data/default_design.yaml, with the "
                  "leg and gait the schedule carries in certified_for, when it does)");
  AddRos2NodeOption(cmd, &args->ros2.node);
  cmd->add_flag("--force", args->force, "overwrite existing output files");
  cmd->add_flag("--allow-uncertified", args->allow_uncertified,
                "write even if the schedule is not certified (marked NOT CERTIFIED, exit code 1)");
  cmd->callback([args] { RunExport(*args); });
}

}  // namespace vic::cli
