#include "vic/report/simulate_html.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "vic/io/json_number.h"
#include "vic/output/write_file.h"
#include "vic/report/simulation_plots.h"
#include "vic/sim/closed_loop.h"

namespace vic::report {

TrackingTerms TrackingTermsOf(const sim::Scenario& scenario, const sim::SimulationResult& r) {
  const bool ground = scenario.environment.kind == sim::EnvironmentKind::kGround;
  double swing = 0.0, stance = 0.0;
  TrackingTerms t;
  for (const sim::Sample& s : r.samples) {
    Vector3d e = s.error_m;
    if (!s.swing) {
      e[2] = 0.0;
      stance += e.squaredNorm();
      ++t.stance_samples;
      continue;
    }
    if (ground) {
      const double z_g = sim::GroundUnderFoot(scenario, s.t_s).height_m;
      if (s.desired_foot_m[2] < z_g) e[2] = std::max(0.0, s.foot_m[2] - z_g);
    }
    swing += e.squaredNorm();
    ++t.swing_samples;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  t.swing_rms_error_m = t.swing_samples > 0 ? std::sqrt(swing / t.swing_samples) : nan;
  t.stance_tangential_rms_error_m =
      t.stance_samples > 0 ? std::sqrt(stance / t.stance_samples) : nan;
  return t;
}

void WriteSimulateHtml(const std::string& path, const sim::Scenario& scenario,
                       const sim::SimulationResult& result, const RunInfo& run, bool plots,
                       bool overwrite) {
  output::CheckWritable(path, overwrite);
  const sim::Metrics& m = result.metrics;
  const TrackingTerms terms = TrackingTermsOf(scenario, result);
  HtmlPage page("vic simulate: " + scenario.name);
  page.Paragraph("Leg " + scenario.plant.name + " · " +
                     (!scenario.controller.continuous()
                          ? "control at " + Num(scenario.controller.rate_Hz) + " Hz"
                          : std::string("continuous control")),
                 "note");
  page.Section("summary", "The run");
  if (result.ok) {
    page.Raw("<p class=\"verdict ok\">completed</p>");
  } else {
    page.Raw("<p class=\"verdict bad\">STOPPED at t = " + Escape(Num(result.failure_time_s)) +
             " s</p>");
    page.Paragraph(result.failure, "bad");
  }
  const double t_end = result.samples.empty() ? 0.0 : result.samples.back().t_s;
  auto mm = [](double v) { return Escape(Num(1e3 * v) + " mm"); };
  page.Table({"quantity", "value"},
             {{"simulated", Escape(Num(t_end) + " s of " + Num(scenario.integration.duration_s) +
                                   " s, " + std::to_string(m.steps) + " steps")},
              {"swing error as the design counts it, RMS", mm(terms.swing_rms_error_m)},
              {"stance error along the ground, RMS", mm(terms.stance_tangential_rms_error_m)},
              {"foot tracking error |e|, RMS over the run (counts error forced by the ground)",
               mm(m.rms_error_m)},
              {"|e| max", mm(m.max_error_m)},
              {"|f − f̂| RMS", Escape(Num(m.rms_force_error_N) + " N")},
              {"peak contact force", Escape(Num(m.peak_contact_force_N) + " N")},
              {"joint torque max, RMS",
               Escape(Num(m.max_torque_Nm) + " N m, " + Num(m.rms_torque_Nm) + " N m")}},
             "Summary");
  page.Section("plots", "Plots");
  std::vector<std::string> svgs, captions;
  if (plots) {
    const std::vector<report::PlotFigure> figures = report::SimulationFigures(scenario, result);
    svgs = InlineFigures(figures, path);
    for (const report::PlotFigure& f : figures) {
      captions.push_back(report::PlotPlainText(f.title.substr(0, f.title.find('\n'))));
    }
  }
  Figures(svgs, captions, &page);
  RunInfoSection(run, &page);
  page.Data(
      {{"format", "vic-simulate-report"},
       {"format_version", 1},
       {"scenario", scenario.name},
       {"leg", scenario.plant.name},
       {"ok", result.ok},
       {"failure", result.failure},
       {"metrics",
        {{"rms_error_m", m.rms_error_m},
         {"max_error_m", m.max_error_m},
         {"rms_force_error_N", m.rms_force_error_N},
         {"peak_contact_force_N", m.peak_contact_force_N},
         {"max_torque_Nm", m.max_torque_Nm},
         {"rms_torque_Nm", m.rms_torque_Nm},
         {"steps", m.steps}}},
       {"terms",
        {{"swing_rms_error_m", io::FiniteOrNull(terms.swing_rms_error_m)},
         {"stance_tangential_rms_error_m", io::FiniteOrNull(terms.stance_tangential_rms_error_m)}}},
       {"run",
        {{"command_line", run.command_line}, {"tool", run.tool}, {"seconds", run.seconds}}}});
  WritePage(path, page, overwrite);
}

}  // namespace vic::report
