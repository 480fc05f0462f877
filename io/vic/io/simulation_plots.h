#pragma once
// The paper's four kinds of figure for one simulation, plus V(t), as PNGs
// (through WritePlotPng). For an output prefix P:
//
//   P_position.png  foot position against desired, x, y, z panels (m)      Figs. 4, 8
//   P_error.png     position error e = q_e - q_ed, x, y, z panels (mm)     Figs. 5, 9
//   P_torque.png    joint torques, hip roll, hip pitch, knee (N m)         Figs. 6, 10
//   P_force.png     estimated against true contact force, x, y, z (N)      Figs. 7, 11
//   P_lyapunov.png  the Lyapunov function V(t) of SPEC 8 (kg m^2/s^2)
//
// A run that stopped early is plotted up to where it stopped, and the
// figure titles say so.

#include <string>
#include <vector>

#include "vic/sim/simulator.h"

namespace vic::io {

/// The PNG paths for `prefix`, in the order above.
std::vector<std::string> SimulationPlotPaths(const std::string& prefix);

/// Writes the five figures. Each file is written atomically; throws
/// InputError if one exists and !overwrite (checked for all five before any
/// is written) or if gnuplot fails.
void WriteSimulationPlots(const std::string& prefix, const std::string& scenario_name,
                          const sim::SimulationResult& result, bool overwrite);

}  // namespace vic::io
