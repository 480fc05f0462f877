#include "vic/io/design_export.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <future>
#include <sstream>

#include "vic/io/atomic_file.h"
#include "vic/io/input_error.h"
#include "vic/io/plot.h"
#include "vic/io/schedule_io.h"
#include "vic/io/verify_report.h"
#include "vic/io/yaml_util.h"

namespace vic::io {
namespace {

constexpr const char* kFormatAll = "all";
// Digits of every exported table entry: 17 significant digits read back as
// the same double.
constexpr int kTableDigits = 17;
// Points per curve of the schedule and margin plots.
constexpr int kPlotPoints = 500;

const char* const kMatrixField[3] = {"H_kg", "D_N_s_per_m", "K_N_per_m"};
const char* const kMatrixName[3] = {"H", "D", "K"};

std::string Exact(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// Labels without underscores: the plot's panel titles and keys are gnuplot
// enhanced text, where "_" makes a subscript of the next character.
std::string PlotText(std::string t) {
  const std::pair<const char*, const char*> words[] = {{"lambda_min", "\xce\xbbmin"},
                                                       {"lambda_max", "\xce\xbbmax"},
                                                       {"M_e", "Me"},
                                                       {"f_hat", "f-hat"}};
  for (const auto& w : words) {
    for (std::size_t p = t.find(w.first); p != std::string::npos; p = t.find(w.first, p)) {
      t.replace(p, std::strlen(w.first), w.second);
    }
  }
  std::replace(t.begin(), t.end(), '_', '-');
  // WritePlotPng's quoting of a ' inside a label is not one gnuplot reads.
  std::replace(t.begin(), t.end(), '\'', '"');
  return t;
}

// A YAML number for a person to read: whole numbers without an exponent
// ("500", not "5e+02"), others as FormatYamlNumber (exact round trip).
std::string Readable(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) {
    char b[32];
    std::snprintf(b, sizeof b, "%.0f", v);
    return b;
  }
  return FormatYamlNumber(v);
}

std::string Short(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// Entry (i, j) pairs of a row: the diagonal, or the upper triangle.
std::vector<std::pair<int, int>> RowEntries(bool full) {
  if (!full) return {{0, 0}, {1, 1}, {2, 2}};
  return {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
}

Matrix3d MatrixFromRow(const std::vector<double>& row, bool full) {
  Matrix3d A = Matrix3d::Zero();
  const auto entries = RowEntries(full);
  for (std::size_t q = 0; q < entries.size(); ++q) {
    A(entries[q].first, entries[q].second) = row[q];
    A(entries[q].second, entries[q].first) = row[q];
  }
  return A;
}

std::string StatusLine(bool certified) {
  return certified ? "CERTIFIED: A1, C1-C4 certified for all t (Weyl bound between samples); "
                     "Assumption 3 and Theorem 1 sampled along the gait; validation runs within "
                     "the limits. See the certificate."
                   : "NOT CERTIFIED: this schedule failed certification or validation; see the "
                     "certificate's reasons before using it on a robot.";
}

nlohmann::json RunJson(const sim::Scenario& s, const design::ScenarioRun& r) {
  return {{"name", s.name},
          {"ok", r.ok},
          {"failure", r.ok ? nlohmann::json(nullptr) : nlohmann::json(r.failure)},
          {"dt_s", s.integration.dt_s},
          {"duration_s", s.integration.duration_s},
          {"samples", r.samples},
          {"rms_error_m", r.rms_error_m},
          {"max_error_m", r.max_error_m},
          {"rms_force_error_N", r.rms_force_error_N},
          {"peak_contact_force_N", r.peak_contact_force_N},
          {"max_torque_Nm", {r.max_torque_Nm[0], r.max_torque_Nm[1], r.max_torque_Nm[2]}}};
}

nlohmann::json LimitJson(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

std::string Sha256Hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  const bool ok = ctx && EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr) == 1 &&
                  EVP_DigestUpdate(ctx, bytes.data(), bytes.size()) == 1 &&
                  EVP_DigestFinal_ex(ctx, digest, &length) == 1;
  EVP_MD_CTX_free(ctx);
  if (!ok) throw std::runtime_error("SHA-256: OpenSSL's digest failed");
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

int GainTableRows(const ImpedanceSchedule& s, double rate_Hz) {
  if (!(std::isfinite(rate_Hz) && rate_Hz > 0.0))
    throw InputError("", "--rate", "expected a rate > 0 in Hz, got " + Exact(rate_Hz));
  const double rows = rate_Hz * s.period_s();
  const double rounded = std::round(rows);
  if (std::abs(rows - rounded) > 1e-6 * rows || rounded < 2) {
    throw InputError("", "--rate",
                     "rate * period must be a whole number of rows >= 2: " + Exact(rate_Hz) +
                         " Hz * " + Exact(s.period_s()) + " s = " + Exact(rows));
  }
  return static_cast<int>(rounded);
}

ExportRecord MakeExportRecord(const design::DesignProblem& problem, const design::Assessment& a,
                              const std::vector<sim::Scenario>& validation_scenarios,
                              const std::string& tool, const std::string& schedule_source,
                              const std::string& problem_source) {
  ExportRecord r;
  r.tool = tool;
  r.schedule_source = schedule_source;
  r.problem = problem_source;
  r.assessment = a;
  r.scenarios = validation_scenarios;
  r.limits = problem.limits;
  r.eps = problem.eps;
  r.leg = "'" + problem.leg.name + "'";
  std::ostringstream g;
  g << "period " << problem.gait.period_s << " s, swing " << problem.gait.swing_s
    << " s, sampled every " << problem.trajectory_step_s * 1e3 << " ms";
  r.gait = g.str();
  r.design = nullptr;
  return r;
}

const std::vector<std::string>& ExportFormats() {
  static const std::vector<std::string> formats = {"schedule", "csv", "yaml", "header",
                                                   "certificate"};
  return formats;
}

std::vector<std::string> ExportPaths::Selected(const std::vector<std::string>& formats) const {
  auto has = [&](const char* f) {
    return std::find(formats.begin(), formats.end(), f) != formats.end() ||
           std::find(formats.begin(), formats.end(), kFormatAll) != formats.end();
  };
  std::vector<std::string> out;
  if (has("schedule")) out.push_back(schedule_yaml);
  if (has("csv")) out.push_back(table_csv);
  if (has("yaml")) out.push_back(params_yaml);
  if (has("header")) out.push_back(c_header);
  if (has("certificate")) out.push_back(certificate_json);
  return out;
}

ExportPaths ExportPathsForPrefix(const std::string& prefix) {
  return {prefix + ".yaml", prefix + ".csv", prefix + "_params.yaml", prefix + ".h",
          prefix + "_certificate.json"};
}

ExportPaths ExportPathsInDirectory(const std::string& dir) {
  const std::filesystem::path d(dir);
  return {(d / "schedule.yaml").string(), (d / "gain_table.csv").string(),
          (d / "robot_params.yaml").string(), (d / "gain_table.h").string(),
          (d / "certificate.json").string()};
}

std::string GainTableCsvText(const ImpedanceSchedule& s, double rate_Hz, bool certified) {
  const int rows = GainTableRows(s, rate_Hz);
  std::ostringstream comment;
  comment << "VIC gain table at " << Exact(rate_Hz) << " Hz: row k holds the gains for t = k / "
          << Exact(rate_Hz) << " s (mod the period).\n"
          << StatusLine(certified);
  return GainTableToCsv(s, rows, kTableDigits, comment.str());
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

std::string RobotParamsYamlText(const RobotGainTable& t, const std::string& leg) {
  std::ostringstream o;
  o << "# VIC gain schedule for the leg " << leg << ": H (kg), D (N s/m), K (N/m) at "
    << Readable(t.rate_Hz) << " Hz over one gait cycle of " << Readable(t.period_s) << " s.\n"
    << "# Row k holds the gains for t = k / rate_Hz (mod period_s): use row (tick mod rows).\n"
    << "# " << StatusLine(t.certified) << "\n"
    << "vic_gain_schedule:\n"
    << "  format_version: 1\n"
    << "  certified: " << (t.certified ? "true" : "false") << "\n"
    << "  rate_Hz: " << Readable(t.rate_Hz) << "\n"
    << "  period_s: " << Readable(t.period_s) << "\n"
    << "  rows: " << t.rows() << "\n"
    << "  alpha_per_s: " << FormatYamlNumber(t.alpha_per_s) << "\n"
    << "  entries: " << (t.full ? "full     # [11, 12, 13, 22, 23, 33]" : "diagonal # [11, 22, 33]")
    << "\n"
    << "  table_sha256: \"" << t.table_sha256 << "\"   # of the gain table CSV\n";
  const std::vector<Matrix3d>* m[3] = {&t.H, &t.D, &t.K};
  const auto entries = RowEntries(t.full);
  for (int k = 0; k < 3; ++k) {
    o << "  " << kMatrixField[k] << ":\n";
    for (const Matrix3d& A : *m[k]) {
      o << "    - [";
      for (std::size_t q = 0; q < entries.size(); ++q) {
        o << (q ? ", " : "") << FormatYamlNumber(A(entries[q].first, entries[q].second));
      }
      o << "]\n";
    }
  }
  return o.str();
}

RobotGainTable ParseRobotParamsYaml(const std::string& text, const std::string& file) {
  const YamlNode root = YamlNode::LoadString(text, file);
  root.CheckKeys({"vic_gain_schedule"});
  const YamlNode n = root.Required("vic_gain_schedule");
  n.CheckKeys({"format_version", "certified", "rate_Hz", "period_s", "rows", "alpha_per_s",
               "entries", "table_sha256", "H_kg", "D_N_s_per_m", "K_N_per_m"});
  const YamlNode version = n.Required("format_version");
  if (version.Unsigned() != 1) version.Fail("expected format_version 1");
  RobotGainTable t;
  t.certified = n.Required("certified").Bool();
  t.rate_Hz = n.Required("rate_Hz").Positive("Hz");
  t.period_s = n.Required("period_s").Positive("s");
  const YamlNode rows_node = n.Required("rows");
  const std::uint64_t rows = rows_node.Unsigned();
  t.alpha_per_s = n.Required("alpha_per_s").Number("1/s");
  t.full = n.Required("entries").OneOf({"diagonal", "full"}) == "full";
  t.table_sha256 = n.Required("table_sha256").String();
  std::vector<Matrix3d>* m[3] = {&t.H, &t.D, &t.K};
  const std::size_t width = t.full ? 6 : 3;
  for (int k = 0; k < 3; ++k) {
    const YamlNode list = n.Required(kMatrixField[k]);
    for (const YamlNode& row : list.Elements()) {
      const std::vector<YamlNode> e = row.Elements();
      if (e.size() != width)
        row.Fail("expected " + std::to_string(width) + " entries per row, got " +
                 std::to_string(e.size()));
      std::vector<double> values;
      for (const YamlNode& v : e) values.push_back(v.Number(""));
      m[k]->push_back(MatrixFromRow(values, t.full));
    }
    if (m[k]->size() != rows)
      list.Fail("expected rows = " + std::to_string(rows) + " rows, got " +
                std::to_string(m[k]->size()));
  }
  if (std::abs(t.rate_Hz * t.period_s - static_cast<double>(rows)) >
      1e-6 * static_cast<double>(rows))
    rows_node.Fail("expected rows = rate_Hz * period_s");
  return t;
}

std::string GainTableHeaderText(const RobotGainTable& t, const std::string& leg) {
  std::ostringstream o;
  o << "/* VIC gain schedule for the leg " << leg << ", generated by vic.\n"
    << " * H in kg, D in N s/m, K in N/m; row k holds the gains for t = k / "
       "VIC_GAIN_TABLE_RATE_HZ\n"
    << " * (mod VIC_GAIN_TABLE_PERIOD_S): use row (tick % VIC_GAIN_TABLE_ROWS).\n"
    << " * Entries per row: "
    << (t.full ? "11, 12, 13, 22, 23, 33 (symmetric)" : "11, 22, 33 (diagonal)") << ".\n * "
    << StatusLine(t.certified) << "\n */\n"
    << "#ifndef VIC_GAIN_TABLE_H_\n#define VIC_GAIN_TABLE_H_\n\n"
    << "#define VIC_GAIN_TABLE_CERTIFIED " << (t.certified ? 1 : 0) << "\n"
    << "#define VIC_GAIN_TABLE_ROWS " << t.rows() << "\n"
    << "#define VIC_GAIN_TABLE_ENTRIES " << (t.full ? 6 : 3) << "\n"
    << "#define VIC_GAIN_TABLE_RATE_HZ " << Exact(t.rate_Hz) << "\n"
    << "#define VIC_GAIN_TABLE_PERIOD_S " << Exact(t.period_s) << "\n"
    << "#define VIC_GAIN_TABLE_ALPHA_PER_S " << Exact(t.alpha_per_s) << "\n"
    << "#define VIC_GAIN_TABLE_SHA256 \"" << t.table_sha256 << "\" /* of the gain table CSV */\n";
  const std::vector<Matrix3d>* m[3] = {&t.H, &t.D, &t.K};
  const auto entries = RowEntries(t.full);
  for (int k = 0; k < 3; ++k) {
    o << "\nstatic const double vic_gain_table_" << kMatrixField[k]
      << "[VIC_GAIN_TABLE_ROWS][VIC_GAIN_TABLE_ENTRIES] = {\n";
    for (const Matrix3d& A : *m[k]) {
      o << "    {";
      for (std::size_t q = 0; q < entries.size(); ++q) {
        o << (q ? ", " : "") << Exact(A(entries[q].first, entries[q].second));
      }
      o << "},\n";
    }
    o << "};\n";
  }
  o << "\n#endif /* VIC_GAIN_TABLE_H_ */\n";
  return o.str();
}

RobotGainTable ParseGainTableHeader(const std::string& text, const std::string& file) {
  auto fail = [&](const std::string& field, const std::string& m) -> void {
    throw InputError(file, field, m);
  };
  auto define = [&](const std::string& name) {
    const std::string key = "#define " + name + " ";
    const std::size_t p = text.find(key);
    if (p == std::string::npos) fail(name, "missing #define");
    const std::size_t end = text.find('\n', p);
    return text.substr(p + key.size(), end - p - key.size());
  };
  auto number = [&](const std::string& name) {
    const std::string v = define(name);
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str()) fail(name, "expected a number, got '" + v + "'");
    return x;
  };
  RobotGainTable t;
  t.certified = number("VIC_GAIN_TABLE_CERTIFIED") != 0.0;
  const int rows = static_cast<int>(number("VIC_GAIN_TABLE_ROWS"));
  const int width = static_cast<int>(number("VIC_GAIN_TABLE_ENTRIES"));
  if (width != 3 && width != 6) fail("VIC_GAIN_TABLE_ENTRIES", "expected 3 or 6");
  t.full = width == 6;
  t.rate_Hz = number("VIC_GAIN_TABLE_RATE_HZ");
  t.period_s = number("VIC_GAIN_TABLE_PERIOD_S");
  t.alpha_per_s = number("VIC_GAIN_TABLE_ALPHA_PER_S");
  const std::string sha = define("VIC_GAIN_TABLE_SHA256");
  const std::size_t q0 = sha.find('"'), q1 = sha.find('"', q0 + 1);
  if (q0 == std::string::npos || q1 == std::string::npos)
    fail("VIC_GAIN_TABLE_SHA256", "expected a quoted string");
  t.table_sha256 = sha.substr(q0 + 1, q1 - q0 - 1);
  std::vector<Matrix3d>* m[3] = {&t.H, &t.D, &t.K};
  for (int k = 0; k < 3; ++k) {
    const std::string name = std::string("vic_gain_table_") + kMatrixField[k];
    const std::size_t p = text.find(name + "[");
    if (p == std::string::npos) fail(name, "missing array");
    const std::size_t open = text.find("= {", p);
    const std::size_t close = text.find("};", p);
    if (open == std::string::npos || close == std::string::npos) fail(name, "malformed array");
    std::size_t pos = open + 3;
    for (;;) {
      const std::size_t b = text.find('{', pos);
      if (b == std::string::npos || b > close) break;
      const std::size_t e = text.find('}', b);
      std::vector<double> row;
      const char* c = text.c_str() + b + 1;
      const char* row_end = text.c_str() + e;
      while (c < row_end) {
        char* end = nullptr;
        const double v = std::strtod(c, &end);
        if (end == c) fail(name, "expected a number in row " + std::to_string(m[k]->size()));
        row.push_back(v);
        c = end;
        while (c < row_end && (*c == ',' || *c == ' ')) ++c;
      }
      if (static_cast<int>(row.size()) != width)
        fail(name, "row " + std::to_string(m[k]->size()) + " has " + std::to_string(row.size()) +
                       " entries, expected " + std::to_string(width));
      m[k]->push_back(MatrixFromRow(row, t.full));
      pos = e + 1;
    }
    if (static_cast<int>(m[k]->size()) != rows)
      fail(name, "expected " + std::to_string(rows) + " rows, got " + std::to_string(m[k]->size()));
  }
  return t;
}

nlohmann::json CertificateJson(const ImpedanceSchedule& s, const ExportRecord& record,
                               const RobotGainTable& table, const nlohmann::json& files) {
  const design::Assessment& a = record.assessment;
  VerifyInputs in;
  in.schedule_source = record.schedule_source;
  in.schedule = s;
  in.condition_set = "rederived";
  in.eps = record.eps;
  in.leg = record.leg;
  in.gait = record.gait;
  for (const ConditionResult& r : a.results) {
    if (r.id == ConditionId::kT1)
      in.notes.push_back("Theorem 1 checked for the scenarios' observer gain");
  }
  const nlohmann::json v = VerifyReportJson(in, a.results);
  nlohmann::json j;
  j["format"] = "vic-certificate";
  j["format_version"] = 1;
  j["status"] = a.accepted() ? "certified" : "NOT CERTIFIED";
  j["certified"] = a.accepted();
  j["tool"] = record.tool;
  j["problem"] = record.problem;
  j["schedule"] = v["schedule"];
  nlohmann::json checks = v["checks"];
  checks["method"] =
      "A1, C1-C4: certified for all t by sampling with Weyl's bound between samples and adaptive "
      "splitting (SPEC 9); Assumption 3 and Theorem 1: sampled along the desired gait";
  j["checks"] = checks;
  j["conditions"] = v["conditions"];
  j["certifier_verdict"] = v["overall"];
  j["reasons"] = a.reasons;
  j["notes"] = a.notes;
  j["gain_table"] = {{"sha256", table.table_sha256},
                     {"rate_Hz", table.rate_Hz},
                     {"rows", table.rows()},
                     {"period_s", table.period_s},
                     {"alpha_per_s", table.alpha_per_s},
                     {"entries", table.full ? "full" : "diagonal"},
                     {"significant_digits", kTableDigits}};
  j["files"] = files;
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < a.validation.runs.size() && i < record.scenarios.size(); ++i) {
    runs.push_back(RunJson(record.scenarios[i], a.validation.runs[i]));
  }
  j["validation"] = {
      {"objective_m",
       a.validation.ok ? nlohmann::json(a.validation.objective_m()) : nlohmann::json(nullptr)},
      {"objective",
       "sqrt(sum_s w_s mean_k |e(t_k)|^2 (+ weighted force-error and effort terms)), "
       "m, at the scenarios' control ticks"},
      {"within_limits", a.validation_ok},
      {"limits",
       {{"peak_contact_force_N", LimitJson(record.limits.peak_contact_force_N)},
        {"max_torque_Nm",
         {LimitJson(record.limits.max_torque_Nm[0]), LimitJson(record.limits.max_torque_Nm[1]),
          LimitJson(record.limits.max_torque_Nm[2])}}}},
      {"scenarios", runs}};
  j["design"] = record.design;
  return j;
}

CertificateSummary ParseCertificateJson(const std::string& text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "", std::string("malformed JSON: ") + e.what());
  }
  auto get = [&](const nlohmann::json& node, const char* key,
                 const std::string& path) -> const nlohmann::json& {
    if (!node.is_object() || !node.contains(key))
      throw InputError(file, path + key, "missing field");
    return node.at(key);
  };
  CertificateSummary c;
  try {
    if (get(j, "format", "") != "vic-certificate")
      throw InputError(file, "format", "not a vic certificate");
    c.certified = get(j, "certified", "").get<bool>();
    c.status = get(j, "status", "").get<std::string>();
    const nlohmann::json& checks = get(j, "checks", "");
    c.eps = get(checks, "eps", "checks.").get<double>();
    c.condition_set = get(checks, "condition_set", "checks.").get<std::string>();
    for (const nlohmann::json& r : get(j, "conditions", "")) {
      c.conditions.push_back({get(r, "id", "conditions[].").get<std::string>(),
                              get(r, "verdict", "conditions[].").get<std::string>(),
                              get(r, "method", "conditions[].").get<std::string>(),
                              get(r, "worst_margin", "conditions[].").get<double>(),
                              get(r, "worst_margin_time_s", "conditions[].").get<double>()});
    }
    const nlohmann::json& table = get(j, "gain_table", "");
    c.table_sha256 = get(table, "sha256", "gain_table.").get<std::string>();
    c.rate_Hz = get(table, "rate_Hz", "gain_table.").get<double>();
    c.rows = get(table, "rows", "gain_table.").get<int>();
    const nlohmann::json& validation = get(j, "validation", "");
    const nlohmann::json& objective = get(validation, "objective_m", "validation.");
    c.validation_objective_m = objective.is_null() ? std::nan("") : objective.get<double>();
    for (const nlohmann::json& r : get(validation, "scenarios", "validation.")) {
      CertificateSummary::Run run;
      run.name = get(r, "name", "validation.scenarios[].").get<std::string>();
      run.ok = get(r, "ok", "validation.scenarios[].").get<bool>();
      run.rms_error_m = get(r, "rms_error_m", "validation.scenarios[].").get<double>();
      run.max_error_m = get(r, "max_error_m", "validation.scenarios[].").get<double>();
      run.peak_contact_force_N =
          get(r, "peak_contact_force_N", "validation.scenarios[].").get<double>();
      const nlohmann::json& tau = get(r, "max_torque_Nm", "validation.scenarios[].");
      for (int i = 0; i < 3; ++i) run.max_torque_Nm[i] = tau.at(i).get<double>();
      c.validation.push_back(run);
    }
    c.files = get(j, "files", "");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "", std::string("unexpected certificate content: ") + e.what());
  }
  return c;
}

