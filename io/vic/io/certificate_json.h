#pragma once
// The certificate of an export: what was checked (conditions, eps, method,
// margins and their times: the verify report's JSON, verify_report.h), how
// it came out, the validation runs and their limits, and the SHA-256 of the
// gain table and of every other file written with it. Read back by
// ParseCertificateJson (round trips are tested). The certificate is the
// file format of a schedule assessed against a design problem: it takes the
// designer's assessment, scenarios and limits as they are.

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vic/designer/acceptance.h"
#include "vic/designer/design_problem.h"
#include "vic/io/robot_gain_table.h"
#include "vic/schedule.h"

namespace vic::io {

/// The "format_version" the writer stamps and the reader requires.
inline constexpr int kCertificateFormatVersion = 1;

/// What the certificate records besides the certifier's results.
struct ExportRecord {
  std::string tool;             ///< "vic 0.1.0"
  std::string schedule_source;  ///< where the schedule came from
  std::string problem;          ///< the design problem whose checks and scenarios were used
  /// The schedule's assessment against the problem (design::Assess): the
  /// certifier's results, the validation runs, why it is not accepted.
  design::Assessment assessment;
  /// The problem's scenarios, in the order of the validation runs (each
  /// run's name, integration step and duration), and the runs' limits.
  std::vector<design::DesignScenario> scenarios;
  design::ScenarioLimits limits;
  double eps = 0.0;
  std::string leg, gait;
  /// Where the leg came from (LegProvenanceJson, leg_provenance.h); null =
  /// not recorded.
  nlohmann::json leg_provenance;
  /// The design section (objectives, stages, seed); null for `vic export`.
  nlohmann::json design;
  /// Appended to the exported schedule file: CertifiedForYaml of the leg and
  /// gait it was checked on (schedule_io.h), so that it carries them.
  std::string certified_for_yaml;
};

/// One entry of a certificate's "files": {"file": `file_name` (null when
/// empty: not written with the certificate), "sha256": of `bytes`}. The one
/// place a file of a set is hashed for its certificate.
nlohmann::json CertificateFileEntry(const std::string& file_name, const std::string& bytes);

/// The certificate of `s` as JSON: `record`'s checks and validation, the
/// table's facts, and `files` ({"schedule": {"file", "sha256"}, ...}).
nlohmann::json CertificateJson(const ImpedanceSchedule& s, const ExportRecord& record,
                               const RobotGainTable& table, const nlohmann::json& files);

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

/// Reads the certificate's main facts from its text. Throws InputError
/// naming `file` and the field: not a vic certificate, a format_version
/// other than kCertificateFormatVersion, a missing or mistyped field.
CertificateSummary ParseCertificateJson(const std::string& text, const std::string& file);

}  // namespace vic::io
