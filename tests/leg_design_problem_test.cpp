// Tests of the problem file of a URDF leg (io/vic/io/leg_design_problem.h)
// and of `vic design --leg`: the writer's file reads back to the same
// problem, the URDF's body and legs reach the problem, problem.yaml runs
// again to the same schedule, and synthetic legs the rules were never
// shown (light, heavy, long, short, knee forward and back) are designed and
// certified.

#include "vic/io/leg_design_problem.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "synthetic_urdf.h"
#include "test_support.h"
#include "vic/designer/designer.h"
#include "vic/designer/stance_stiffness.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/input_error.h"
#include "vic/io/leg_provenance.h"
#include "vic/io/leg_yaml.h"
#include "vic/io/schedule_io.h"
#include "vic/io/sha256.h"
#include "vic/io/urdf_leg.h"
#include "vic/io/yaml_util.h"

namespace vic::io {
namespace {

using vic::testing::ReadText;
using vic::testing::SyntheticLeg;
using vic::testing::SyntheticUrdf;
using vic::testing::TempDir;
using vic::testing::WriteText;

void ExpectSameProblem(const design::DesignProblem& a, const design::DesignProblem& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.gait.period_s, b.gait.period_s);
  EXPECT_EQ(a.gait.swing_s, b.gait.swing_s);
  EXPECT_EQ(a.gait.x_start_m, b.gait.x_start_m);
  EXPECT_EQ(a.gait.z_stance_m, b.gait.z_stance_m);
  EXPECT_EQ(a.gait.y_m, b.gait.y_m);
  EXPECT_EQ(a.family.harmonics, b.family.harmonics);
  EXPECT_EQ(a.bounds.H_kg.lower, b.bounds.H_kg.lower);
  EXPECT_EQ(a.bounds.K_N_per_m.upper, b.bounds.K_N_per_m.upper);
  EXPECT_EQ(a.bounds.D_N_s_per_m.upper, b.bounds.D_N_s_per_m.upper);
  EXPECT_EQ(a.bounds.alpha_per_s.lower, b.bounds.alpha_per_s.lower);
  EXPECT_EQ(a.eps, b.eps);
  EXPECT_EQ(a.weights.contact_force_m2_per_N2, b.weights.contact_force_m2_per_N2);
  EXPECT_EQ(a.limits.peak_contact_force_N, b.limits.peak_contact_force_N);
  EXPECT_EQ(a.limits.max_torque_Nm, b.limits.max_torque_Nm);
  ASSERT_EQ(a.start.has_value(), b.start.has_value());
  if (a.start) {
    EXPECT_EQ(a.start->H_kg, b.start->H_kg);
    EXPECT_EQ(a.start->K_N_per_m, b.start->K_N_per_m);
  }
  ASSERT_EQ(a.body.has_value(), b.body.has_value());
  if (a.body) {
    EXPECT_EQ(a.body->share_N(), b.body->share_N());
  }
  ASSERT_EQ(a.scenarios.size(), b.scenarios.size());
  for (std::size_t i = 0; i < a.scenarios.size(); ++i) {
    const sim::Scenario &x = a.scenarios[i].scenario, &y = b.scenarios[i].scenario;
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(a.scenarios[i].weight, b.scenarios[i].weight);
    EXPECT_EQ(x.environment.kind, y.environment.kind);
    EXPECT_EQ(x.environment.stance_force_N, y.environment.stance_force_N);
    ASSERT_EQ(x.environment.ground.size(), y.environment.ground.size());
    for (std::size_t k = 0; k < x.environment.ground.size(); ++k) {
      EXPECT_EQ(x.environment.ground[k].height_m, y.environment.ground[k].height_m);
      EXPECT_EQ(x.environment.ground[k].stiffness_N_per_m,
                y.environment.ground[k].stiffness_N_per_m);
    }
    EXPECT_EQ(x.environment.ground_damping_N_s_per_m, y.environment.ground_damping_N_s_per_m);
    EXPECT_EQ(x.controller.rate_Hz, y.controller.rate_Hz);
    EXPECT_EQ(x.controller.force_feedback, y.controller.force_feedback);
    EXPECT_EQ(x.controller.observer_gain_X, y.controller.observer_gain_X);
    EXPECT_EQ(x.controller.torque_limits, y.controller.torque_limits);
    EXPECT_EQ(x.controller.angle_noise_rad, y.controller.angle_noise_rad);
    EXPECT_EQ(x.controller.noise_seed, y.controller.noise_seed);
    EXPECT_EQ(x.integration.duration_s, y.integration.duration_s);
    EXPECT_EQ(x.integration.dt_s, y.integration.dt_s);
    EXPECT_EQ(x.integration.initial_position_error_m, y.integration.initial_position_error_m);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(x.controller_model.link[j].mass_kg, y.controller_model.link[j].mass_kg,
                  1e-15 * x.controller_model.link[j].mass_kg);
    }
  }
  EXPECT_EQ(a.search.seed, b.search.seed);
  EXPECT_EQ(a.search.gradient_evaluations, b.search.gradient_evaluations);
  EXPECT_EQ(a.search.screening_evaluations, b.search.screening_evaluations);
  EXPECT_EQ(a.search.design_dt_s, b.search.design_dt_s);
  EXPECT_EQ(a.acceptance.certifier.initial_intervals, b.acceptance.certifier.initial_intervals);
  EXPECT_EQ(a.acceptance.max_tightening_rounds, b.acceptance.max_tightening_rounds);
  EXPECT_EQ(a.export_rate_Hz, b.export_rate_Hz);
}