std::vector<std::string> WriteExports(const ExportPaths& paths,
                                      const std::vector<std::string>& formats,
                                      const ImpedanceSchedule& s, double rate_Hz,
                                      const ExportRecord& record, bool overwrite) {
  const std::vector<std::string> selected = paths.Selected(formats);
  for (const std::string& p : selected) CheckWritable(p, overwrite);
  auto wanted = [&](const std::string& p) {
    return std::find(selected.begin(), selected.end(), p) != selected.end();
  };
  const bool certified = record.assessment.accepted();
  const std::string leg = record.leg;
  // Everything is composed before the first file is written.
  const std::string schedule_text =
      ScheduleToYaml(s, std::string("VIC gain schedule exported by ") + record.tool + " from " +
                            record.schedule_source + ".\n" + StatusLine(certified));
  const std::string csv = GainTableCsvText(s, rate_Hz, certified);
  const RobotGainTable table = TableFromCsv(csv, rate_Hz, certified);
  const std::string params = RobotParamsYamlText(table, leg);
  const std::string header = GainTableHeaderText(table, leg);
  nlohmann::json files = nlohmann::json::object();
  auto entry = [&](const char* key, const std::string& path, const std::string& text) {
    files[key] = {
        {"file", wanted(path) ? nlohmann::json(std::filesystem::path(path).filename().string())
                              : nlohmann::json(nullptr)},
        {"sha256", Sha256Hex(text)}};
  };
  entry("schedule", paths.schedule_yaml, schedule_text);
  entry("gain_table", paths.table_csv, csv);
  entry("robot_params", paths.params_yaml, params);
  entry("c_header", paths.c_header, header);
  const std::string certificate = CertificateJson(s, record, table, files).dump(2) + "\n";
  std::vector<std::string> written;
  auto write = [&](const std::string& path, const std::string& text) {
    if (!wanted(path)) return;
    WriteFileAtomically(path, text, overwrite);
    written.push_back(path);
  };
  write(paths.schedule_yaml, schedule_text);
  write(paths.table_csv, csv);
  write(paths.params_yaml, params);
  write(paths.c_header, header);
  write(paths.certificate_json, certificate);
  return written;
}

