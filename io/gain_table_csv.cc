#include "vic/io/gain_table_csv.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <vector>

#include "schedule_text.h"
#include "vic/io/input_error.h"
#include "vic/io/input_file.h"
#include "vic/io/yaml_util.h"
#include "vic/limits.h"
#include "vic/output/write_file.h"

namespace vic::io {
namespace {

using internal::AllDiagonal;
using internal::kMatrixNames;
using internal::WriteComment;

// How closely a closing row at t0 + period must repeat the first row,
// relative to the matrix's largest |entry| over the table: a table printed
// with 7 or more significant digits passes, a table that is not periodic does not.
constexpr double kClosingRowRelTol = 1e-6;
// A last time within this fraction of the period of t0 + period is "at the period".
constexpr double kPeriodEndRelTol = 1e-9;

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Splits a line at commas into `out` (reused across lines: a 4000-row table
// is parsed without a stream per line), each field trimmed.
void SplitCommas(const std::string& line, std::vector<std::string>* out) {
  out->clear();
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    out->push_back(
        Trim(line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin)));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
}

// Reads `s` as a finite double into `out`; returns "" on success, else what
// is wrong with it: not a number, or a number a double cannot hold (beyond
// about 1.8e308, or so close to 0 that it underflows).
std::string NumberProblem(const std::string& s, double* out) {
  if (s.empty()) return "an empty field";
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return "not a number";
  if (errno == ERANGE) {
    return std::abs(v) <= DBL_MIN ? "too close to 0: it underflows a double, smallest normal " +
                                        FormatYamlNumber(DBL_MIN) + "; write 0 if 0 is meant"
                                  : "out of the range of a double, at most about " +
                                        FormatYamlNumber(DBL_MAX) + " in magnitude";
  }
  if (!std::isfinite(v)) return "not a finite number";
  *out = v;
  return "";
}

// `# key: value` header keys are one word of letters, digits and '_'.
bool IsHeaderKey(const std::string& k) {
  if (k.empty() || std::isdigit(static_cast<unsigned char>(k[0]))) return false;
  for (char c : k) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

std::string Location(int line) { return "line " + std::to_string(line); }

// A column of a matrix entry: H12 -> matrix 0, entry (0, 1).
struct EntryColumn {
  int matrix = -1;
  int row = 0, col = 0;
};

// Reads a table in the order of its lines (ReadLine: header comments, the
// row of column names, data rows), then settles what the lines leave open
// (Finish: the period and its closing row, alpha).
class GainTableCsvReader {
 public:
  GainTableCsvReader(const std::string& file, std::size_t lines) : file_(file) {
    table_.time_s.reserve(lines);
    table_.H.reserve(lines);
    table_.D.reserve(lines);
    table_.K.reserve(lines);
  }

  // One trimmed, non-empty line, numbered from 1.
  void ReadLine(const std::string& line, int line_no) {
    if (line[0] == '#') {
      ReadHeaderComment(line, line_no);
    } else if (names_.empty()) {
      ReadColumnNames(line, line_no);
    } else {
      ReadDataRow(line, line_no);
    }
  }

  GainTableFile Finish(std::optional<double> alpha) {
    if (names_.empty()) throw InputError(file_, "", "no header row (expected t,H11,H22,...)");
    const int n = static_cast<int>(table_.time_s.size());
    out_.rows_read = n;
    if (n == 0) throw InputError(file_, "", "no data rows after the header");
    if (SettlePeriod()) DropClosingRow();
    SettleAlpha(alpha);
    std::string error;
    if (!table_.IsValid(&error)) throw InputError(file_, "", error);
    out_.table = std::move(table_);
    return out_;
  }

 private:
  // A header comment `# key: value` (one word, then a colon). alpha and
  // period_s are read, once each; a key within typo distance of them
  // (`# period: 4`) is an error naming the near one; any other comment,
  // `# note: ...` included, is ignored.
  void ReadHeaderComment(const std::string& line, int line_no) {
    const std::string body = Trim(line.substr(1));
    const std::size_t colon = body.find(':');
    if (colon == std::string::npos) return;
    const std::string k = Trim(body.substr(0, colon));
    if (!IsHeaderKey(k)) return;
    const std::string field = Location(line_no) + ": " + k;
    const bool is_alpha = k == "alpha";
    if (!is_alpha && k != "period_s") {
      const std::string near = ClosestMatch(k, {"alpha", "period_s"});
      if (near.empty()) return;
      throw InputError(file_, field,
                       "unknown header key '" + k + "'; did you mean '" + near +
                           "'? (the header keys are alpha and period_s)");
    }
    int& first = is_alpha ? alpha_line_ : period_line_;
    if (first > 0) {
      throw InputError(file_, field,
                       "given twice (first at line " + std::to_string(first) + "); keep one");
    }
    first = line_no;
    const std::string value = Trim(body.substr(colon + 1));
    double v = 0.0;
    const std::string why = NumberProblem(value, &v);
    if (!why.empty() || (!is_alpha && !(v > 0.0))) {
      throw InputError(file_, field,
                       std::string("expected ") +
                           (is_alpha ? "a finite number in 1/s" : "a number > 0 in s") + ", got '" +
                           value + "'" + (why.empty() ? "" : " (" + why + ")"));
    }
    (is_alpha ? header_alpha_ : header_period_) = v;
  }

  // The header row names the columns.
  void ReadColumnNames(const std::string& line, int line_no) {
    SplitCommas(line, &names_);
    columns_.resize(names_.size());
    std::map<std::string, int> seen;
    for (std::size_t c = 0; c < names_.size(); ++c) {
      const std::string& n = names_[c];
      const std::string field = Location(line_no) + ", column " + std::to_string(c + 1);
      if (seen.count(n)) throw InputError(file_, field, "column '" + n + "' appears twice");
      seen[n] = 1;
      if (n == "t" || n == "t_s") {
        time_column_ = static_cast<int>(c);
        continue;
      }
      const char* letters = "HDK";
      const auto m = n.size() == 3 ? std::string(letters).find(n[0]) : std::string::npos;
      const bool digits = n.size() == 3 && n[1] >= '1' && n[1] <= '3' && n[2] >= '1' && n[2] <= '3';
      if (m == std::string::npos || !digits) {
        throw InputError(file_, field,
                         "unknown column '" + n +
                             "'; expected t and the entries of H, D, K as H11, H12, ... K33");
      }
      const int i = n[1] - '1', j = n[2] - '1';
      if (i > j) {
        throw InputError(file_, field,
                         "column '" + n + "': give the upper triangle (" + n[0] + n[2] + n[1] +
                             "), the matrices are symmetric");
      }
      columns_[c] = {static_cast<int>(m), i, j};
      present_[m][i][j] = true;
    }
    if (time_column_ < 0) {
      throw InputError(file_, Location(line_no), "no time column: expected a column named t (s)");
    }
    CheckMatrixColumns(line_no);
  }

  // Each matrix is given as its diagonal or as its whole upper triangle.
  void CheckMatrixColumns(int line_no) {
    for (int m = 0; m < 3; ++m) {
      int diag = 0, off = 0;
      for (int i = 0; i < 3; ++i) {
        for (int j = i; j < 3; ++j) (i == j ? diag : off) += present_[m][i][j] ? 1 : 0;
      }
      const std::string M = kMatrixNames[m];
      if (!(diag == 3 && (off == 0 || off == 3))) {
        throw InputError(file_, Location(line_no),
                         "columns of " + M + ": expected " + M + "11," + M + "22," + M +
                             "33 (diagonal) or " + M + "11," + M + "12," + M + "13," + M + "22," +
                             M + "23," + M + "33 (full symmetric)");
      }
      out_.full[m] = off == 3;
    }
  }

  void ReadDataRow(const std::string& line, int line_no) {
    SplitCommas(line, &fields_);
    if (fields_.size() != names_.size()) {
      throw InputError(file_, Location(line_no),
                       "expected " + std::to_string(names_.size()) +
                           " comma-separated values (as in the header), got " +
                           std::to_string(fields_.size()));
    }
    Matrix3d M[3] = {Matrix3d::Zero(), Matrix3d::Zero(), Matrix3d::Zero()};
    double t = 0.0;
    if (static_cast<int>(table_.time_s.size()) >= limits::kMaxGainTableRows) {
      throw InputError(file_, Location(line_no),
                       "more than " + std::to_string(limits::kMaxGainTableRows) +
                           " data rows, the limit of a gain table (src/vic/limits.h)");
    }
    for (std::size_t c = 0; c < fields_.size(); ++c) {
      double v = 0.0;
      const std::string why = NumberProblem(fields_[c], &v);
      if (!why.empty()) {
        throw InputError(file_, Location(line_no) + ", column " + names_[c],
                         "expected a finite number" +
                             std::string(static_cast<int>(c) == time_column_ ? " in s" : "") +
                             ", got '" + fields_[c] + "' (" + why + ")");
      }
      if (static_cast<int>(c) == time_column_) {
        t = v;
      } else if (std::abs(v) > limits::kMaxGainMagnitude) {
        throw InputError(file_, Location(line_no) + ", column " + names_[c],
                         "got " + fields_[c] + ", beyond the limit of " +
                             FormatYamlNumber(limits::kMaxGainMagnitude) +
                             " in magnitude (src/vic/limits.h)");
      } else {
        const EntryColumn& e = columns_[c];
        M[e.matrix](e.row, e.col) = M[e.matrix](e.col, e.row) = v;
      }
    }
    if (!table_.time_s.empty() && !(t > table_.time_s.back())) {
      std::ostringstream m;
      m << "expected a time > " << table_.time_s.back() << " s (times must strictly increase), got "
        << fields_[time_column_];
      throw InputError(file_, Location(line_no) + ", column " + names_[time_column_], m.str());
    }
    table_.time_s.push_back(t);
    table_.H.push_back(M[0]);
    table_.D.push_back(M[1]);
    table_.K.push_back(M[2]);
    row_lines_.push_back(line_no);
  }

  // The period (see the header of gain_table_csv.h); true if the last row
  // is the closing row at t0 + period.
  bool SettlePeriod() {
    const int n = static_cast<int>(table_.time_s.size());
    const double t0 = table_.time_s.front(), t_last = table_.time_s.back();
    if (header_period_) {
      table_.period_s = *header_period_;
      out_.period_from_header = true;
      if (t_last - t0 > table_.period_s * (1.0 + kPeriodEndRelTol)) {
        std::ostringstream m;
        m << "t = " << t_last << " s lies beyond t0 + period_s = " << t0 + table_.period_s
          << " s; a table holds one period";
        throw InputError(file_, Location(row_lines_.back()) + ", column t", m.str());
      }
      return std::abs(t_last - t0 - table_.period_s) <= kPeriodEndRelTol * table_.period_s;
    }
    if (n < 2) {
      throw InputError(file_, "",
                       "one row and no '# period_s: P' header: the period cannot be known");
    }
    table_.period_s = t_last - t0;
    return true;
  }

  // The closing row must repeat the first; it is dropped (GainTable holds
  // [t0, t0 + period)).
  void DropClosingRow() {
    if (table_.time_s.size() < 2) {
      throw InputError(file_, "", "the only row is the closing row at t0 + period");
    }
    const std::vector<Matrix3d>* mats[3] = {&table_.H, &table_.D, &table_.K};
    for (int m = 0; m < 3; ++m) {
      double scale = 0.0;
      for (const Matrix3d& A : *mats[m]) scale = std::max(scale, A.cwiseAbs().maxCoeff());
      const double gap = ((*mats[m]).back() - (*mats[m]).front()).cwiseAbs().maxCoeff();
      if (gap > kClosingRowRelTol * scale) {
        std::ostringstream msg;
        msg << "the row at t = " << table_.time_s.back()
            << " s = t0 + period must repeat the first row (a "
            << "periodic table), but " << kMatrixNames[m] << " differs by " << gap;
        if (!header_period_) {
          msg << "; without a '# period_s: P' header the period is the span of the times, so "
                 "either close the table with a copy of the first row or give the period";
        }
        throw InputError(file_, Location(row_lines_.back()), msg.str());
      }
    }
    table_.time_s.pop_back();
    table_.H.pop_back();
    table_.D.pop_back();
    table_.K.pop_back();
    out_.closing_row_dropped = true;
  }

  // The caller's alpha, else the header's.
  void SettleAlpha(std::optional<double> alpha) {
    if (alpha) {
      table_.alpha = *alpha;
    } else if (header_alpha_) {
      table_.alpha = *header_alpha_;
      out_.alpha_from_header = true;
    } else {
      throw InputError(file_, "alpha", "not given: add a '# alpha: A' line (A in 1/s)");
    }
  }

  const std::string& file_;
  GainTableFile out_;
  GainTable table_;
  std::optional<double> header_alpha_, header_period_;
  int alpha_line_ = 0, period_line_ = 0;  // where each header key was given
  std::vector<std::string> names_;
  std::vector<EntryColumn> columns_;
  int time_column_ = -1;
  bool present_[3][3][3] = {};
  std::vector<int> row_lines_;
  std::vector<std::string> fields_;  // reused across rows
};

}  // namespace

GainTableFile ParseGainTableCsv(const std::string& text, const std::string& file,
                                std::optional<double> alpha) {
  GainTableCsvReader reader(file, std::count(text.begin(), text.end(), '\n') + 1);
  // A UTF-8 byte order mark (spreadsheet exports write one) is not part of
  // the first column's name.
  const std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  int line_no = 0;
  for (std::size_t begin = start; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = Trim(text.substr(begin, end - begin));
    begin = end + 1;
    ++line_no;
    if (!line.empty()) reader.ReadLine(line, line_no);
  }
  return reader.Finish(alpha);
}

GainTableFile LoadGainTableCsv(const std::string& path, std::optional<double> alpha) {
  return ParseGainTableCsv(ReadInputFile(path, limits::kMaxCsvFileBytes, "CSV"), path, alpha);
}

std::string GainTableToCsv(const ImpedanceSchedule& s, int rows, int significant_digits,
                           const std::string& comment) {
  std::ostringstream o;
  WriteComment(o, comment);
  const double P = s.period_s();
  o << "# VIC gain table: H (kg), D (N s/m), K (N/m) sampled at " << rows
    << " equal steps over one period, t in s; the last row (t = period) repeats the first.\n";
  o << "# alpha: " << FormatYamlNumber(s.alpha) << "\n";
  o << "# period_s: " << FormatYamlNumber(P) << "\n";
  const FourierMatrixSeries<double>* series[3] = {&s.H, &s.D, &s.K};
  bool diagonal[3];
  o << "t";
  for (int m = 0; m < 3; ++m) {
    diagonal[m] = AllDiagonal(*series[m]);
    for (int i = 0; i < 3; ++i) {
      for (int j = i; j < 3; ++j) {
        if (diagonal[m] && i != j) continue;
        o << "," << kMatrixNames[m] << i + 1 << j + 1;
      }
    }
  }
  o << "\n";
  char buffer[40];
  auto number = [&](double v) {
    std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, v);
    return std::string(buffer);
  };
  std::string first_values;
  for (int r = 0; r <= rows; ++r) {
    const double t = (r == rows) ? P : r * P / rows;
    o << number(t);
    if (r == rows) {
      o << first_values << "\n";  // the closing row repeats the first exactly
      break;
    }
    std::ostringstream values;
    for (int m = 0; m < 3; ++m) {
      const Matrix3d A = series[m]->Evaluate(s.omega_rad_per_s, t);
      for (int i = 0; i < 3; ++i) {
        for (int j = i; j < 3; ++j) {
          if (diagonal[m] && i != j) continue;
          values << "," << number(A(i, j));
        }
      }
    }
    if (r == 0) first_values = values.str();
    o << values.str() << "\n";
  }
  return o.str();
}

void WriteGainTableCsv(const std::string& path, const ImpedanceSchedule& s, int rows,
                       int significant_digits, bool overwrite, const std::string& comment) {
  output::WriteFile(path, GainTableToCsv(s, rows, significant_digits, comment), overwrite);
}

}  // namespace vic::io
