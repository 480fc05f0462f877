// Tests of the exports (io/design_export.h) and of `vic design` and `vic
// export` as a user runs them: every format round-trips, the exported table
// re-verifies, the exported schedule file is re-loaded by `vic verify` and
// `vic simulate`, the certificate's SHA-256 is the CSV's, the C header is C,
// an infeasible problem ends with the binding constraints and exit code 1
// and writes nothing, and nothing is overwritten without --force.

#include "vic/io/design_export.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "design_records.h"
#include "reduced_design_problem.h"
#include "test_support.h"
#include "vic/designer/acceptance.h"
#include "vic/designer/objective.h"
#include "vic/designer/thread_pool.h"
#include "vic/gain_table.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/gain_table_header.h"
#include "vic/io/input_error.h"
#include "vic/io/robot_gain_table.h"
#include "vic/io/ros2_params_yaml.h"
#include "vic/io/schedule_io.h"
#include "vic/io/sha256.h"
#include "vic/io/yaml_util.h"
#include "vic/limits.h"
#include "vic/report/design_comparison.h"
#include "vic/report/design_pareto.h"

namespace vic::io {
namespace {

using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

using testing::kReducedProblem;

// A schedule of the paper leg's family that passes every check of the
// reduced problem: H inside Assumption 3's band, stiff, slowly varying.
ImpedanceSchedule GoodSchedule(bool full) {
  ImpedanceSchedule s =
      ConstantSchedule(Vector3d(0.2, 0.21, 0.22).asDiagonal(), Vector3d(30, 32, 34).asDiagonal(),
                       Vector3d(8000, 8100, 8200).asDiagonal(), 5, 2 * M_PI);
  s.H.cos_coeff = {0.01 * Matrix3d::Identity()};
  s.H.sin_coeff = {Matrix3d::Zero()};
  s.D.cos_coeff = {Matrix3d::Zero()};
  s.D.sin_coeff = {Vector3d(1, 2, 3).asDiagonal()};
  s.K.cos_coeff = {Vector3d(300, 200, 100).asDiagonal()};
  s.K.sin_coeff = {Matrix3d::Zero()};
  if (full) {
    s.K.constant(0, 1) = s.K.constant(1, 0) = 150.0;
    s.D.constant(1, 2) = s.D.constant(2, 1) = -0.5;
  }
  return s;
}

ExportRecord Record(const design::DesignProblem& p, const ImpedanceSchedule& s,
                    design::ThreadPool* pool) {
  TrajectoryProfile profile;
  std::string why;
  EXPECT_TRUE(
      ComputeTrajectoryProfile(p.leg, CycloidGait(p.gait), p.trajectory_step_s, &profile, &why));
  const design::TrackingObjective validation(p, 0.0, pool);
  const design::Assessment a = design::Assess(p, s, profile, validation, "test schedule");
  return cli::ExportRecordOf(p, a, "vic test", "test schedule", "reduced.yaml");
}

using RunResult = testing::CommandResult;

RunResult Vic(const std::string& args, const TempDir&) { return testing::RunVic(args); }

// ---------------------------------------------------------------------------

// Silently accepted before (issue 9): two design scenarios of one name,
// which the reports and the certificate cannot tell apart; an export rate
// beyond the row limit is refused at its field.
TEST(DesignProblemYaml, ScenarioNamesAreUniqueAndTheExportRateBounded) {
  const std::string text = kReducedProblem;
  const std::size_t at = text.find("search:");
  ASSERT_NE(at, std::string::npos);
  const std::string twice = text.substr(0, at) +
                            "  - {name: ground, integration: {duration_s: 0.1, dt_s: 1.0e-4}}\n" +
                            text.substr(at);
  try {
    ReadDesignProblem(YamlNode::LoadString(twice, "p.yaml"));
    ADD_FAILURE() << "a duplicate scenario name was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scenarios[1].name") << e.what();
    EXPECT_NE(std::string(e.what()).find("used twice (first by scenarios[0])"), std::string::npos)
        << e.what();
  }
  try {
    ReadDesignProblem(YamlNode::LoadString(text + "export_rate_Hz: 1e9\n", "p.yaml"));
    ADD_FAILURE() << "export_rate_Hz: 1e9 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "export_rate_Hz") << e.what();
    EXPECT_NE(std::string(e.what()).find("beyond the limit"), std::string::npos) << e.what();
  }
}

class Exports : public ::testing::TestWithParam<bool> {};

TEST_P(Exports, EveryFormatRoundTrips) {
  const bool full = GetParam();
  const design::DesignProblem p = testing::ReducedDesignProblem();
  design::ThreadPool pool(2);
  const ImpedanceSchedule s = GoodSchedule(full);
  const ExportRecord record = Record(p, s, &pool);
  ASSERT_TRUE(record.assessment.accepted()) << record.assessment.reasons.front();
  TempDir dir(std::string("exports_") + (full ? "full" : "diag"));
  const ExportPaths paths = ExportPathsForPrefix(dir / "gains");
  const std::vector<std::string> written = WriteExports(paths, {"all"}, s, 250.0, record, false);
  ASSERT_EQ(written.size(), 5u);

  // The schedule file reads back to the same coefficients, bit for bit.
  const ImpedanceSchedule back = LoadScheduleYaml(paths.schedule_yaml);
  EXPECT_EQ(back.omega_rad_per_s, s.omega_rad_per_s);
  EXPECT_EQ(back.alpha, s.alpha);
  EXPECT_EQ(back.K.constant, s.K.constant);
  EXPECT_EQ(back.D.sin_coeff[0], s.D.sin_coeff[0]);
  EXPECT_EQ(back.H.cos_coeff[0], s.H.cos_coeff[0]);

  // The CSV holds the schedule at t_k = k / 250 Hz, exactly.
  const GainTableFile csv = LoadGainTableCsv(paths.table_csv, std::nullopt);
  ASSERT_EQ(csv.table.time_s.size(), 250u);
  EXPECT_TRUE(csv.closing_row_dropped);
  EXPECT_EQ(csv.table.alpha, s.alpha);
  for (int k : {0, 1, 77, 249}) {
    const double t = k * s.period_s() / 250;
    EXPECT_EQ(csv.table.time_s[k], t);
    EXPECT_EQ(csv.table.K[k], s.K.Evaluate(s.omega_rad_per_s, t)) << k;
    EXPECT_EQ(csv.table.D[k], s.D.Evaluate(s.omega_rad_per_s, t)) << k;
  }

  // The ROS 2 parameter file and the C header hold the CSV's numbers, and
  // the parameter file names the certificate by its SHA-256.
  const Ros2Params ros2 = ParseRos2ParamsYaml(ReadText(paths.ros2_params), paths.ros2_params);
  EXPECT_EQ(ros2.certificate_sha256, Sha256Hex(ReadText(paths.certificate_json)));
  EXPECT_EQ(ros2.leg, p.leg.name) << "the leg's name, not as a report quotes it";
  const RobotGainTable& params = ros2.table;
  const RobotGainTable header = ParseGainTableHeader(ReadText(paths.c_header), paths.c_header);
  const std::string csv_sha = Sha256Hex(ReadText(paths.table_csv));
  for (const RobotGainTable* t : {&params, &header}) {
    EXPECT_TRUE(t->certified);
    EXPECT_EQ(t->rate_Hz, 250.0);
    EXPECT_EQ(t->period_s, s.period_s());
    EXPECT_EQ(t->alpha_per_s, s.alpha);
    EXPECT_EQ(t->full, full);
    EXPECT_EQ(t->table_sha256, csv_sha);
    ASSERT_EQ(t->rows(), 250);
    for (int k = 0; k < 250; ++k) {
      ASSERT_EQ(t->H[k], csv.table.H[k]) << k;
      ASSERT_EQ(t->D[k], csv.table.D[k]) << k;
      ASSERT_EQ(t->K[k], csv.table.K[k]) << k;
    }
  }

  // The certificate: verdicts, eps, margins and times, the table's SHA-256
  // and those of the other files, the validation metrics.
  const CertificateSummary c =
      ParseCertificateJson(ReadText(paths.certificate_json), paths.certificate_json);
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.status, "certified");
  EXPECT_EQ(c.eps, p.eps);
  EXPECT_EQ(c.condition_set, "rederived");
  EXPECT_EQ(c.table_sha256, csv_sha);
  EXPECT_EQ(c.rows, 250);
  ASSERT_EQ(c.conditions.size(), record.assessment.results.size());
  for (std::size_t i = 0; i < c.conditions.size(); ++i) {
    const ConditionResult& r = record.assessment.results[i];
    EXPECT_EQ(c.conditions[i].id, ConditionName(r.id));
    EXPECT_EQ(c.conditions[i].verdict, VerdictName(r.verdict));
    if (r.method == CheckMethod::kSampled) {
      // A sampled check has no enclosure of its minimum: null, never a number.
      EXPECT_TRUE(std::isnan(c.conditions[i].worst_margin)) << c.conditions[i].id;
      EXPECT_TRUE(std::isnan(c.conditions[i].worst_margin_time_s)) << c.conditions[i].id;
    } else {
      EXPECT_EQ(c.conditions[i].worst_margin, r.worst_margin);
      EXPECT_EQ(c.conditions[i].worst_margin_time_s, r.worst_margin_time_s);
    }
  }
  ASSERT_EQ(c.validation.size(), 1u);
  EXPECT_TRUE(c.validation[0].ok);
  EXPECT_EQ(c.validation[0].name, p.scenarios[0].scenario.name);
  EXPECT_EQ(c.validation[0].rms_error_m, record.assessment.validation.runs[0].rms_error_m);
  EXPECT_EQ(c.validation[0].peak_contact_force_N,
            record.assessment.validation.runs[0].peak_contact_force_N);
  EXPECT_EQ(c.validation_objective_m, record.assessment.validation.objective_m());
  EXPECT_EQ(c.files["schedule"]["sha256"], Sha256Hex(ReadText(paths.schedule_yaml)));
  EXPECT_FALSE(c.files.contains("ros2_params")) << "it holds the certificate's SHA-256";
  EXPECT_EQ(c.files["c_header"]["sha256"], Sha256Hex(ReadText(paths.c_header)));
}

