#pragma once
// The exports of a schedule, written by `vic design` and `vic export`, and
// read back here too (round trips are tested; a robot-side tool can use the
// readers as the reference). For an output prefix P (`vic design` uses
// DIR/ with the names in parentheses):
//
//   P.yaml             (schedule.yaml)     the schedule file (schedule_io.h): re-loadable by
//                                          `vic verify` and `vic simulate`
//   P.csv              (gain_table.csv)    the gain table at `rate_Hz` over one period
//                                          (schedule_io.h), 17 significant digits
//   P_params.yaml      (robot_params.yaml) the same table as a parameter file a robot's
//                                          controller loads (format below)
//   P.h                (gain_table.h)      the same table as C constant arrays for firmware
//   P_certificate.json (certificate.json)  what was checked and how it came out, with the
//                                          SHA-256 of the CSV and of every other export
//
// The three tables hold the same numbers, bit for bit: the parameter file
// and the header are printed from the CSV's rows after reading them back.
// Row k holds the gains for t = k / rate_Hz (mod the period): a controller
// ticking at rate_Hz uses row (tick mod rows).
//
// Robot parameter file:
//
//   vic_gain_schedule:
//     format_version: 1
//     certified: true            # false: NOT CERTIFIED (see the certificate)
//     rate_Hz: 500               # rows are 1/rate_Hz apart
//     period_s: 1                # rows = rate_Hz * period_s
//     rows: 500
//     alpha_per_s: 2.5           # the Lyapunov constant the certificate is for
//     entries: diagonal          # diagonal: [11, 22, 33]; full: [11, 12, 13, 22, 23, 33]
//     table_sha256: "..."        # of the CSV
//     H_kg: [[...], ...]         # one row per tick
//     D_N_s_per_m: [[...], ...]
//     K_N_per_m: [[...], ...]
//
// C header: VIC_GAIN_TABLE_{CERTIFIED, ROWS, ENTRIES, RATE_HZ, PERIOD_S,
// ALPHA_PER_S, SHA256} and `static const double vic_gain_table_H_kg[ROWS]
// [ENTRIES]` (likewise _D_N_s_per_m, _K_N_per_m).
//
// Every writer is atomic and refuses to replace a file without `overwrite`.

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vic/certifier.h"
#include "vic/designer/acceptance.h"
#include "vic/designer/design_problem.h"
#include "vic/designer/designer.h"
#include "vic/schedule.h"