// Every number of a problem file as a user types it: no "5e+02" for 500,
// no exponent with a '+' or a leading zero ("1e-05"), none of 4 digits or
// fewer; the exact reading back is each caller's ExpectSameProblem.
void ExpectNumbersAsTyped(const std::string& text) {
  const std::regex number(R"([-+]?[0-9.]+[eE][-+]?[0-9]+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
       it != std::sregex_iterator(); ++it) {
    const std::string n = it->str();
    const std::size_t e = n.find_first_of("eE");
    EXPECT_EQ(n.find('+', 1), std::string::npos) << n;
    EXPECT_NE(n[e + 1 + (n[e + 1] == '-')], '0') << n;
    const int exponent = std::stoi(n.substr(e + 1));
    EXPECT_TRUE(exponent < -4 || exponent >= 16) << n << " is short in plain decimal";
  }
}

TEST(DesignProblemToYaml, TheDefaultProblemReadsBackTheSame) {
  TempDir dir("problem_writer");
  const design::DesignProblem p = DefaultDesignProblem();
  WriteText(dir / "leg.yaml", LegToYaml(p.leg));
  const std::string text = DesignProblemToYaml(p, "leg.yaml", {"a comment", ""});
  EXPECT_EQ(text.rfind("# a comment\n#\n", 0), 0u) << text;
  EXPECT_NE(text.find("\nexport_rate_Hz: 500\n"), std::string::npos) << text;
  ExpectNumbersAsTyped(text);
  const design::DesignProblem back =
      ReadDesignProblem(YamlNode::LoadString(text, dir / "problem.yaml"));
  ExpectSameProblem(p, back);
}