INSTANTIATE_TEST_SUITE_P(DiagonalAndFull, Exports, ::testing::Values(false, true));

// The one list of formats: each selects its own file, "all" every one in
// the list's order (the certificate last), and both namings of the files
// follow it.
TEST(Exports, EachFormatSelectsItsOwnFileAndAllSelectsEveryOneInOrder) {
  const ExportPaths prefix = ExportPathsForPrefix("out/gains");
  const ExportPaths dir = ExportPathsInDirectory("out");
  EXPECT_EQ(ExportFormats(),
            (std::vector<std::string>{"schedule", "csv", "ros2", "header", "certificate"}));
  EXPECT_EQ(
      prefix.Selected({kAllExportFormats}),
      (std::vector<std::string>{"out/gains.yaml", "out/gains.csv", "out/gains_ros2_params.yaml",
                                "out/gains.h", "out/gains_certificate.json"}));
  EXPECT_EQ(
      dir.Selected({kAllExportFormats}),
      (std::vector<std::string>{"out/schedule.yaml", "out/gain_table.csv", "out/ros2_params.yaml",
                                "out/gain_table.h", "out/certificate.json"}));
  std::vector<std::string> one_by_one;
  for (const std::string& f : ExportFormats()) {
    const std::vector<std::string> selected = prefix.Selected({f});
    ASSERT_EQ(selected.size(), 1u) << f;
    one_by_one.push_back(selected[0]);
  }
  EXPECT_EQ(one_by_one, prefix.Selected({kAllExportFormats}));
  EXPECT_EQ(prefix.Selected({"header", "csv"}),
            (std::vector<std::string>{"out/gains.csv", "out/gains.h"}));
  const std::vector<output::OutputFile> outputs = dir.Outputs({kAllExportFormats});
  ASSERT_EQ(outputs.size(), 5u);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    EXPECT_EQ(outputs[i].seal, i + 1 == outputs.size()) << outputs[i].path;
  }
}

