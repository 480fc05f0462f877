// Tests of the default problem scaled to a leg (designer/vic/designer/
// leg_problem.h): on the paper leg the rules give back the paper's default
// problem, a leg of another size moves every number by its stated scale,
// the search box brackets lambda(M_e) along the gait, the start is inside
// Assumption 3's band and the conditions, and bad facts are refused.

#include "vic/designer/leg_problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "vic/designer/designer.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/stability_conditions.h"

namespace vic::design {
namespace {

const sim::Scenario& ScenarioOfKind(const DesignProblem& p, sim::EnvironmentKind kind) {
  for (const DesignScenario& d : p.scenarios)
    if (d.scenario.environment.kind == kind) return d.scenario;
  ADD_FAILURE() << "no scenario of that kind";
  return p.scenarios.front().scenario;
}

TEST(ScaledDesignProblem, OnThePaperLegGivesThePaperDefaultProblem) {
  // The rules scale from the paper leg's default problem: applied to that
  // leg (15 N m joints, the rule's body of 2.95 x 0.8 kg on 4 legs) they
  // must give its numbers back.
  const DesignProblem want = io::DefaultDesignProblem();
  LegProblemFacts facts;
  facts.body_mass_kg = paper_reference::kBodyMass_kg;
  facts.legs = paper_reference::kRuleLegs;
  const LegProblem got = ScaledDesignProblem(want.leg, facts);
  const DesignProblem& p = got.problem;
  const GaitParameters &g = p.gait, &w = want.gait;
  EXPECT_NEAR(g.period_s, w.period_s, 1e-12);
  EXPECT_NEAR(g.swing_s, w.swing_s, 1e-12);
  EXPECT_NEAR(g.x_start_m, w.x_start_m, 1e-12);
  EXPECT_NEAR(g.x_end_m, w.x_end_m, 1e-12);
  EXPECT_NEAR(g.z_stance_m, w.z_stance_m, 1e-12);
  EXPECT_NEAR(g.height_m, w.height_m, 1e-12);
  EXPECT_NEAR(g.y_m, w.y_m, 1e-12);
  EXPECT_NEAR(p.bounds.K_N_per_m.upper, want.bounds.K_N_per_m.upper, 1e-9);
  EXPECT_NEAR(p.bounds.K_N_per_m.lower, want.bounds.K_N_per_m.lower, 1e-9);
  EXPECT_NEAR(p.limits.peak_contact_force_N, want.limits.peak_contact_force_N, 1e-9);
  EXPECT_NEAR(p.weights.contact_force_m2_per_N2, want.weights.contact_force_m2_per_N2, 1e-20);
  const sim::Scenario& ground = ScenarioOfKind(p, sim::EnvironmentKind::kGround);
  const sim::Scenario& want_ground = ScenarioOfKind(want, sim::EnvironmentKind::kGround);
  ASSERT_EQ(ground.environment.ground.size(), want_ground.environment.ground.size());
  for (std::size_t k = 0; k < ground.environment.ground.size(); ++k) {
    EXPECT_NEAR(ground.environment.ground[k].height_m, want_ground.environment.ground[k].height_m,
                1e-12);
    EXPECT_NEAR(ground.environment.ground[k].stiffness_N_per_m,
                want_ground.environment.ground[k].stiffness_N_per_m, 1e-8);
  }
  EXPECT_NEAR(ground.environment.ground_damping_N_s_per_m,
              want_ground.environment.ground_damping_N_s_per_m, 1e-12);
  EXPECT_EQ(ground.integration.initial_position_error_m,
            want_ground.integration.initial_position_error_m);
  const sim::Scenario& load = ScenarioOfKind(p, sim::EnvironmentKind::kStanceForce);
  const sim::Scenario& want_load = ScenarioOfKind(want, sim::EnvironmentKind::kStanceForce);
  EXPECT_NEAR(load.environment.stance_force_N.z(), want_load.environment.stance_force_N.z(), 1e-12);
  ASSERT_TRUE(p.body && want.body);
  EXPECT_NEAR(p.body->body_mass_kg, want.body->body_mass_kg, 1e-12);
  EXPECT_NEAR(p.body->legs_in_stance, want.body->legs_in_stance, 1e-12);
  EXPECT_NEAR(p.body->max_sag_m, want.body->max_sag_m, 1e-12);
  EXPECT_NEAR(ground.environment.body_mass_kg, want_ground.environment.body_mass_kg, 1e-12);
  EXPECT_EQ(p.family.harmonics, want.family.harmonics);
  EXPECT_EQ(p.export_rate_Hz, want.export_rate_Hz);
  EXPECT_EQ(p.search.design_dt_s, want.search.design_dt_s);
  std::string why;
  EXPECT_TRUE(p.IsValid(&why)) << why;
}

TEST(ScaledDesignProblem, ALegOfAnotherSizeMovesEachNumberByItsScale) {
  LegModel paper = PaperLeg();
  paper.torque_limit_Nm = {15.0, 15.0, 15.0};
  // Every length x 2 (the same masses and torques): lengths x 2, times x
  // sqrt 2 (to a whole number of 4-tick quarters), stiffnesses / 2 (force
  // scale 1 over length scale 2), the K box / 4 (torque over L, over L).
  const LegModel twice = SlenderRodLeg(
      {0.3, 0.7, 0.764}, {paper.link[0].mass_kg, paper.link[1].mass_kg, paper.link[2].mass_kg});
  LegModel leg = twice;
  leg.torque_limit_Nm = paper.torque_limit_Nm;
  const DesignProblem a = ScaledDesignProblem(paper, {}).problem;
  const DesignProblem b = ScaledDesignProblem(leg, {}).problem;
  EXPECT_NEAR(LegLength(leg), 2.0 * LegLength(paper), 1e-12);
  EXPECT_NEAR(b.gait.z_stance_m, 2.0 * a.gait.z_stance_m, 1e-12);
  EXPECT_NEAR(b.gait.height_m, 2.0 * a.gait.height_m, 1e-12);
  EXPECT_NEAR(b.gait.x_end_m - b.gait.x_start_m, 2.0 * (a.gait.x_end_m - a.gait.x_start_m), 1e-12);
  EXPECT_NEAR(b.gait.y_m, 2.0 * a.gait.y_m, 1e-12);  // the hip's offset doubles too
  const double tick = 1.0 / 500.0;
  EXPECT_NEAR(b.gait.period_s, std::sqrt(2.0) * a.gait.period_s, 2.0 * tick);
  EXPECT_NEAR(std::remainder(b.gait.period_s, 4.0 * tick), 0.0, 1e-9);
  EXPECT_NEAR(b.gait.swing_s, 0.25 * b.gait.period_s, 1e-12);
  const auto& ga = ScenarioOfKind(a, sim::EnvironmentKind::kGround).environment.ground;
  const auto& gb = ScenarioOfKind(b, sim::EnvironmentKind::kGround).environment.ground;
  for (std::size_t k = 0; k < ga.size(); ++k) {
    EXPECT_NEAR(gb[k].stiffness_N_per_m, 0.5 * ga[k].stiffness_N_per_m, 1e-9);
    EXPECT_NEAR(gb[k].height_m - b.gait.z_stance_m, 2.0 * (ga[k].height_m - a.gait.z_stance_m),
                1e-12);
  }
  EXPECT_NEAR(b.bounds.K_N_per_m.upper, 0.25 * a.bounds.K_N_per_m.upper, 1e-9);
  EXPECT_NEAR(b.limits.peak_contact_force_N, a.limits.peak_contact_force_N, 1e-9);
  EXPECT_NEAR(b.bounds.alpha_per_s.upper * std::sqrt(2.0), a.bounds.alpha_per_s.upper, 1e-9);
}

TEST(ScaledDesignProblem, TheBodyIsSharedOverTheLegsInStanceAndScalesTheForces) {
  const LegModel leg = PaperLeg();
  LegProblemFacts facts;
  facts.body_mass_kg = 6.0;
  facts.legs = 4;  // x duty 0.75: 3 in stance
  const DesignProblem p = ScaledDesignProblem(leg, facts).problem;
  ASSERT_TRUE(p.body);
  EXPECT_DOUBLE_EQ(p.body->legs_in_stance, 3.0);
  EXPECT_NEAR(p.body->share_N(), 2.0 * kGravity_m_per_s2, 1e-12);
  EXPECT_NEAR(p.body->max_sag_m, 0.02 * LegLength(leg), 1e-15);
  // W = (0.8 + 2) kg g against the paper leg's (0.8 + 2.36 / 3) kg g.
  EXPECT_NEAR(p.limits.peak_contact_force_N, 150.0 * 2.8 / paper_reference::kStandingMass_kg, 1e-9);
  const sim::Scenario& load = ScenarioOfKind(p, sim::EnvironmentKind::kStanceForce);
  EXPECT_NEAR(load.environment.stance_force_N.z(), p.body->share_N(), 1e-12);
  // On the ground the hip's slider carries the share's mass.
  EXPECT_NEAR(ScenarioOfKind(p, sim::EnvironmentKind::kGround).environment.body_mass_kg, 2.0,
              1e-12);
  // The ground follows the leg's own weight, not the body's: the foot's
  // contact frequency is the leg's.
  const DesignProblem bare = ScaledDesignProblem(leg, {}).problem;
  const auto& g = ScenarioOfKind(p, sim::EnvironmentKind::kGround).environment.ground;
  const auto& g0 = ScenarioOfKind(bare, sim::EnvironmentKind::kGround).environment.ground;
  for (std::size_t k = 0; k < g.size(); ++k)
    EXPECT_EQ(g[k].stiffness_N_per_m, g0[k].stiffness_N_per_m);
  // One leg on a rig carries the whole body.
  facts.legs = 1;
  EXPECT_DOUBLE_EQ(ScaledDesignProblem(leg, facts).problem.body->legs_in_stance, 1.0);
  std::string why;
  EXPECT_TRUE(p.IsValid(&why)) << why;
}

TEST(ScaledDesignProblem, TheBoxBracketsLambdaOfMeAndTheStartIsInsideTheConditions) {
  for (const LegModel& leg : {PaperLeg(), SlenderRodLeg({0.08, 0.2, 0.22}, {0.6, 0.9, 0.15})}) {
    LegModel l = leg;
    l.torque_limit_Nm = {20.0, 20.0, 30.0};
    const DesignProblem p = ScaledDesignProblem(l, {}).problem;
    TrajectoryProfile profile;
    std::string why;
    ASSERT_TRUE(
        ComputeTrajectoryProfile(l, CycloidGait(p.gait), p.trajectory_step_s, &profile, &why))
        << why;
    const double lo = *std::min_element(profile.me_min_kg.begin(), profile.me_min_kg.end());
    const double hi = *std::max_element(profile.me_max_kg.begin(), profile.me_max_kg.end());
    EXPECT_LT(p.bounds.H_kg.lower, lo);
    EXPECT_GT(p.bounds.H_kg.upper, hi);
    ASSERT_TRUE(p.start);
    const StartGains& s = *p.start;
    // Assumption 3 at every sample: lambda_min(M_e) + eps <= H <= lambda_max(M_e) - eps.
    for (int j = 0; j < profile.samples(); ++j) {
      EXPECT_GE(s.H_kg, profile.me_min_kg[j] + p.eps) << "sample " << j;
      EXPECT_LE(s.H_kg, profile.me_max_kg[j] - p.eps) << "sample " << j;
    }
    // The constant start's C2, C3, C4 (docs/theory.md section 10, Baselines).
    EXPECT_GT(s.D_N_s_per_m - s.alpha_per_s * s.H_kg, p.eps);
    EXPECT_GT(s.K_N_per_m + s.alpha_per_s * s.D_N_s_per_m - s.alpha_per_s * s.alpha_per_s * s.H_kg,
              p.eps);
    EXPECT_GT(s.alpha_per_s * s.K_N_per_m, p.eps);
    EXPECT_GE(s.K_N_per_m, p.bounds.K_N_per_m.lower);
    EXPECT_LE(s.K_N_per_m, p.bounds.K_N_per_m.upper);
    EXPECT_GE(s.D_N_s_per_m, p.bounds.D_N_s_per_m.lower);
    EXPECT_LE(s.D_N_s_per_m, p.bounds.D_N_s_per_m.upper);
    // The K box from the weakest joint: 20000 N/m x (20 / 15) x (L_ref / L)^2.
    const double r = paper_reference::kLegLength_m / LegLength(l);
    EXPECT_NEAR(p.bounds.K_N_per_m.upper, 20000.0 * (20.0 / 15.0) * r * r, 1e-8);
  }
}

TEST(ScaledDesignProblem, EveryDerivedNumberHasItsDerivationLine) {
  LegProblemFacts facts;
  facts.body_mass_kg = 3.0;
  facts.legs = 4;
  const LegProblem lp = ScaledDesignProblem(PaperLeg(), facts);
  for (const char* what :
       {"leg length", "standing load", "gait.period_s", "stance height", "bounds.H_kg",
        "bounds.K_N_per_m upper", "bounds.D_N_s_per_m", "bounds.alpha_per_s",
        "start:", "initial error", "body load", "terrain", "limits.peak_contact_force_N"}) {
    const bool found = std::any_of(lp.derivations.begin(), lp.derivations.end(),
                                   [&](const std::string& l) { return l.find(what) != l.npos; });
    EXPECT_TRUE(found) << "no derivation line for " << what;
  }
}

TEST(ScaledDesignProblem, RefusesBadFactsAndAGaitOutOfReach) {
  const LegModel leg = PaperLeg();
  auto expect_refused = [&](const LegProblemFacts& f, const std::string& word) {
    try {
      (void)ScaledDesignProblem(leg, f);
      ADD_FAILURE() << "accepted; expected a refusal naming " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  LegProblemFacts f;
  f.legs = 0;
  expect_refused(f, "legs");
  f = {};
  f.body_mass_kg = -1.0;
  expect_refused(f, "body mass");
  f = {};
  f.control_rate_Hz = 0.0;
  expect_refused(f, "control rate");
  f = {};
  f.gait = GaitParameters{};
  f.gait->z_stance_m = -2.0;  // below the leg's reach
  expect_refused(f, "gait");
}

}  // namespace
}  // namespace vic::design