TEST(BuildLegDesignProblem, TakesTheBodyAndLegsFromTheUrdfAndReadsBackItsOwnText) {
  TempDir dir("leg_problem");
  SyntheticLeg s;
  s.body_kg = 4.0;
  WriteText(dir / "robot.urdf", SyntheticUrdf(s));
  std::filesystem::create_directories(dir / "out");
  LegDesignRequest req;
  req.urdf_path = dir / "robot.urdf";
  req.foot_link = "foot";
  const LegDesignProblem lp = BuildLegDesignProblem(req, dir / "out/problem.yaml");
  EXPECT_EQ(lp.urdf.body_mass_kg, 4.0);
  EXPECT_EQ(lp.urdf.legs, 1);
  EXPECT_EQ(lp.urdf.body_link, "body");
  ASSERT_TRUE(lp.problem.body);
  EXPECT_EQ(lp.problem.body->body_mass_kg, 4.0);
  EXPECT_EQ(lp.problem.body->legs_in_stance, 1.0);  // max(1, 1 x 0.75)
  // The URDF is referred to beside the problem file, and the text is the
  // problem: read again from a file there, it is the same.
  EXPECT_NE(lp.yaml.find("urdf: \"../robot.urdf\""), std::string::npos) << lp.yaml;
  // Its numbers as a user types them (500, not 5e+02), still exact.
  ExpectNumbersAsTyped(lp.yaml);
  WriteText(dir / "out/problem.yaml", lp.yaml);
  ExpectSameProblem(lp.problem, LoadDesignProblemYaml(dir / "out/problem.yaml"));
  for (const std::string& d : lp.derivations)
    EXPECT_NE(lp.yaml.find(d), std::string::npos) << "header lacks: " << d;
  // A stated body and leg count win over the URDF's.
  req.body_mass_kg = 0.0;
  req.legs = 4;
  const LegDesignProblem none = BuildLegDesignProblem(req, dir / "out/problem.yaml");
  EXPECT_FALSE(none.problem.body);
  // A root without mass (a leg on its own) gets a quadruped's body by rule:
  // 2.95 x the leg's mass (Go1's body to leg) on 4 legs, 3 in stance.
  s.body_kg = 0.0;
  WriteText(dir / "leg_only.urdf", SyntheticUrdf(s));
  LegDesignRequest bare;
  bare.urdf_path = dir / "leg_only.urdf";
  bare.foot_link = "foot";
  const LegDesignProblem ruled = BuildLegDesignProblem(bare, dir / "out/problem.yaml");
  ASSERT_TRUE(ruled.problem.body);
  double m_leg = 0.0;
  for (const LinkInertia& l : ruled.problem.leg.link) m_leg += l.mass_kg;
  EXPECT_NEAR(ruled.problem.body->body_mass_kg, 2.95 * m_leg, 1e-12);
  EXPECT_EQ(ruled.problem.body->legs_in_stance, 3.0);
  bool said = false;
  for (const std::string& d : ruled.derivations)
    said = said || d.find("has no mass") != std::string::npos;
  EXPECT_TRUE(said) << "the derivation names the rule";
}

TEST(BuildLegDesignProblem, NamesTheFileAndTheFootAtFault) {
  TempDir dir("leg_problem_bad");
  WriteText(dir / "robot.urdf", SyntheticUrdf({}));
  LegDesignRequest req;
  req.urdf_path = dir / "robot.urdf";
  req.foot_link = "toe";
  try {
    (void)BuildLegDesignProblem(req, dir / "problem.yaml");
    ADD_FAILURE() << "a missing foot link was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("toe"), std::string::npos) << e.what();
  }
  // A gait beyond the leg's reach is the gait file's fault.
  req.foot_link = "foot";
  WriteText(dir / "gait.yaml",
            "period_s: 1\nswing_s: 0.25\nx_start_m: -0.1\nx_end_m: 0.1\nz_stance_m: -3\n"
            "height_m: 0.1\ny_m: -0.08\n");
  req.gait_path = dir / "gait.yaml";
  try {
    (void)BuildLegDesignProblem(req, dir / "problem.yaml");
    ADD_FAILURE() << "a gait out of reach was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gait.yaml"), std::string::npos) << e.what();
  }
}