TEST(Exports, TheExportedTableReverifies) {
  const design::DesignProblem p = testing::ReducedDesignProblem();
  design::ThreadPool pool(2);
  const ImpedanceSchedule s = GoodSchedule(false);
  TempDir dir("reverify");
  const ExportPaths paths = ExportPathsForPrefix(dir / "gains");
  WriteExports(paths, {"csv"}, s, 500.0, Record(p, s, &pool), false);
  EXPECT_EQ(dir.Files(), std::vector<std::string>{"gains.csv"});
  // As `vic verify --table` does: fit, then certify the interpolant.
  const GainTableFile f = LoadGainTableCsv(paths.table_csv, std::nullopt);
  GainTableFit fit;
  std::string why;
  ASSERT_TRUE(FitGainTable(f.table, GainTableFitOptions{}, &fit, &why)) << why;
  EXPECT_TRUE(fit.tolerance_met);
  EXPECT_EQ(fit.harmonics, 1);
  CertifierOptions o;
  o.eps = p.eps;
  for (const ConditionResult& r : CertifySchedule(fit.schedule, ConditionSet::kRederived, o))
    EXPECT_EQ(r.verdict, Verdict::kCertified) << ConditionName(r.id);
}

TEST(Exports, AnUncertifiedScheduleSaysSoInEveryFile) {
  const design::DesignProblem p = testing::ReducedDesignProblem();
  design::ThreadPool pool(1);
  const ImpedanceSchedule s = PaperSchedule();  // period 4 s, H far below Assumption 3
  const ExportRecord record = Record(p, s, &pool);
  ASSERT_FALSE(record.assessment.accepted());
  TempDir dir("uncertified");
  const ExportPaths paths = ExportPathsForPrefix(dir / "paper");
  WriteExports(paths, {"all"}, s, 10.0, record, false);
  for (const std::string& f :
       {paths.schedule_yaml, paths.table_csv, paths.ros2_params, paths.c_header})
    EXPECT_NE(ReadText(f).find("NOT CERTIFIED"), std::string::npos) << f;
  EXPECT_FALSE(ParseRos2ParamsYaml(ReadText(paths.ros2_params), "").table.certified);
  EXPECT_FALSE(ParseGainTableHeader(ReadText(paths.c_header), "").certified);
  const CertificateSummary c = ParseCertificateJson(ReadText(paths.certificate_json), "");
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.status, "NOT CERTIFIED");
}