// ---- pictures ----------------------------------------------------------------

std::vector<std::string> DesignPlotPaths(const std::string& dir) {
  const std::filesystem::path d(dir);
  return {(d / "schedule.png").string(), (d / "margins.png").string(),
          (d / "validation.png").string()};
}

namespace {

PlotPanel SchedulePanel(int m, const design::DesignResult& r, const TrajectoryProfile& profile) {
  static const char* const units[3] = {"kg", "N s/m", "N/m"};
  static const char* const titles[3] = {"target inertia H(t)", "target damping D(t)",
                                        "target stiffness K(t)"};
  PlotPanel p;
  p.title = std::string(titles[m]) + ", diagonal entries";
  p.xlabel = "t in the gait cycle (s)";
  p.ylabel = std::string(kMatrixName[m]) + " (" + units[m] + ")";
  const double T = 2.0 * M_PI / r.variable.assessment.schedule.omega_rad_per_s;
  auto add = [&](const ImpedanceSchedule& s, const std::string& who, const char* style) {
    const FourierMatrixSeries<double>* series[3] = {&s.H, &s.D, &s.K};
    for (int i = 0; i < 3; ++i) {
      PlotSeries line;
      line.label = who + " " + kMatrixName[m] + std::to_string(i + 1) + std::to_string(i + 1);
      line.style = style;
      for (int k = 0; k <= kPlotPoints; ++k) {
        const double t = T * k / kPlotPoints;
        line.x.push_back(t);
        line.y.push_back(series[m]->Evaluate(s.omega_rad_per_s, t)(i, i));
      }
      p.series.push_back(line);
    }
  };
  add(r.variable.assessment.schedule, "designed", "lines");
  if (r.constant && r.constant->feasible)
    add(r.constant->assessment.schedule, "constant", "lines dt 2");
  if (m == 0) {
    PlotSeries lo, hi;
    lo.label = PlotText("lambda_min(M_e), Assumption 3");
    hi.label = PlotText("lambda_max(M_e), Assumption 3");
    lo.style = hi.style = "lines lc rgb 'gray' dt 3";
    for (int j = 0; j < profile.samples(); ++j) {
      lo.x.push_back(profile.step_s * j);
      hi.x.push_back(profile.step_s * j);
      lo.y.push_back(profile.me_min_kg[j]);
      hi.y.push_back(profile.me_max_kg[j]);
    }
    p.series.push_back(lo);
    p.series.push_back(hi);
  }
  return p;
}

}  // namespace

