#pragma once
// The gain table an export holds: the schedule sampled at `rate_Hz` over one
// period, as the CSV (schedule_io.h's format, 17 significant digits) and,
// printed from the CSV's rows after reading them back, the robot parameter
// file (ros2_params_yaml.h) and the C header (gain_table_header.h). The
// three files therefore hold the same numbers, bit for bit. Row k holds the
// gains for t = k / rate_Hz (mod the period): a controller ticking at
// rate_Hz uses row (tick mod rows).

#include <string>
#include <utility>
#include <vector>

#include "vic/schedule.h"
#include "vic/types.h"

namespace vic::io {

/// Significant digits of every exported table entry: 17 read back as the
/// same double.
inline constexpr int kGainTableDigits = 17;

/// The matrices' field names in the robot-side files: "H_kg",
/// "D_N_s_per_m", "K_N_per_m".
extern const char* const kGainTableMatrixField[3];

/// Rows of a gain table at `rate_Hz` over one period of `s`. Throws
/// InputError (field `rate_Hz`) unless rate * period is a whole number >= 2
/// and at most limits::kMaxGainTableRows.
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

/// The gain table CSV text (schedule_io.h format, 17 significant digits).
std::string GainTableCsvText(const ImpedanceSchedule& s, double rate_Hz, bool certified);
/// The table as the CSV's rows read back (closing row dropped).
RobotGainTable TableFromCsv(const std::string& csv_text, double rate_Hz, bool certified);

/// The line every export carries about its status: certified (and how), or
/// NOT CERTIFIED with a pointer to the certificate's reasons.
std::string ExportStatusLine(bool certified);

/// Entry (i, j) pairs of a row: the diagonal, or the upper triangle (full).
std::vector<std::pair<int, int>> GainTableRowEntries(bool full);
/// The symmetric matrix whose GainTableRowEntries(full) are `row`.
Matrix3d MatrixFromGainTableRow(const std::vector<double>& row, bool full);

}  // namespace vic::io