TEST(Exports, NothingIsOverwrittenWithoutForce) {
  const design::DesignProblem p = testing::ReducedDesignProblem();
  design::ThreadPool pool(1);
  const ImpedanceSchedule s = GoodSchedule(false);
  const ExportRecord record = Record(p, s, &pool);
  TempDir dir("overwrite");
  const ExportPaths paths = ExportPathsForPrefix(dir / "gains");
  WriteText(paths.c_header, "precious");
  EXPECT_THROW(WriteExports(paths, {"all"}, s, 500.0, record, false), InputError);
  // Refused before writing anything: no other file appeared.
  EXPECT_EQ(dir.Files(), std::vector<std::string>{"gains.h"});
  EXPECT_EQ(ReadText(paths.c_header), "precious");
  WriteExports(paths, {"all"}, s, 500.0, record, true);
  EXPECT_NE(ReadText(paths.c_header), "precious");
}

TEST(Readers, NameTheFileAndFieldOfBadInput) {
  try {
    ParseRos2ParamsYaml(
        "vic_gain_schedule: {ros__parameters: {format_version: 2, certified: true, period: -5.0}}",
        "p.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml: vic_gain_schedule.ros__parameters"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ParseCertificateJson("{\"format\": \"vic-certificate\"", "c.json"), InputError);
  EXPECT_THROW(ParseGainTableHeader("#define VIC_GAIN_TABLE_ROWS 3\n", "g.h"), InputError);
}

// ---------------------------------------------------------------------------
// The command line.

TEST(DesignCli, DesignsCertifiesAndExportsAReducedProblemThatReverifies) {
  TempDir dir("design_cli");
  const std::string problem = dir / "reduced.yaml";
  WriteText(problem, kReducedProblem);
  const std::string out = dir / "out";
  const RunResult r = Vic("design " + problem + " --out " + out, dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("ratio designed / constant"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("paper Table 1 schedule: INFEASIBLE"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("[designed] gradient"), std::string::npos) << r.err;  // progress
  for (const char* f :
       {"schedule.yaml", "gain_table.csv", "ros2_params.yaml", "gain_table.h", "certificate.json",
        "constant_schedule.yaml", "comparison.json", "report.txt", "report.html", "schedule.png",
        "margins.png", "validation.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  }
  // `vic verify` re-certifies the exported schedule file and table.
  RunResult v = Vic("verify " + out + "/schedule.yaml --eps 0.001", dir);
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
  v = Vic("verify --table " + out + "/gain_table.csv --eps 0.001", dir);
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
  // `vic simulate` runs a scenario that names the exported schedule file.
  WriteText(dir / "scenario.yaml",
            "leg: {links: {hip: {length_m: 0.15, mass_kg: 0.1}, thigh: {length_m: 0.35, mass_kg: "
            "0.3},\n       calf: {length_m: 0.382, mass_kg: 0.4}}, torque_limit_Nm: [15, 15, 15]}\n"
            "gait: {period_s: 1.0, swing_s: 0.25, x_start_m: -0.1, x_end_m: 0.1, z_stance_m: "
            "-0.482,\n       height_m: 0.15, y_m: -0.15}\n"
            "schedule: out/schedule.yaml\n"
            "environment: {kind: stance-force}\n"
            "controller: {rate_Hz: 500, torque_limits: true}\n"
            "integration: {duration_s: 0.3, dt_s: 1.0e-4}\n");
  const RunResult sim =
      Vic("simulate " + (dir / "scenario.yaml") + " --out " + (dir / "run") + " --no-plots", dir);
  EXPECT_EQ(sim.exit_code, 0) << sim.out << sim.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "run.csv"));
  // The certificate's table digest is the CSV's.
  const CertificateSummary c = ParseCertificateJson(ReadText(out + "/certificate.json"), "");
  EXPECT_EQ(c.table_sha256, Sha256Hex(ReadText(out + "/gain_table.csv")));
  EXPECT_TRUE(c.certified);
  // comparison.json: the designed schedule first, certified as the
  // certificate says, with the objective the certificate records.
  const report::DesignComparison cmp =
      report::ParseComparisonJson(ReadText(out + "/comparison.json"), "comparison.json");
  ASSERT_FALSE(cmp.schedules.empty());
  EXPECT_EQ(cmp.schedules[0].name, "designed");
  EXPECT_EQ(cmp.schedules[0].certified, c.certified);
  EXPECT_DOUBLE_EQ(cmp.schedules[0].objective_m, c.validation_objective_m);
  ASSERT_NE(cmp.Find("constant"), nullptr);
  EXPECT_NEAR(cmp.ratio_designed_to_constant,
              cmp.schedules[0].objective_m / cmp.Find("constant")->objective_m, 1e-12);
  // `vic export` of the designed schedule against the same problem.
  const RunResult e = Vic("export " + out + "/schedule.yaml --rate 1000 --out " + (dir / "again") +
                              " --problem " + problem + " --format csv --format header",
                          dir);
  EXPECT_EQ(e.exit_code, 0) << e.out << e.err;
  EXPECT_EQ(ParseGainTableHeader(ReadText(dir / "again.h"), "").rows(), 1000);
  EXPECT_FALSE(std::filesystem::exists(dir / "again_ros2_params.yaml"));
  // `vic export --format ros2` under a controller's node name, with the
  // certificate it names.
  const RunResult r2 =
      Vic("export " + out + "/schedule.yaml --out " + (dir / "ros") + " --problem " + problem +
              " --format ros2 --format certificate --ros2-node "
              "cartesian_vic_controller",
          dir);
  EXPECT_EQ(r2.exit_code, 0) << r2.out << r2.err;
  const Ros2Params ros2 = ParseRos2ParamsYaml(ReadText(dir / "ros_ros2_params.yaml"), "");
  EXPECT_EQ(ros2.names.node, "cartesian_vic_controller");
  EXPECT_EQ(ros2.certificate_sha256, Sha256Hex(ReadText(dir / "ros_certificate.json")));
  EXPECT_TRUE(ros2.table.certified);
  EXPECT_EQ(ros2.names.urdf_sha256, "") << "a YAML leg";
  // A second run refuses to overwrite, before searching.
  const RunResult again = Vic("design " + problem + " --out " + out + " --quiet", dir);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("exists"), std::string::npos) << again.err;
}

TEST(DesignCli, AnInfeasibleProblemNamesTheBindingConstraintsAndWritesNothing) {
  TempDir dir("design_cli_infeasible");
  std::string text = kReducedProblem;
  text.replace(text.find("eps: 1.0e-3"), 11, "eps: 1.0e-3\nbounds: {H_kg: [0.01, 0.05]}");
  text.replace(text.find("H_kg: 0.2,"), 10, "H_kg: 0.05,");
  const std::string problem = dir / "infeasible.yaml";
  WriteText(problem, text);
  const RunResult r = Vic("design " + problem + " --out " + (dir / "out") + " --quiet", dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("infeasible"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("A3.lower"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bounds.H_kg upper"), std::string::npos) << r.err;
  // Nothing written, not even an empty folder.
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(DesignCli, ParetoSweepWritesEveryFamilyAtAscendingLimitsAndItsFigure) {
  TempDir dir("design_cli_pareto");
  const std::string problem = dir / "reduced.yaml";
  WriteText(problem, kReducedProblem);
  const std::string out = dir / "out";
  const RunResult r = Vic("design " + problem + " --out " + out + " --pareto 2", dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  // Progress: a count for the sweep, which runs from the loosest limit
  // down, and the sweep's own stages.
  EXPECT_NE(r.err.find("pareto 1/2: limit 36 N"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pareto 2/2: limit 9 N"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pareto 2/2 [designed]"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("wrote " + out + "/pareto.png"), std::string::npos) << r.out;
  const std::string png = ReadText(out + "/pareto.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const std::vector<report::ParetoRow> rows =
      report::ParseParetoCsv(ReadText(out + "/pareto.csv"), "pareto.csv");
  // Every family at each of the two limits (18 N / 2 and 18 N * 2), in
  // ascending order of the limit; every accepted schedule within its limit.
  const std::vector<std::string> families = {"designed", "constant", "switched"};
  ASSERT_EQ(rows.size(), 2 * families.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].force_limit_N, i < families.size() ? 9.0 : 36.0) << i;
    if (i > 0) {
      EXPECT_LE(rows[i - 1].force_limit_N, rows[i].force_limit_N) << i;
    }
    EXPECT_EQ(rows[i].score.name, families[i % families.size()]) << i;
    if (rows[i].score.certified) {
      EXPECT_LE(rows[i].score.peak_contact_force_N, rows[i].force_limit_N) << i;
    }
    // Measured (> 0: the problem's gains always matter) or not (empty, an
    // infeasible family): never a made-up 0.
    const double objective = rows[i].score.objective_m;
    EXPECT_TRUE(std::isnan(objective) || objective > 0.0) << i << " " << objective;
    EXPECT_EQ(std::isnan(objective), std::isnan(rows[i].score.swing_rms_error_m)) << i;
  }
  EXPECT_FALSE(rows[2].score.certified) << "the switched schedule is never certified";
  // The sweep's designs are those of `vic design` at each limit: the seed
  // and budgets are the problem's. At 36 N the limit binds less than at 18
  // N, so the designed schedule tracks the swing at least as well as the
  // one designed at 18 N, up to the search's local optima (5 %).
  const report::DesignComparison at18 =
      report::ParseComparisonJson(ReadText(out + "/comparison.json"), "");
  ASSERT_TRUE(at18.Find("designed") && rows[3].score.certified);
  EXPECT_LE(rows[3].score.objective_m, 1.05 * at18.Find("designed")->objective_m);
  // --quiet silences the progress, and a seed gives one sweep.
  const std::string csv = ReadText(out + "/pareto.csv");
  const RunResult quiet =
      Vic("design " + problem + " --out " + out + " --pareto 2 --quiet --force --no-plots", dir);
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(ReadText(out + "/pareto.csv"), csv);
}

TEST(DesignCli, ABadParetoCountIsExitTwoBeforeAnyWork) {
  TempDir dir("design_cli_pareto_bad");
  for (const char* n : {"1", "0", "17", "-3", "many"}) {
    const RunResult r =
        Vic("design --out " + (dir / "out") + " --quiet --pareto " + std::string(n), dir);
    EXPECT_EQ(r.exit_code, 2) << n << r.err;
    EXPECT_NE(r.err.find("--pareto"), std::string::npos) << n << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << n;
  }
  const RunResult r = Vic("design --out " + (dir / "out") + " --quiet --pareto 1", dir);
  EXPECT_NE(r.err.find("from 2 to 16, got 1"), std::string::npos) << r.err;
  // A problem without a peak-force limit has nothing to sweep.
  std::string text = kReducedProblem;
  text.replace(text.find("peak_contact_force_N: 18"), 24, "peak_contact_force_N: .inf");
  WriteText(dir / "unlimited.yaml", text);
  const RunResult u =
      Vic("design " + (dir / "unlimited.yaml") + " --out " + (dir / "out") + " --pareto 3", dir);
  EXPECT_EQ(u.exit_code, 2) << u.err;
  EXPECT_NE(u.err.find("limits.peak_contact_force_N"), std::string::npos) << u.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(ExportCli, RefusesAnUncertifiedScheduleUnlessAllowed) {
  TempDir dir("export_cli");
  const std::string problem = dir / "reduced.yaml";
  WriteText(problem, kReducedProblem);
  const std::string paper = std::string(VIC_SOURCE_DIR) + "/data/paper_schedule.yaml";
  RunResult r =
      Vic("export " + paper + " --rate 10 --out " + (dir / "paper") + " --problem " + problem, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("A3.lower"), std::string::npos) << r.out;
  EXPECT_EQ(dir.Files(), std::vector<std::string>{"reduced.yaml"});
  r = Vic("export " + paper + " --rate 10 --out " + (dir / "paper") + " --problem " + problem +
              " --allow-uncertified",
          dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("NOT CERTIFIED"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "paper_certificate.json"));
  r = Vic("export " + paper + " --rate 3.3 --out " + (dir / "x") + " --problem " + problem, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--rate"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vic::io