void WriteDesignPlots(const std::string& dir, const design::DesignProblem& problem,
                      const design::DesignResult& r, bool overwrite) {
  const std::vector<std::string> paths = DesignPlotPaths(dir);
  for (const std::string& p : paths) CheckWritable(p, overwrite);
  const std::string who = problem.name;

  // 1. The schedules over one gait cycle.
  std::vector<PlotPanel> schedule;
  for (int m = 0; m < 3; ++m) schedule.push_back(SchedulePanel(m, r, r.profile));

  // 2. Every condition's margin over the cycle (the certifier's results).
  std::vector<PlotPanel> margins;
  const std::vector<Matrix3d> gains = design::ObserverGains(problem);
  const Matrix3d X = gains.empty() ? Matrix3d(0.01 * Matrix3d::Identity()) : gains.front();
  for (const ConditionResult& c : r.variable.assessment.results) {
    PlotPanel p;
    p.title = PlotText(std::string(ConditionName(c.id)) + ": " + ConditionFormula(c.id) + " - " +
                       VerdictName(c.verdict) + " (" + MethodName(c.method) + ")");
    p.xlabel = "t (s)";
    p.ylabel = PlotText(std::string("lambda_min - eps (") + ConditionUnit(c.id) + ")");
    PlotSeries curve, zero;
    curve.label = "designed schedule";
    MarginCurve(r.variable.assessment.schedule, &r.profile, X, c, kPlotPoints, &curve.x, &curve.y);
    zero.label = "0";
    zero.style = "lines lc rgb 'black' dt 2";
    if (!curve.x.empty()) {
      zero.x = {curve.x.front(), curve.x.back()};
      zero.y = {0.0, 0.0};
    }
    p.series = {curve, zero};
    margins.push_back(p);
  }

  // 3. The validation runs: designed against best constant, scenario by
  // scenario; then the paper's Table 1 on its own scale (it diverges or
  // flails by hundreds of mm, which would flatten the others).
  std::vector<PlotPanel> validation;
  struct Who {
    const design::Assessment* a;
    std::string label;
  };
  std::vector<Who> runs = {{&r.variable.assessment, "designed"}};
  if (r.constant && r.constant->feasible)
    runs.push_back({&r.constant->assessment, "best constant"});
  auto error_series = [](const design::Assessment& a, std::size_t i, const std::string& label) {
    PlotSeries e;
    if (i >= a.traces.size()) return e;
    const design::Trace& trace = a.traces[i];
    const design::ScenarioRun& run = a.validation.runs[i];
    e.label =
        label + (run.ok ? " (rms " + Short(run.rms_error_m * 1e3) + " mm)"
                        : " (stopped at " + Short(trace.empty() ? 0.0 : trace.back().t_s) + " s)");
    for (const design::TraceSample& s : trace) {
      e.x.push_back(s.t_s);
      e.y.push_back((s.foot_m - s.desired_foot_m).norm() * 1e3);
    }
    return e;
  };
  PlotPanel paper;
  paper.title = "paper Table 1 schedule: foot tracking error |e| (its own scale)";
  paper.xlabel = "t (s)";
  paper.ylabel = "|e| (mm)";
  for (std::size_t i = 0; i < problem.scenarios.size(); ++i) {
    const std::string name = problem.scenarios[i].scenario.name;
    PlotPanel error, force;
    error.title = PlotText("scenario " + name + ": foot tracking error |e|");
    error.xlabel = "t (s)";
    error.ylabel = "|e| (mm)";
    force.title = PlotText("scenario " + name +
                           ": contact force |f| (solid) and its estimate |f_hat| (dashed)");
    force.xlabel = "t (s)";
    force.ylabel = "force (N)";
    bool contact = false;
    for (const Who& w : runs) {
      error.series.push_back(error_series(*w.a, i, w.label));
      if (i >= w.a->traces.size()) continue;
      PlotSeries f, fh;
      f.label = w.label + " |f|";
      fh.label = PlotText(w.label + " |f_hat|");
      fh.style = "lines dt 2";
      for (const design::TraceSample& s : w.a->traces[i]) {
        f.x.push_back(s.t_s);
        f.y.push_back(s.force_N.norm());
        fh.x.push_back(s.t_s);
        fh.y.push_back(s.force_hat_N.norm());
        contact = contact || s.force_N.norm() > 0.0;
      }
      force.series.push_back(f);
      force.series.push_back(fh);
    }
    validation.push_back(error);
    if (contact) validation.push_back(force);
    paper.series.push_back(error_series(r.paper, i, PlotText(name)));
  }
  validation.push_back(paper);
  // The three gnuplot runs are independent: run them side by side.
  auto schedule_job = std::async(std::launch::async, [&] {
    WritePlotPng(paths[0], "Designed schedule (solid) and best constant schedule (dashed): " + who,
                 schedule, overwrite);
  });
  auto margins_job = std::async(std::launch::async, [&] {
    WritePlotPng(paths[1], "Condition margins of the designed schedule: " + who, margins,
                 overwrite);
  });
  WritePlotPng(paths[2], "Validation runs: designed, best constant and paper Table 1 schedules",
               validation, overwrite);
  schedule_job.get();
  margins_job.get();
}

}  // namespace vic::io
