#include "vic/report/verify_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "vic/format_number.h"
#include "vic/report/plot.h"

namespace vic::report {
namespace {

// Violated intervals listed in the terminal report before "... and N more".
constexpr std::size_t kMaxListedIntervals = 6;

// Margins and times: signed with 4 decimals in the exponent form; times to 0.1 ms.
std::string Signed(double v) { return FormatNumber(v, "%+.4e"); }
std::string Time(double t) { return FormatNumber(t, "%.4f"); }

std::string Intervals(const std::vector<TimeInterval>& v) {
  std::ostringstream o;
  for (std::size_t i = 0; i < v.size() && i < kMaxListedIntervals; ++i) {
    o << (i ? ", " : "") << "[" << Time(v[i].begin_s) << ", " << Time(v[i].end_s) << "]";
  }
  if (v.size() > kMaxListedIntervals) o << " and " << v.size() - kMaxListedIntervals << " more";
  o << " s";
  return o.str();
}

std::string Harmonics(const ImpedanceSchedule& s) {
  const int n = std::max(s.H.harmonics(), std::max(s.D.harmonics(), s.K.harmonics()));
  return std::to_string(n) + (n == 1 ? " harmonic" : " harmonics");
}

std::string Scope(const ConditionResult& r) {
  return r.covers_period
             ? "for all t (the horizon [0, " + FormatNumber(r.horizon_s, "%.4g") +
                   "] s covers a period)"
             : "on [0, " + FormatNumber(r.horizon_s, "%.4g") + "] s only (less than a period)";
}

}  // namespace

std::string FormatVerifyReport(const io::VerifyInputs& in,
                               const std::vector<ConditionResult>& results) {
  std::ostringstream o;
  const ImpedanceSchedule& s = in.schedule;
  o << "schedule: " << in.schedule_source << "\n";
  o << "  w = " << FormatNumber(s.omega_rad_per_s, "%.6g") << " rad/s (period "
    << FormatNumber(s.period_s(), "%.6g") << " s), " << Harmonics(s)
    << ", alpha = " << FormatNumber(s.alpha, "%.6g") << " 1/s\n";
  if (in.table) {
    const io::TableSummary& t = *in.table;
    o << "  fitted to the gain table " << t.file << ": " << t.rows_read << " rows"
      << (t.closing_row_dropped ? " (closing row at t0 + period dropped)" : "") << ", period "
      << FormatNumber(t.period_s, "%.6g") << " s"
      << (t.period_from_header ? " (header)" : " (time span)") << ", alpha "
      << (t.alpha_from_header ? "from the header" : "as given") << "\n";
    o << "  fit: " << t.harmonics << (t.harmonics == 1 ? " harmonic" : " harmonics") << " (at most "
      << t.harmonic_cap << " allowed by the rows); residual at the rows, RMS / max:";
    const char* names[3] = {"H", "D", "K"};
    const char* units[3] = {"kg", "N s/m", "N/m"};
    for (int j = 0; j < 3; ++j) {
      o << (j ? "," : "") << " " << names[j] << " " << FormatNumber(t.residual[j].rms, "%.3g")
        << " / " << FormatNumber(t.residual[j].max, "%.3g") << " " << units[j];
    }
    o << "\n  " << (t.tolerance_met ? "within" : "NOT within")
      << " the tolerance (each entry's RMS <= " << FormatNumber(t.relative_tolerance, "%.3g")
      << " x its axis scale); the controller's interpolant between rows is this fit, and the "
         "verdicts below are for it\n";
    bool rows_hold = true;
    for (const GainTableRowsCheck& c : t.rows) rows_hold = rows_hold && c.failing_rows == 0;
    if (rows_hold) {
      o << "  rows: every row satisfies every condition (the row's H, D, K with the fit's rates)\n";
    }
    for (const std::string& reason : t.reasons) o << "  table NOT certified: " << reason << "\n";
  }
  o << "conditions: " << in.condition_set << ", eps = " << FormatNumber(in.eps, "%.6g") << "\n";
  if (!in.leg.empty()) o << "leg: " << in.leg << "\n";
  if (!in.gait.empty()) o << "gait: " << in.gait << "\n";
  if (in.observer_gain_X) {
    const Matrix3d& X = *in.observer_gain_X;
    const bool scalar = X.isApprox(X(0, 0) * Matrix3d::Identity(), 0.0);
    o << "observer gain X = "
      << (scalar ? FormatNumber(X(0, 0), "%.6g") + " I" : std::string("(full matrix)"))
      << " s/kg (Theorem 1, chi = eps)\n";
  }
  o << "\n";
  for (const ConditionResult& r : results) {
    const char* unit = ConditionUnit(r.id);
    char head[160];
    std::snprintf(head, sizeof head, "%-9s %-17s %s", ConditionName(r.id), VerdictName(r.verdict),
                  ConditionFormula(r.id));
    o << head << "\n";
    o << "          ";
    if (r.method == CheckMethod::kWeylAdaptive) {
      o << "Weyl bound with splitting, " << r.samples << " evaluations (depth "
        << r.max_depth_reached << "), |dS/dt| <= " << FormatNumber(r.derivative_bound, "%.4g")
        << " (term by term " << FormatNumber(r.termwise_derivative_bound, "%.4g") << ")\n";
    } else if (r.method == CheckMethod::kExact) {
      o << "exact: zeros of det(S - c I) in u = tan(w t/2), degree " << r.polynomial_degree << ", "
        << r.exact_decisions << " exact decision" << (r.exact_decisions == 1 ? "" : "s") << "\n";
    } else if (r.method == CheckMethod::kIntervalTube) {
      o << "for all t: interval enclosures of M_e on " << r.inertia_enclosures << " pieces, tube "
        << FormatNumber(r.tube_radius_m * 1e3, "%.3g") << " mm and "
        << FormatNumber(r.tube_velocity_mps, "%.3g") << " m/s around the desired motion\n";
    } else {
      o << "sampled: " << r.samples << " samples on [0, " << FormatNumber(r.horizon_s, "%.4g")
        << "] s along the desired gait (nothing is proven between samples)\n";
    }
    if (r.method == CheckMethod::kSampled) {
      o << "          lowest sample " << Signed(r.lowest_sample_margin) << " " << unit
        << " at t = " << Time(r.lowest_sample_time_s) << " s (no worst margin: sampled)\n";
    } else {
      o << "          worst margin in [" << FormatNumber(r.margin_lower_bound, "%+.10e") << ", "
        << FormatNumber(r.worst_margin, "%+.10e") << "] " << unit
        << ", reached at t = " << Time(r.worst_margin_time_s) << " s, "
        << (r.enclosure_converged ? "width " : "work limit reached at width ")
        << FormatNumber(r.margin_tolerance, "%.1e") << "; " << VerdictName(r.verdict) << " "
        << Scope(r) << "\n";
    }
    if (r.touches_eps) {
      o << "          lambda_min = eps exactly at t = " << Time(r.worst_margin_time_s)
        << " s (a tangential zero): "
        << (r.eps > 0.0 ? "lambda_min >= eps holds" : "not positive definite there (eps = 0)")
        << "\n";
    }
    if (!r.method_note.empty()) o << "          (" << r.method_note << ")\n";
    if (r.has_witness) {
      o << "          first witness t = " << Time(r.witness_time_s) << " s (margin "
        << Signed(r.witness_margin) << " " << unit << "); violated on "
        << Intervals(r.violated_intervals) << "\n";
    }
    if (!r.unresolved_intervals.empty()) {
      o << "          undecided on " << Intervals(r.unresolved_intervals)
        << " (margin within round-off of 0, or the depth / evaluation budget ran out)\n";
    }
  }
  const Verdict overall = io::ReportedOverall(in, results);
  o << "\n";
  for (const std::string& note : in.notes) o << "note: " << note << "\n";
  o << "overall: " << VerdictName(overall) << " (exit code " << io::VerifyExitCode(overall)
    << ")\n";
  return o.str();
}

PlotFigure VerifyPlotFigure(const io::VerifyInputs& in, const std::vector<ConditionResult>& results,
                            const std::vector<MarginCurveData>& curves) {
  std::string title = "vic verify: condition margins, " + PlotLiteral(in.condition_set) +
                      " conditions, ε = " + FormatNumber(in.eps, "%.4g") +
                      "\nschedule: " + PlotLiteral(in.schedule_source);
  if (!in.leg.empty()) title += "   leg: " + PlotLiteral(in.leg);
  return ConditionMarginFigure(title, results, curves);
}

void WriteVerifyPlot(const std::string& path, const io::VerifyInputs& in,
                     const std::vector<ConditionResult>& results,
                     const std::vector<MarginCurveData>& curves, bool overwrite) {
  WritePlotPng(path, VerifyPlotFigure(in, results, curves), overwrite);
}

}  // namespace vic::report