TEST(LegProvenanceJson, RecordsTheUrdfItsHashTheFootTheJointsTheMassesAndTheFrame) {
  TempDir dir("provenance");
  const std::string text = SyntheticUrdf({});
  WriteText(dir / "robot.urdf", text);
  UrdfLegOptions options;
  options.foot_link = "foot";
  options.armature_kgm2 = {1e-3, 2e-3, 3e-3};
  const LegModel leg = LoadUrdfLeg(dir / "robot.urdf", options);
  const nlohmann::json j = LegProvenanceJson(leg, dir / "out");
  EXPECT_EQ(j["urdf"]["path"], "../robot.urdf");
  EXPECT_EQ(j["urdf"]["sha256"], Sha256Hex(text));
  EXPECT_EQ(j["foot_link"], "foot");
  EXPECT_EQ(j["frame"], "body");
  EXPECT_EQ(j["joints"], nlohmann::json({"hip_roll", "hip_pitch", "knee"}));
  EXPECT_EQ(j["armature_kgm2"], nlohmann::json({1e-3, 2e-3, 3e-3}));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(j["merged_masses_kg"][i], leg.link[i].mass_kg);
  EXPECT_EQ(j["torque_limit_Nm"], nlohmann::json({20.0, 20.0, 30.0}));
  // A leg not from a URDF has no URDF; a folder sharing only the root with
  // the file gets the absolute path.
  EXPECT_TRUE(LegProvenanceJson(PaperLeg(), dir.str())["urdf"].is_null());
  EXPECT_EQ(PathFromFolder("/tmp/a/b", "/tmp/a/robot.urdf"), "../robot.urdf");
  EXPECT_EQ(PathFromFolder("/tmp/a", "/usr/share/robot.urdf"), "/usr/share/robot.urdf");
}

// One whole design of a synthetic leg: certified, and no worse than the
// best constant schedule. Returns the wall time, s.
double DesignSyntheticLeg(const SyntheticLeg& s) {
  TempDir dir("synthetic_" + s.name);
  WriteText(dir / "robot.urdf", SyntheticUrdf(s));
  LegDesignRequest req;
  req.urdf_path = dir / "robot.urdf";
  req.foot_link = "foot";
  const LegDesignProblem lp = BuildLegDesignProblem(req, dir / "problem.yaml");
  const auto t0 = std::chrono::steady_clock::now();
  const design::DesignResult r = design::Design(lp.problem, nullptr);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(r.designed.accepted) << s.name;
  EXPECT_TRUE(r.designed.assessment.certified) << s.name;
  EXPECT_LE(r.ratio_to_constant, 1.0) << s.name;
  // Every default problem carries a body: the designed stance stiffness
  // holds its share within the stated sag.
  EXPECT_TRUE(lp.problem.body.has_value()) << s.name;
  if (lp.problem.body) {
    const design::StanceStiffness k =
        design::StanceStiffnessOf(lp.problem, r.designed.assessment.schedule,
                                  r.designed.assessment.validation.max_body_sag_m);
    EXPECT_TRUE(k.holds()) << s.name << ": static sag " << k.static_sag_m << " m, stated "
                           << k.max_sag_m << " m";
  }
  std::cout << s.name << ": designed / constant " << r.ratio_to_constant << ", / switched "
            << r.ratio_to_switched << ", " << seconds << " s\n";
  return seconds;
}

TEST(LegDesign, ALightShortLegWithItsKneeForwardIsCertified) {
  SyntheticLeg s;
  s.name = "light_short_knee_forward";
  s.hip_m = 0.04;
  s.thigh_m = s.calf_m = 0.12;
  s.hip_kg = 0.1;
  s.thigh_kg = 0.15;
  s.calf_kg = 0.04;
  s.body_kg = 1.2;  // a quadruped's body on one leg's rig
  s.hip_Nm = s.thigh_Nm = 3.0;
  s.knee_Nm = 4.0;
  s.knee_back = false;
  DesignSyntheticLeg(s);
}