namespace vic::io {

/// SHA-256 of `bytes` as 64 lowercase hex digits (OpenSSL EVP).
std::string Sha256Hex(const std::string& bytes);

/// Rows of a gain table at `rate_Hz` over one period of `s`. Throws
/// InputError (field `--rate`) unless rate * period is a whole number >= 2.
int GainTableRows(const ImpedanceSchedule& s, double rate_Hz);

/// A sampled gain table as the robot-side files hold it.
struct RobotGainTable {
  bool certified = false;
  double rate_Hz = 0.0;
  double period_s = 0.0;
  double alpha_per_s = 0.0;
  bool full = false;  ///< entries 11, 12, 13, 22, 23, 33 (else 11, 22, 33)
  std::string table_sha256;
  std::vector<Matrix3d> H, D, K;  ///< one per row, row k at t = k / rate_Hz
  int rows() const { return static_cast<int>(H.size()); }
};

/// What the certificate records besides the certifier's results.
struct ExportRecord {
  std::string tool;               ///< "vic 0.1.0"
  std::string schedule_source;    ///< where the schedule came from
  std::string problem;            ///< the design problem whose checks and scenarios were used
  design::Assessment assessment;  ///< certification and validation of the schedule
  /// Validation scenarios as run: name, dt, duration.
  std::vector<sim::Scenario> scenarios;
  design::ScenarioLimits limits;
  double eps = 0.0;
  std::string leg, gait;
  /// The design section (objectives, stages, seed); null for `vic export`.
  nlohmann::json design;
};

/// The record of a schedule assessed against `problem`.
ExportRecord MakeExportRecord(const design::DesignProblem& problem, const design::Assessment& a,
                              const std::vector<sim::Scenario>& validation_scenarios,
                              const std::string& tool, const std::string& schedule_source,
                              const std::string& problem_source);

/// Where each export goes.
struct ExportPaths {
  std::string schedule_yaml, table_csv, params_yaml, c_header, certificate_json;
  /// The files `formats` selects, in writing order.
  std::vector<std::string> Selected(const std::vector<std::string>& formats) const;
};

/// P.yaml, P.csv, P_params.yaml, P.h, P_certificate.json for prefix P.
ExportPaths ExportPathsForPrefix(const std::string& prefix);
/// DIR/schedule.yaml, DIR/gain_table.csv, DIR/robot_params.yaml,
/// DIR/gain_table.h, DIR/certificate.json.
ExportPaths ExportPathsInDirectory(const std::string& dir);

/// Export formats: "schedule", "csv", "yaml" (robot parameters), "header",
/// "certificate"; "all" is all five.
const std::vector<std::string>& ExportFormats();

/// Writes the selected exports of `s` with the table at `rate_Hz`. The
/// certificate, written last, lists the SHA-256 of every file written with
/// it. Every target is checked for clashes before anything is written.
/// Returns the paths written. Throws InputError.
std::vector<std::string> WriteExports(const ExportPaths& paths,
                                      const std::vector<std::string>& formats,
                                      const ImpedanceSchedule& s, double rate_Hz,
                                      const ExportRecord& record, bool overwrite);

// ---- the formats, one function each (WriteExports uses them) -------------

/// The gain table CSV text (schedule_io.h format, 17 significant digits).
std::string GainTableCsvText(const ImpedanceSchedule& s, double rate_Hz, bool certified);
/// The table as the CSV's rows read back (closing row dropped).
RobotGainTable TableFromCsv(const std::string& csv_text, double rate_Hz, bool certified);
std::string RobotParamsYamlText(const RobotGainTable& t, const std::string& leg);
std::string GainTableHeaderText(const RobotGainTable& t, const std::string& leg);
nlohmann::json CertificateJson(const ImpedanceSchedule& s, const ExportRecord& record,
                               const RobotGainTable& table, const nlohmann::json& files);

/// Reads a robot parameter file (text; `file` names it in errors).
RobotGainTable ParseRobotParamsYaml(const std::string& text, const std::string& file);
/// Reads a header written by GainTableHeaderText.
RobotGainTable ParseGainTableHeader(const std::string& text, const std::string& file);

/// The certificate's main facts, read back.
struct CertificateSummary {
  bool certified = false;
  std::string status;  ///< "certified" or "NOT CERTIFIED"
  double eps = 0.0;
  std::string condition_set;
  struct Condition {
    std::string id, verdict, method;
    double worst_margin = 0.0, worst_margin_time_s = 0.0;
  };
  std::vector<Condition> conditions;
  std::string table_sha256;
  double rate_Hz = 0.0;
  int rows = 0;
  double validation_objective_m = 0.0;
  struct Run {
    std::string name;
    bool ok = false;
    double rms_error_m = 0.0, max_error_m = 0.0, peak_contact_force_N = 0.0;
    std::array<double, 3> max_torque_Nm{0.0, 0.0, 0.0};
  };
  std::vector<Run> validation;
  nlohmann::json files;  ///< {"schedule": {"file", "sha256"}, ...}
};

CertificateSummary ParseCertificateJson(const std::string& text, const std::string& file);

// ---- pictures ------------------------------------------------------------

/// The PNGs `vic design` writes into DIR: schedule.png (H, D, K over the
/// gait cycle, designed against the best constant, with the Assumption 3
/// band), margins.png (every condition's margin over the cycle) and
/// validation.png (|e| and contact force of each validation scenario:
/// designed, best constant and the paper's Table 1).
std::vector<std::string> DesignPlotPaths(const std::string& dir);

void WriteDesignPlots(const std::string& dir, const design::DesignProblem& problem,
                      const design::DesignResult& result, bool overwrite);

}  // namespace vic::io
