#include "vic/io/timeseries_csv.h"

#include <cstdio>

#include "vic/output/write_file.h"

namespace vic::io {
namespace {

// Significant digits of every number: far below the integrator's error,
// and the file of a 1 s run at 1e-4 s stays near 3 MB.
constexpr int kCsvDigits = 10;

void Put(std::ostream& out, double v) {
  char buffer[32];
  // + 0.0 writes a negative zero as 0.
  std::snprintf(buffer, sizeof buffer, "%.*g", kCsvDigits, v + 0.0);
  out << ',' << buffer;
}

void Put(std::ostream& out, const Vector3d& v) {
  for (int i = 0; i < 3; ++i) Put(out, v[i]);
}

}  // namespace

const std::vector<std::string>& TimeSeriesCsvColumns() {
  static const std::vector<std::string> columns = {"t_s",
                                                   "desired_x_m",
                                                   "desired_y_m",
                                                   "desired_z_m",
                                                   "foot_x_m",
                                                   "foot_y_m",
                                                   "foot_z_m",
                                                   "error_x_m",
                                                   "error_y_m",
                                                   "error_z_m",
                                                   "theta1_rad",
                                                   "theta2_rad",
                                                   "theta3_rad",
                                                   "thetad1_rad_per_s",
                                                   "thetad2_rad_per_s",
                                                   "thetad3_rad_per_s",
                                                   "tau1_Nm",
                                                   "tau2_Nm",
                                                   "tau3_Nm",
                                                   "force_x_N",
                                                   "force_y_N",
                                                   "force_z_N",
                                                   "force_hat_x_N",
                                                   "force_hat_y_N",
                                                   "force_hat_z_N",
                                                   "V",
                                                   "swing",
                                                   "body_z_m"};
  return columns;
}

void WriteTimeSeriesCsv(std::ostream& out, const std::string& scenario_name,
                        const sim::SimulationResult& result) {
  // Comment lines are one line each: a name with a line break must not
  // start a data row.
  std::string name = scenario_name;
  for (char& c : name) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  out << "# vic simulate: scenario '" << name << "'\n"
      << "# positions in m, rates in m/s and rad/s, angles in rad, torques in N m, forces in N,"
         " all vectors in the hip frame H (x forward, y left, z up)\n"
      << "# error = foot - desired; force = true contact force on the foot, force_hat = the"
         " controller's estimate; V = Lyapunov function (docs/theory.md section 8), kg m^2/s^2; "
         "swing = 1 in swing; body_z_m = the hip's height above its nominal one (the slider of "
         "environment.body_mass_kg; 0 when the hip is held)\n";
  if (!result.ok) {
    std::string why = result.failure;
    for (char& c : why) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    char t[32];
    std::snprintf(t, sizeof t, "%.6g", result.failure_time_s);
    out << "# RUN STOPPED EARLY at t = " << t << " s: " << why << "\n";
  }
  const std::vector<std::string>& columns = TimeSeriesCsvColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << '\n';
  for (const sim::Sample& s : result.samples) {
    char t[32];
    std::snprintf(t, sizeof t, "%.*g", kCsvDigits, s.t_s);
    out << t;
    Put(out, s.desired_foot_m);
    Put(out, s.foot_m);
    Put(out, s.error_m);
    Put(out, s.theta_rad);
    Put(out, s.thetad_rad_per_s);
    Put(out, s.tau_Nm);
    Put(out, s.force_N);
    Put(out, s.force_hat_N);
    Put(out, s.lyapunov_V);
    out << ',' << (s.swing ? 1 : 0);
    Put(out, s.body_z_m);
    out << '\n';
  }
}

void WriteTimeSeriesCsv(const std::string& path, const std::string& scenario_name,
                        const sim::SimulationResult& result, bool overwrite) {
  output::WriteFile(
      path, [&](std::ostream& out) { WriteTimeSeriesCsv(out, scenario_name, result); }, overwrite);
}

}  // namespace vic::io
