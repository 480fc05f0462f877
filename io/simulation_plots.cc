#include "vic/io/simulation_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "vic/io/atomic_file.h"
#include "vic/io/plot.h"

namespace vic::io {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;
const char* const kAxis[3] = {"x", "y", "z"};
const char* const kJoint[3] = {"joint 1, hip roll", "joint 2, hip pitch", "joint 3, knee"};

using Getter = std::function<double(const sim::Sample&)>;

// gnuplot's enhanced text reads _ ^ { } @ & ~ as markup (x_d is x with a
// subscript d); a scenario name is shown as written.
std::string EscapeEnhanced(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

PlotSeries Series(const sim::SimulationResult& r, const std::string& label, const Getter& get,
                  const std::string& style = "lines") {
  PlotSeries s;
  s.label = label;
  s.style = style;
  s.x.reserve(r.samples.size());
  s.y.reserve(r.samples.size());
  for (const sim::Sample& sample : r.samples) {
    s.x.push_back(sample.t_s);
    s.y.push_back(get(sample));
  }
  return s;
}

PlotPanel Panel(const std::string& title, const std::string& ylabel,
                std::vector<PlotSeries> series) {
  PlotPanel p;
  p.title = title;
  p.xlabel = "time t (s)";
  p.ylabel = ylabel;
  p.series = std::move(series);
  return p;
}

// The smallest y span of a foot position panel, m. Positions sit at a gait
// level (y = -0.15 m) with sub-micrometre wiggles; autoscaled to those,
// gnuplot labels every tick "-0.150000000". Deviations below this scale
// belong to the error figure, which stays autoscaled.
constexpr double kMinPositionSpan_m = 0.01;

// Widens the panel's y range to at least `span` around the data's middle,
// with two invisible points (point size 0, no key entry): PlotPanel has no
// y-range field.
void EnsureMinimumSpan(double span, PlotPanel* panel) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  double t0 = 0.0;
  for (const PlotSeries& s : panel->series) {
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      lo = std::min(lo, s.y[i]);
      hi = std::max(hi, s.y[i]);
      t0 = s.x[i];
    }
  }
  if (!(hi - lo < span)) return;  // also when there is no finite data
  const double mid = 0.5 * (lo + hi);
  PlotSeries pad;
  pad.label = "";
  pad.style = "points ps 0";
  pad.x = {t0, t0};
  pad.y = {mid - 0.5 * span, mid + 0.5 * span};
  panel->series.push_back(pad);
}

}  // namespace

std::vector<std::string> SimulationPlotPaths(const std::string& prefix) {
  return {prefix + "_position.png", prefix + "_error.png", prefix + "_torque.png",
          prefix + "_force.png", prefix + "_lyapunov.png"};
}

void WriteSimulationPlots(const std::string& prefix, const std::string& scenario_name,
                          const sim::SimulationResult& r, bool overwrite) {
  const std::vector<std::string> paths = SimulationPlotPaths(prefix);
  for (const std::string& p : paths) CheckWritable(p, overwrite);

  std::string suffix = " - " + EscapeEnhanced(scenario_name);
  if (!r.ok) {
    char t[32];
    std::snprintf(t, sizeof t, "%.4g", r.failure_time_s);
    suffix += std::string(" (run stopped at t = ") + t + " s)";
  }

  std::vector<PlotPanel> position, error, torque, force;
  for (int i = 0; i < 3; ++i) {
    const std::string a = kAxis[i];
    position.push_back(
        Panel("foot position " + a, a + " (m)",
              // Desired dashed on top of actual, so that both show where they meet.
              {Series(r, "actual " + a, [i](const sim::Sample& s) { return s.foot_m[i]; }),
               Series(
                   r, "desired " + a + "_d",
                   [i](const sim::Sample& s) { return s.desired_foot_m[i]; }, "lines dt 2")}));
    EnsureMinimumSpan(kMinPositionSpan_m, &position.back());
    error.push_back(Panel("position error e_" + a + " = " + a + " - " + a + "_d",
                          "e_" + a + " (mm)", {Series(r, "e_" + a, [i](const sim::Sample& s) {
                            return kMillimetresPerMetre * s.error_m[i];
                          })}));
    torque.push_back(Panel(std::string("actuation torque, ") + kJoint[i],
                           "{/Symbol t}_" + std::to_string(i + 1) + " (N m)",
                           {Series(r, "{/Symbol t}_" + std::to_string(i + 1),
                                   [i](const sim::Sample& s) { return s.tau_Nm[i]; })}));
    force.push_back(Panel(
        "contact force " + a, "F_" + a + " (N)",
        // The estimate solid (it may be noisy), the true force dashed on top.
        {Series(r, "estimated F_" + a, [i](const sim::Sample& s) { return s.force_hat_N[i]; }),
         Series(
             r, "true F_" + a, [i](const sim::Sample& s) { return s.force_N[i]; }, "lines dt 2")}));
  }
  const std::vector<PlotPanel> lyapunov = {
      Panel("Lyapunov function V = 1/2 s^T H s + 1/2 e^T {/Symbol b} e", "V (kg m^2/s^2)",
            {Series(r, "V(t)", [](const sim::Sample& s) { return s.lyapunov_V; })})};

  WritePlotPng(paths[0], "Foot position against desired" + suffix, position, overwrite);
  WritePlotPng(paths[1], "Position error" + suffix, error, overwrite);
  WritePlotPng(paths[2], "Actuation torques" + suffix, torque, overwrite);
  WritePlotPng(paths[3], "Estimated against true contact force" + suffix, force, overwrite);
  WritePlotPng(paths[4], "Lyapunov function" + suffix, lyapunov, overwrite);
}

}  // namespace vic::io
