// `vic simulate`: run one closed-loop simulation and write its time series
// (CSV) and the paper's figures (PNG).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "vic/format_number.h"
#include "vic/internal_error.h"
#include "vic/io/input_error.h"
#include "vic/io/scenario_yaml.h"
#include "vic/io/timeseries_csv.h"
#include "vic/output/output_set.h"
#include "vic/output/write_file.h"
#include "vic/report/simulate_html.h"
#include "vic/report/simulation_plots.h"
#include "vic/sim/simulator.h"
#ifdef VIC_WITH_MUJOCO
#include "vic/mujoco/engine.h"
#endif

namespace vic::cli {
namespace {

struct SimulateArgs {
  std::string scenario_file;  // empty: a built-in paper scenario
  std::string paper = "free";
  bool paper_given = false;  // --paper on the command line
  std::string out;           // empty: derived from the scenario
  bool force = false;
  bool no_plots = false;
  std::string report_file;  // --report F.html
  std::optional<double> duration_s, dt_s, record_interval_s;
  std::string engine = "vic";              // vic (ours) or mujoco
  std::optional<double> mujoco_impedance;  // solimp's d of the MuJoCo engine's contact
};

// The run on the chosen engine; `mjcf`, for the MuJoCo engine, is the
// staged path of PREFIX_leg.xml (the model it ran, for MuJoCo's viewer).
sim::SimulationResult RunOnEngine(const SimulateArgs& a, const sim::Scenario& scenario,
                                  const sim::SimulationProgress& progress,
                                  const std::string& mjcf) {
  if (a.engine == "vic") {
    if (a.mujoco_impedance) {
      throw io::InputError("", "--mujoco-impedance", "applies to --engine mujoco only");
    }
    return sim::Simulate(scenario, progress);
  }
#ifdef VIC_WITH_MUJOCO
  mujoco::EngineOptions options;
  if (a.mujoco_impedance) {
    const double d = *a.mujoco_impedance;
    if (!(d >= 0.0001 && d <= 0.9999)) {
      throw io::InputError("", "--mujoco-impedance",
                           "expected solimp's impedance d in [0.0001, 0.9999] (MuJoCo's range), "
                           "got " +
                               FormatNumber(d));
    }
    options.contact_impedance = d;
  }
  sim::SimulationResult r = mujoco::SimulateInMujoco(scenario, options, progress);
  output::WriteFile(mjcf, mujoco::ScenarioToMjcf(scenario, options), false);
  return r;
#else
  (void)mjcf;
  throw io::InputError("", "--engine",
                       "mujoco: this vic was built without MuJoCo (VIC_WITH_MUJOCO off: install "
                       "libmujoco-dev and rebuild)");
#endif
}

sim::Scenario BuildScenario(const SimulateArgs& a) {
  sim::Scenario s;
  if (a.scenario_file.empty()) {
    s = sim::PaperScenario(a.paper == "stance-force");
  } else {
    s = io::LoadScenarioYaml(a.scenario_file);
  }
  // Command-line overrides, checked like the file's own fields.
  if (a.duration_s) s.integration.duration_s = *a.duration_s;
  if (a.dt_s) s.integration.dt_s = *a.dt_s;
  if (a.record_interval_s) s.integration.record_interval_s = *a.record_interval_s;
  std::string why;
  if (!s.IsValid(&why)) {
    const bool overridden = a.duration_s || a.dt_s || a.record_interval_s;
    throw io::InputError(a.scenario_file, "",
                         why + (overridden ? " (after --duration, --dt, --record-interval)" : ""));
  }
  return s;
}

void PrintSummary(const sim::Scenario& s, const std::string& engine, const sim::SimulationResult& r,
                  const std::vector<std::string>& written) {
  const sim::Metrics& m = r.metrics;
  const report::TrackingTerms terms = report::TrackingTermsOf(s, r);
  const double t_end = r.samples.empty() ? 0.0 : r.samples.back().t_s;
  std::cout << "scenario: " << s.name << (engine == "mujoco" ? " (MuJoCo engine)" : "") << "\n"
            << "simulated " << FormatNumber(t_end, "%.4g") << " s of "
            << FormatNumber(s.integration.duration_s, "%.4g") << " s in " << m.steps
            << " steps (dt " << FormatNumber(s.integration.dt_s, "%.3g") << " s, "
            << (!s.controller.continuous()
                    ? "control at " + FormatNumber(s.controller.rate_Hz, "%.4g") + " Hz"
                    : std::string("continuous control"))
            << ")\n"
            << "  design's error terms swing rms "
            << FormatNumber(1e3 * terms.swing_rms_error_m, "%.4g")
            << " mm, stance along the ground rms "
            << FormatNumber(1e3 * terms.stance_tangential_rms_error_m, "%.4g") << " mm\n"
            << "  foot tracking error  rms " << FormatNumber(1e3 * m.rms_error_m, "%.4g")
            << " mm, max " << FormatNumber(1e3 * m.max_error_m, "%.4g")
            << " mm (all of |e|, with what the ground forces)\n"
            << "  force estimate error rms " << FormatNumber(m.rms_force_error_N, "%.4g")
            << " N; peak contact force " << FormatNumber(m.peak_contact_force_N, "%.4g") << " N\n"
            << "  joint torque         max " << FormatNumber(m.max_torque_Nm, "%.4g")
            << " N m, rms " << FormatNumber(m.rms_torque_Nm, "%.4g") << " N m\n";
  for (const std::string& f : written) std::cout << "wrote " << f << "\n";
}

void RunSimulate(const SimulateArgs& a) {
  if (!a.scenario_file.empty() && a.paper_given) {
    throw io::InputError("", "--paper",
                         "selects a built-in scenario; it cannot be combined with "
                         "a scenario file");
  }
  const sim::Scenario scenario = BuildScenario(a);
  const std::string default_prefix =
      a.scenario_file.empty() ? (a.paper == "stance-force" ? "paper_stance_force" : "paper_free")
                              : std::filesystem::path(a.scenario_file).stem().string();
  // `--out DIR/` names a folder: the files go into it with the default names.
  const std::string prefix =
      a.out.empty() ? default_prefix : output::OutputPrefix(a.out, default_prefix);
  const std::string csv = prefix + ".csv";
  // The plots and the MuJoCo model belong to the set whether or not this
  // run writes them (--no-plots, --engine vic): --force then removes an
  // earlier run's, which would not describe this one.
  std::vector<output::OutputFile> outputs = {{csv}};
  const std::string mjcf = prefix + "_leg.xml";
  outputs.push_back({mjcf});
  for (const std::string& p : report::SimulationPlotPaths(prefix)) outputs.push_back({p});
  // Before the run: a clash or an unwritable folder is reported at once, not
  // after a long simulation. The files appear together at the end.
  // --report: a file anywhere; beside the run's files it joins their set.
  const bool report_beside =
      !a.report_file.empty() && output::OutputFolder(a.report_file) == output::OutputFolder(csv);
  if (report_beside) outputs.push_back({a.report_file});
  output::OutputSet out(outputs, a.force, "--out");
  std::optional<output::OutputSet> html;
  if (!a.report_file.empty() && !report_beside)
    html.emplace(std::vector<output::OutputFile>{{a.report_file}}, a.force, "--report");

  sim::SimulationResult result;
  // Progress on stderr once a run has taken more than a second, then about
  // every second (a long run is legitimate up to limits::kMaxSimulationSteps).
  const auto start = std::chrono::steady_clock::now();
  auto last_report = start;
  bool reported = false;
  const double duration = scenario.integration.duration_s;
  auto progress = [&](double t_s) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report < std::chrono::seconds(1)) return;
    last_report = now;
    reported = true;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    std::cerr << "vic: simulating: t = " << FormatNumber(t_s, "%.4g") << " s of "
              << FormatNumber(duration, "%.4g") << " s ("
              << FormatNumber(100.0 * t_s / duration, "%.0f") << "%, "
              << FormatNumber(elapsed, "%.0f") << " s elapsed)\n";
  };
  try {
    result = RunOnEngine(a, scenario, progress, a.engine == "mujoco" ? out.Staged(mjcf) : "");
  } catch (const PreconditionError&) {
    throw;  // a bug, not bad input (vic/internal_error.h)
  } catch (const std::invalid_argument& e) {
    throw io::InputError(a.scenario_file, "", e.what());
  }
  if (reported) std::cerr << "vic: simulated, writing the outputs\n";
  io::WriteTimeSeriesCsv(out.Staged(csv), scenario.name, result, false);
  if (!a.no_plots) report::WriteSimulationPlots(out.Staged(prefix), scenario, result, false);
  if (!a.report_file.empty()) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report::WriteSimulateHtml((html ? *html : out).Staged(a.report_file), scenario, result,
                              {report::CommandLine(), ToolVersion(), seconds}, !a.no_plots, false);
  }
  std::vector<std::string> written = out.Commit();
  if (html) {
    for (const std::string& w : html->Commit()) written.push_back(w);
  }
  PrintSummary(scenario, a.engine, result, written);
  if (!result.ok) {
    // The simulator's message says when as a rule; add the time if not.
    const bool has_time = result.failure.find("t = ") != std::string::npos;
    std::cerr << "vic: error: the simulation failed: " << result.failure
              << (has_time ? "" : " (at t = " + FormatNumber(result.failure_time_s, "%.6g") + " s)")
              << "\n"
              << "vic: the files above hold the run up to that time\n";
    ExitCode() = io::kExitDiverged;
    return;
  }
  ExitCode() = io::kExitOk;
}

}  // namespace

void RegisterSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Run one closed-loop simulation (docs/theory.md sections 2-6) and write PREFIX.csv (the time "
      "series) and PREFIX_position.png, PREFIX_error.png, PREFIX_torque.png, PREFIX_force.png, "
      "PREFIX_lyapunov.png. Prints a summary. Exit codes: 0 success; 2 bad input or an output "
      "that exists without --force; 4 the run diverged (its files are still written, up to "
      "the divergence, and stderr says when and why).");
  cmd->add_option("scenario", args->scenario_file,
                  "scenario YAML file (default: the paper's built-in scenario chosen by --paper)");
  cmd->add_option("--paper", args->paper,
                  "built-in paper scenario when no file is given: free (Figs. 4-7) or "
                  "stance-force (0.3 N in stance, Figs. 8-11)")
      ->check(CLI::IsMember({"free", "stance-force"}))
      ->capture_default_str();
  cmd->add_option("--out", args->out,
                  "output prefix (default: the scenario file's name without .yaml, in the "
                  "current directory; paper_free or paper_stance_force for a built-in one); "
                  "one that ends in / is a folder, created if missing, for the default names");
  cmd->add_flag("--force", args->force, "overwrite existing output files");
  cmd->add_flag("--no-plots", args->no_plots, "write the CSV only (and a --report without plots)");
  cmd->add_option("--report", args->report_file,
                  "also write a self-contained HTML page of the run: the summary and the same "
                  "plots as the PNGs (docs/report.md)");
  cmd->add_option("--duration", args->duration_s,
                  "simulated time in s (default: the scenario's integration.duration_s, 1 s)");
  cmd->add_option("--dt", args->dt_s,
                  "integration step in s (default: the scenario's integration.dt_s, 1e-4 s)");
  cmd->add_option("--record-interval", args->record_interval_s,
                  "spacing of recorded samples in s, 0 = every step (default: the scenario's "
                  "integration.record_interval_s, 0)");
  cmd->add_option("--engine", args->engine,
                  "the plant the controller drives: vic (ours) or mujoco (MuJoCo's model of the "
                  "same leg and its contact; needs a fixed controller rate; also writes "
                  "PREFIX_leg.xml, the MJCF it ran; docs/mujoco.md)")
      ->check(CLI::IsMember({"vic", "mujoco"}))
      ->capture_default_str();
  cmd->add_option("--mujoco-impedance", args->mujoco_impedance,
                  "the MuJoCo engine's contact impedance d (solimp; 0.0001 to 0.9999, default "
                  "0.0001: the force is the scenario's spring-damper but for d times the foot's "
                  "free acceleration; docs/mujoco.md)");
  CLI::Option* paper = cmd->get_option("--paper");
  cmd->callback([args, paper] {
    args->paper_given = paper->count() > 0;
    RunSimulate(*args);
  });
}

}  // namespace vic::cli
