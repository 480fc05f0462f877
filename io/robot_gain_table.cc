#include "vic/io/robot_gain_table.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "vic/format_number.h"
#include "vic/gain_table.h"
#include "vic/io/input_error.h"
#include "vic/io/schedule_io.h"
#include "vic/io/sha256.h"
#include "vic/limits.h"

namespace vic::io {

const char* const kGainTableMatrixField[3] = {"H_kg", "D_N_s_per_m", "K_N_per_m"};

int GainTableRows(const ImpedanceSchedule& s, double rate_Hz) {
  std::string why;
  const int rows = GainTableRowCount(rate_Hz, s.period_s(), &why);
  if (rows == 0) throw InputError("", "rate_Hz", why);
  return rows;
}

std::string ExportStatusLine(bool certified) {
  return certified ? "CERTIFIED: A1, C1-C4, Assumption 3 and Theorem 1 certified for all t "
                     "(Assumption 3 and Theorem 1 over the certificate's tube around the gait); "
                     "validation runs within the limits. See the certificate."
                   : "NOT CERTIFIED: this schedule failed certification or validation; see the "
                     "certificate's reasons before using it on a robot.";
}

std::vector<std::pair<int, int>> GainTableRowEntries(bool full) {
  if (!full) return {{0, 0}, {1, 1}, {2, 2}};
  return {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
}

Matrix3d MatrixFromGainTableRow(const std::vector<double>& row, bool full) {
  Matrix3d A = Matrix3d::Zero();
  const auto entries = GainTableRowEntries(full);
  for (std::size_t q = 0; q < entries.size(); ++q) {
    A(entries[q].first, entries[q].second) = row[q];
    A(entries[q].second, entries[q].first) = row[q];
  }
  return A;
}

std::string GainTableCsvText(const ImpedanceSchedule& s, double rate_Hz, bool certified) {
  const int rows = GainTableRows(s, rate_Hz);
  std::ostringstream comment;
  comment << "VIC gain table at " << FormatExact(rate_Hz)
          << " Hz: row k holds the gains for t = k / " << FormatExact(rate_Hz)
          << " s (mod the period).\n"
          << ExportStatusLine(certified);
  return GainTableToCsv(s, rows, kGainTableDigits, comment.str());
}

RobotGainTable TableFromCsv(const std::string& csv_text, double rate_Hz, bool certified) {
  const GainTableFile f = ParseGainTableCsv(csv_text, "(exported gain table)", std::nullopt);
  RobotGainTable t;
  t.certified = certified;
  t.rate_Hz = rate_Hz;
  t.period_s = f.table.period_s;
  t.alpha_per_s = f.table.alpha;
  t.full = f.full[0] || f.full[1] || f.full[2];
  t.table_sha256 = Sha256Hex(csv_text);
  t.H = f.table.H;
  t.D = f.table.D;
  t.K = f.table.K;
  return t;
}

}  // namespace vic::io
