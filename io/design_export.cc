#include "vic/io/design_export.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "vic/io/gain_table_header.h"
#include "vic/io/robot_gain_table.h"
#include "vic/io/ros2_params_yaml.h"
#include "vic/io/schedule_io.h"
#include "vic/io/sha256.h"

namespace vic::io {
namespace {

// Every export format: its name for --format, its member of ExportPaths, and
// its file name after an output prefix and in a folder. In writing order
// (the certificate last: it seals the set).
struct ExportFormat {
  const char* name;
  std::string ExportPaths::*path;
  const char* after_prefix;
  const char* in_directory;
};
constexpr ExportFormat kExportFormats[] = {
    {"schedule", &ExportPaths::schedule_yaml, ".yaml", "schedule.yaml"},
    {"csv", &ExportPaths::table_csv, ".csv", "gain_table.csv"},
    {"ros2", &ExportPaths::ros2_params, "_ros2_params.yaml", "ros2_params.yaml"},
    {"header", &ExportPaths::c_header, ".h", "gain_table.h"},
    {"certificate", &ExportPaths::certificate_json, "_certificate.json", "certificate.json"},
};

}  // namespace

const std::vector<std::string>& ExportFormats() {
  static const std::vector<std::string> formats = [] {
    std::vector<std::string> names;
    for (const ExportFormat& f : kExportFormats) names.push_back(f.name);
    return names;
  }();
  return formats;
}

std::vector<std::string> ExportPaths::Selected(const std::vector<std::string>& formats) const {
  const bool all = std::find(formats.begin(), formats.end(), kAllExportFormats) != formats.end();
  std::vector<std::string> out;
  for (const ExportFormat& f : kExportFormats) {
    if (all || std::find(formats.begin(), formats.end(), f.name) != formats.end())
      out.push_back(this->*f.path);
  }
  return out;
}

ExportPaths ExportPathsForPrefix(const std::string& prefix) {
  ExportPaths p;
  for (const ExportFormat& f : kExportFormats) p.*f.path = prefix + f.after_prefix;
  return p;
}

ExportPaths ExportPathsInDirectory(const std::string& dir) {
  ExportPaths p;
  for (const ExportFormat& f : kExportFormats)
    p.*f.path = (std::filesystem::path(dir) / f.in_directory).string();
  return p;
}

std::vector<output::OutputFile> ExportPaths::Outputs(
    const std::vector<std::string>& formats) const {
  std::vector<output::OutputFile> out;
  for (const std::string& p : Selected(formats)) out.push_back({p, p == certificate_json});
  return out;
}

std::vector<std::string> WriteExports(const output::OutputSet& out, const ExportPaths& paths,
                                      const std::vector<std::string>& formats,
                                      const ImpedanceSchedule& s, double rate_Hz,
                                      const ExportRecord& record, const Ros2ParamsNames& ros2,
                                      const nlohmann::json& other_files) {
  const std::vector<std::string> selected = paths.Selected(formats);
  auto wanted = [&](const std::string& p) {
    return std::find(selected.begin(), selected.end(), p) != selected.end();
  };
  const bool certified = record.assessment.accepted();
  const std::string leg = record.leg;
  // Everything is composed before the first file is written.
  const std::string schedule_text =
      ScheduleToYaml(s, std::string("VIC gain schedule exported by ") + record.tool + " from " +
                            record.schedule_source + ".\n" + ExportStatusLine(certified)) +
      record.certified_for_yaml;
  const std::string csv = GainTableCsvText(s, rate_Hz, certified);
  const RobotGainTable table = TableFromCsv(csv, rate_Hz, certified);
  const std::string header = GainTableHeaderText(table, leg);
  nlohmann::json files = other_files.is_object() ? other_files : nlohmann::json::object();
  auto entry = [&](const char* key, const std::string& path, const std::string& text) {
    files[key] = CertificateFileEntry(
        wanted(path) ? std::filesystem::path(path).filename().string() : std::string(), text);
  };
  entry("schedule", paths.schedule_yaml, schedule_text);
  entry("gain_table", paths.table_csv, csv);
  entry("c_header", paths.c_header, header);
  const std::string certificate = CertificateJson(s, record, table, files).dump(2) + "\n";
  // The parameter file names the certificate (which cannot name it back).
  // The record names the leg in quotes, as a report prints it ('name').
  const bool quoted = leg.size() >= 2 && leg.front() == '\'' && leg.back() == '\'';
  const std::string params = Ros2ParamsYamlText(
      {ros2, quoted ? leg.substr(1, leg.size() - 2) : leg, Sha256Hex(certificate), table});
  const std::map<std::string, const std::string*> text = {{"schedule", &schedule_text},
                                                          {"csv", &csv},
                                                          {"ros2", &params},
                                                          {"header", &header},
                                                          {"certificate", &certificate}};
  std::vector<std::string> written;
  for (const ExportFormat& f : kExportFormats) {
    const std::string& path = paths.*f.path;
    if (!wanted(path)) continue;
    out.Write(path, *text.at(f.name));
    written.push_back(path);
  }
  return written;
}

std::vector<std::string> WriteExports(const ExportPaths& paths,
                                      const std::vector<std::string>& formats,
                                      const ImpedanceSchedule& s, double rate_Hz,
                                      const ExportRecord& record, bool overwrite,
                                      const Ros2ParamsNames& ros2) {
  output::OutputSet out(paths.Outputs(formats), overwrite);
  WriteExports(out, paths, formats, s, rate_Hz, record, ros2);
  return out.Commit();
}

}  // namespace vic::io