TEST(LegDesign, AHeavyLongLegWithItsKneeBackIsCertified) {
  SyntheticLeg s;
  s.name = "heavy_long_knee_back";
  s.hip_m = 0.12;
  s.thigh_m = s.calf_m = 0.4;
  s.hip_kg = 1.5;
  s.thigh_kg = 2.5;
  s.calf_kg = 0.6;
  s.body_kg = 15.0;
  s.hip_Nm = s.thigh_Nm = 60.0;
  s.knee_Nm = 90.0;
  s.knee_back = true;
  DesignSyntheticLeg(s);
}

TEST(DesignCli, ALegProblemIsWrittenAndRunsAgainToTheSameSchedule) {
  TempDir dir("leg_cli");
  WriteText(dir / "robot.urdf", SyntheticUrdf({}));
  const auto first = vic::testing::RunVic(
      "design --leg robot.urdf --foot foot --out a --no-plots --quiet", dir.str());
  ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
  EXPECT_NE(first.out.find("the problem, derived from the leg"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("gait.period_s = "), std::string::npos) << first.out;
  ASSERT_TRUE(std::filesystem::exists(dir / "a/problem.yaml"));
  const auto again =
      vic::testing::RunVic("design a/problem.yaml --out b --no-plots --quiet", dir.str());
  ASSERT_EQ(again.exit_code, 0) << again.out << again.err;
  const ImpedanceSchedule x = LoadScheduleYaml(dir / "a/schedule.yaml");
  const ImpedanceSchedule y = LoadScheduleYaml(dir / "b/schedule.yaml");
  EXPECT_EQ(ScheduleToYaml(x), ScheduleToYaml(y));
  // `vic export` of that schedule on that problem records the URDF as
  // `vic design` does: its path from the certificate's folder and its hash.
  const auto exported = vic::testing::RunVic(
      "export a/schedule.yaml --problem a/problem.yaml --out e/gains", dir.str());
  ASSERT_EQ(exported.exit_code, 0) << exported.out << exported.err;
  const nlohmann::json design_certificate =
      nlohmann::json::parse(ReadText(dir / "a/certificate.json"));
  const nlohmann::json export_certificate =
      nlohmann::json::parse(ReadText(dir / "e/gains_certificate.json"));
  EXPECT_EQ(export_certificate["leg_provenance"], design_certificate["leg_provenance"]);
  EXPECT_EQ(export_certificate["leg_provenance"]["urdf"]["path"], "../robot.urdf");
  EXPECT_EQ(export_certificate["leg_provenance"]["urdf"]["sha256"],
            Sha256Hex(ReadText(dir / "robot.urdf")));
  // The certificate re-checks the URDF's SHA-256: a changed file disagrees.
  const auto verified = vic::testing::RunVic("verify --certificate a/certificate.json", dir.str());
  EXPECT_EQ(verified.exit_code, 0) << verified.out << verified.err;
  EXPECT_NE(verified.out.find("URDF ../robot.urdf: SHA-256"), std::string::npos) << verified.out;
  WriteText(dir / "robot.urdf", SyntheticUrdf({}) + "<!-- edited -->\n");
  const auto changed = vic::testing::RunVic("verify --certificate a/certificate.json", dir.str());
  EXPECT_EQ(changed.exit_code, 1) << changed.out << changed.err;
  EXPECT_NE(changed.out.find("the robot description changed"), std::string::npos) << changed.out;
  // --leg with a problem file, or --foot without --leg, is refused.
  const auto both = vic::testing::RunVic(
      "design a/problem.yaml --leg robot.urdf --foot foot --out c --quiet", dir.str());
  EXPECT_EQ(both.exit_code, 2) << both.out << both.err;
  EXPECT_NE(both.err.find("--leg"), std::string::npos) << both.err;
  const auto foot = vic::testing::RunVic("design --foot foot --out c --quiet", dir.str());
  EXPECT_EQ(foot.exit_code, 2) << foot.out << foot.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "c"));
}

}  // namespace
}  // namespace vic::io
