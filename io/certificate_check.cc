#include "vic/io/certificate_check.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "vic/certifier.h"
#include "vic/format_number.h"
#include "vic/io/certificate_json.h"
#include "vic/io/certificate_trajectory.h"
#include "vic/io/gain_table_header.h"
#include "vic/io/input_error.h"
#include "vic/io/input_file.h"
#include "vic/io/json_input.h"
#include "vic/io/robot_gain_table.h"
#include "vic/io/schedule_io.h"
#include "vic/io/sha256.h"
#include "vic/limits.h"
#include "vic/stability_conditions.h"

namespace vic::io {
namespace {

// A recorded margin may differ from the re-checked one by round-off (the
// Weyl path's samples are doubles): this fraction of the condition's norm
// bound, beyond the width of the enclosure found again.
constexpr double kMarginRelSlack = 1e-9;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The fast path samples each condition on a grid of
// CertifierOptions::initial_intervals per period at least: some sample lies
// within period / (2 x that) of the minimum, where lambda_min (Lipschitz
// with the condition's derivative bound L) is at most L period / 128 above
// it. The recorded worst margin, the upper end of an enclosure refined from
// that grid's best sample, lies no higher; one further above the minimum is
// overstated.
constexpr double kSampleGridIntervals = 64.0;

// A file the certificate names: a plain file name in its folder (an
// absolute path or one with a folder, `..` included, is refused).
bool IsNameInFolder(const std::string& name) {
  const std::filesystem::path p(name);
  return !name.empty() && name != "." && name != ".." && p.filename().string() == name &&
         !p.is_absolute();
}

// Keys whose bytes the re-check needs after hashing them.
bool KeepsBytes(const std::string& key) {
  return key == "schedule" || key == "gain_table" || key == "robot_params" || key == "c_header";
}

ConditionSet ParseConditionSet(const std::string& name, const std::string& file) {
  ConditionSet set = ConditionSet::kRederived;
  if (FindConditionSet(name, &set)) return set;
  throw InputError(file, "checks.condition_set",
                   "'" + name + "', expected rederived, paper or both");
}

bool FindScheduleCondition(const std::string& name, ConditionId* id) {
  for (ConditionId c : ScheduleConditions(ConditionSet::kBoth)) {
    if (name == ConditionName(c)) {
      *id = c;
      return true;
    }
  }
  return false;
}

// The URDF a certificate's leg_provenance names (beside the certificate's
// folder, or absolute) against its recorded SHA-256: a finding, or nothing
// when the leg was not read from a URDF.
void RecheckUrdf(const JsonInput& in, const std::filesystem::path& dir, CertificateRecheck* r) {
  const nlohmann::json& j = in.root();
  if (!j.contains("leg_provenance") || !j["leg_provenance"].is_object()) return;
  const nlohmann::json& urdf = j["leg_provenance"].value("urdf", nlohmann::json());
  if (!urdf.is_object()) return;
  const std::string name = in.String(urdf, "path", "leg_provenance.urdf.");
  const std::string recorded = in.String(urdf, "sha256", "leg_provenance.urdf.");
  const std::filesystem::path path =
      std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : dir / name;
  const std::string item = "URDF " + name + ": SHA-256";
  try {
    const std::string actual =
        Sha256Hex(ReadInputFile(path.string(), limits::kMaxYamlFileBytes, "URDF"));
    r->findings.push_back({item, actual == recorded,
                           actual == recorded ? "matches " + recorded
                                              : "is " + actual + ", the certificate says " +
                                                    recorded + ": the robot description changed"});
  } catch (const InputError& e) {
    r->findings.push_back({item, false, e.what()});
  }
}

}  // namespace

bool CertificateRecheck::agrees() const {
  for (const CertificateFinding& f : findings) {
    if (!f.agrees) return false;
  }
  return !findings.empty();
}

bool CertificateRecheck::passes() const { return agrees() && status_certified; }

CertificateRecheck RecheckCertificate(const std::string& certificate_path,
                                      const ExactOptions& exact) {
  const std::string text =
      ReadInputFile(certificate_path, limits::kMaxCertificateBytes, "certificate");
  ParseCertificateJson(text, certificate_path);  // the format and its required fields
  const JsonInput in(text, certificate_path);
  const nlohmann::json& j = in.root();
  const std::filesystem::path dir = std::filesystem::path(certificate_path).parent_path();
  CertificateRecheck r;
  auto add = [&](const std::string& item, bool agrees, const std::string& detail) {
    r.findings.push_back({item, agrees, detail});
  };

  // 1. Every listed file against its SHA-256.
  std::map<std::string, std::string> bytes;  // key -> file contents (read and found)
  std::map<std::string, std::string> names;
  for (const auto& [key, entry] : in.Get(j, "files", "").items()) {
    if (!entry.contains("file") || entry["file"].is_null()) {
      r.not_checked.push_back(key + ": not exported with the certificate");
      continue;
    }
    if (!entry["file"].is_string()) {
      throw InputError(certificate_path, "files." + key + ".file", "expected a file name or null");
    }
    const std::string name = entry["file"].get<std::string>();
    const std::string recorded = in.String(entry, "sha256", "files." + key + ".");
    if (!IsNameInFolder(name)) {
      add(name + ": SHA-256", false,
          "not a file name in the certificate's folder (an absolute path or a path through "
          "another folder): a certificate vouches only for the files beside it");
      continue;
    }
    names[key] = name;
    const std::filesystem::path path = dir / name;
    std::string content;
    try {
      content = ReadInputFile(path.string(), limits::kMaxCsvFileBytes, "");
    } catch (const InputError& e) {
      std::error_code ec;
      add(name + ": SHA-256", false,
          std::filesystem::exists(std::filesystem::symlink_status(path, ec))
              ? std::string(e.what())
              : "the file is missing beside the certificate");
      continue;
    }
    const std::string actual = Sha256Hex(content);
    add(name + ": SHA-256", actual == recorded,
        actual == recorded ? "matches " + recorded
                           : "is " + actual + ", the certificate says " + recorded);
    if (KeepsBytes(key)) bytes[key] = std::move(content);
  }
  RecheckUrdf(in, dir, &r);
  if (!names.count("schedule")) {
    throw InputError(certificate_path, "files.schedule",
                     "names no schedule file: the verdicts cannot be re-checked (export the "
                     "schedule with the certificate)");
  }
  if (!bytes.count("schedule")) return r;  // missing: already a finding

  // 2. The schedule the files hold.
  const std::string schedule_path = (dir / names["schedule"]).string();
  ScheduleFile file;
  try {
    file = LoadScheduleFile(schedule_path);
  } catch (const InputError& e) {
    add(names["schedule"] + ": loads", false, e.what());
    return r;
  }
  const ImpedanceSchedule& s = file.schedule;
  const nlohmann::json& recorded = in.Get(j, "schedule", "");
  const double recorded_omega = in.Number(recorded, "omega_rad_per_s", "schedule.");
  const double recorded_alpha = in.Number(recorded, "alpha", "schedule.");
  const long recorded_harmonics = in.Integer(recorded, "harmonics", "schedule.");
  const int harmonics = std::max({s.H.harmonics(), s.D.harmonics(), s.K.harmonics()});
  const bool same = recorded_omega == s.omega_rad_per_s && recorded_alpha == s.alpha &&
                    recorded_harmonics == harmonics;
  add(names["schedule"] + ": w, alpha, harmonics", same,
      "w = " + FormatExact(s.omega_rad_per_s) + " rad/s, alpha = " + FormatExact(s.alpha) +
          " 1/s, " + std::to_string(harmonics) + " harmonics" +
          (same ? ""
                : "; the certificate says w = " + FormatExact(recorded_omega) +
                      ", alpha = " + FormatExact(recorded_alpha) + ", " +
                      std::to_string(recorded_harmonics) + " harmonics"));
  const nlohmann::json& table = in.Get(j, "gain_table", "");
  const double rate_Hz = in.Number(table, "rate_Hz", "gain_table.");
  const bool certified = in.Bool(j, "certified", "");
  const nlohmann::json& checks = in.Get(j, "checks", "");
  const std::string leg =
      in.Get(checks, "leg", "checks.").is_null() ? "" : in.String(checks, "leg", "checks.");
  try {
    const std::string csv = GainTableCsvText(s, rate_Hz, certified);
    const RobotGainTable t = TableFromCsv(csv, rate_Hz, certified);
    add("gain_table.sha256", t.table_sha256 == in.String(table, "sha256", "gain_table."),
        "the schedule's table hashes to " + t.table_sha256);
    const std::pair<const char*, std::string> regenerated[] = {
        {"gain_table", csv}, {"c_header", GainTableHeaderText(t, leg)}};
    for (const auto& [key, expected] : regenerated) {
      if (!bytes.count(key)) continue;
      add(names[key] + ": holds the schedule", bytes[key] == expected,
          bytes[key] == expected ? "identical to the schedule's export"
                                 : "differs from what the schedule exports");
    }
  } catch (const InputError& e) {
    add("gain table: regenerated from the schedule", false, e.what());
  }

  // 3. Each schedule condition's verdict and margins, decided again.
  const double eps = in.Number(checks, "eps", "checks.");
  CertifierOptions o;
  o.eps = eps;
  ExactOptions x = exact;
  x.use = ExactUse::kAlways;
  std::string why;
  if (!o.IsValid(&why) || !x.IsValid(&why)) throw InputError(certificate_path, "checks.eps", why);
  const std::string set_name = in.String(checks, "condition_set", "checks.");
  const std::vector<ConditionId> set =
      ScheduleConditions(ParseConditionSet(set_name, certificate_path));
  const std::set<std::string> trajectory = {ConditionName(ConditionId::kA3Lower),
                                            ConditionName(ConditionId::kA3Upper),
                                            ConditionName(ConditionId::kT1)};
  std::set<std::string> seen;
  bool all_pass = true;  // every recorded verdict certified or sampled-ok
  for (const nlohmann::json& c : in.Array(j, "conditions", "")) {
    const std::string name = in.String(c, "id", "conditions[].");
    const std::string recorded_verdict = in.String(c, "verdict", "conditions[].");
    all_pass = all_pass && (recorded_verdict == VerdictName(Verdict::kCertified) ||
                            recorded_verdict == VerdictName(Verdict::kSampledOk));
    if (!seen.insert(name).second) {
      add(name + ": listed once", false, "the certificate lists it more than once");
      continue;
    }
    ConditionId id;
    const bool schedule_condition = FindScheduleCondition(name, &id);
    if (!schedule_condition && !trajectory.count(name)) {
      add(name + ": a condition", false, "not a condition vic checks");
      continue;
    }
    if (schedule_condition && std::find(set.begin(), set.end(), id) == set.end()) {
      add(name + ": in the set", false,
          "not a condition of the set '" + set_name + "' the certificate names");
      continue;
    }
    if (!schedule_condition) {
      id = name == ConditionName(ConditionId::kT1)        ? ConditionId::kT1
           : name == ConditionName(ConditionId::kA3Upper) ? ConditionId::kA3Upper
                                                          : ConditionId::kA3Lower;
      RecheckTrajectoryCondition(c, id, s, file.leg, file.gait, eps, &r.findings, &r.not_checked);
      continue;
    }
    const ConditionResult d = DecideCondition(s, id, o, x);
    const std::string& verdict = recorded_verdict;
    add(name + ": verdict", verdict == VerdictName(d.verdict),
        std::string(VerdictName(d.verdict)) + " by the " + MethodName(d.method) + " path" +
            (verdict == VerdictName(d.verdict) ? "" : "; the certificate says " + verdict));
    // Both enclosures hold the true minimum (the exact bracket, or the Weyl
    // path's refined one beyond the exact path's size): they must meet.
    const double worst = in.NumberOrNull(c, "worst_margin", "conditions[].");
    const double worst_time = in.NumberOrNull(c, "worst_margin_time_s", "conditions[].");
    if (!std::isfinite(worst) || !std::isfinite(worst_time)) {
      add(name + ": margins", false, "the certificate gives no worst margin or no time for it");
      continue;
    }
    const PreparedCondition prepared(s, id);
    const double slack = d.margin_tolerance + kMarginRelSlack * prepared.norm_bound();
    // From above: a sample of the fast path's grid lies this close to the minimum.
    const double grid = prepared.derivative_bound() * s.period_s() / (2.0 * kSampleGridIntervals);
    bool ok = worst >= d.margin_lower_bound - slack;
    std::string detail = "the minimum margin is in [" + FormatExact(d.margin_lower_bound) + ", " +
                         FormatExact(d.worst_margin) + "] " + ConditionUnit(id);
    if (!ok) detail += "; the certificate's worst margin " + FormatExact(worst) + " lies below it";
    if (!(worst <= d.worst_margin + grid + slack)) {
      ok = false;
      detail += "; the certificate's worst margin " + FormatExact(worst) +
                " lies above it by more than a sampling grid allows (" + FormatExact(grid + slack) +
                ")";
    }
    const double at_time = std::isfinite(worst_time) ? prepared.Margin(worst_time, eps) : kNaN;
    if (!(std::abs(at_time - worst) <= slack + kMarginRelSlack * std::abs(worst))) {
      ok = false;
      detail += "; at its time t = " + FormatExact(worst_time) + " s the margin is " +
                FormatExact(at_time) + ", not the certificate's " + FormatExact(worst);
    }
    const double lower = in.NumberOrNull(c, "margin_lower_bound", "conditions[].");
    if (lower > d.worst_margin + slack) {  // NaN (null): no proven bound recorded
      ok = false;
      detail += "; the certificate's proven lower bound " + FormatExact(lower) + " lies above it";
    }
    add(name + ": margins", ok, detail);
  }
  for (ConditionId id : set) {
    if (!seen.count(ConditionName(id)))
      add(std::string(ConditionName(id)) + ": present", false,
          "a condition of the set '" + set_name + "' the certificate does not list");
  }
  for (ConditionId id : {ConditionId::kA3Lower, ConditionId::kA3Upper}) {
    if (!seen.count(ConditionName(id)))
      add(std::string(ConditionName(id)) + ": present", false,
          "Assumption 3 is part of every certificate; the certificate does not list it");
  }

  // 4. The status against what the certificate itself records.
  const std::string status = in.String(j, "status", "");
  const nlohmann::json& validation = in.Get(j, "validation", "");
  const nlohmann::json& runs = in.Array(validation, "scenarios", "validation.");
  bool runs_ok = !runs.empty();
  for (const nlohmann::json& run : runs)
    runs_ok = runs_ok && in.Bool(run, "ok", "validation.scenarios[].");
  const std::string certifier_verdict = in.String(j, "certifier_verdict", "");
  const bool within_limits = in.Bool(validation, "within_limits", "validation.");
  const bool objective = std::isfinite(in.NumberOrNull(validation, "objective_m", "validation."));
  const bool backed =
      all_pass && certifier_verdict == "certified" && within_limits && runs_ok && objective;
  r.status_certified = status == "certified" && certified;
  const bool consistent = (status == "certified" || status == "NOT CERTIFIED") &&
                          (status == "certified") == certified && (!r.status_certified || backed);
  add("status", consistent,
      "'" + status + "'" +
          (consistent ? (r.status_certified
                             ? ": every recorded verdict passes and every validation run is ok "
                               "and within the limits"
                             : "")
           : (status == "certified") != certified
               ? ": but \"certified\" says " + std::string(certified ? "true" : "false")
               : ": but a recorded verdict, the certifier's verdict or a validation "
                 "run does not pass"));
  r.not_checked.push_back("the validation simulations (re-run them with `vic export`)");
  return r;
}

std::string FormatCertificateRecheck(const std::string& certificate_path,
                                     const CertificateRecheck& r) {
  std::ostringstream o;
  o << "certificate: " << certificate_path << "\n";
  for (const CertificateFinding& f : r.findings) {
    o << (f.agrees ? "  agrees     " : "  DISAGREES  ") << f.item << ": " << f.detail << "\n";
  }
  for (const std::string& n : r.not_checked) o << "  not checked " << n << "\n";
  int disagreements = 0;
  for (const CertificateFinding& f : r.findings) disagreements += !f.agrees;
  if (r.passes()) {
    o << "re-check: everything agrees, and the certificate says certified (exit code 0)\n";
  } else if (r.agrees()) {
    o << "re-check: the files and verdicts agree with the certificate, which says NOT CERTIFIED "
         "(exit code 1)\n";
  } else {
    o << "re-check: " << disagreements << " of " << r.findings.size()
      << " items DISAGREE with the certificate (exit code 1)\n";
  }
  return o.str();
}

}  // namespace vic::io
