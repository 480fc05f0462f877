// Tests of the designer (designer/designer.h, docs/theory.md section 10) end to end on a
// reduced problem (one 0.4 s scenario: swing and touch-down on stiff
// ground): a fixed seed gives one result, the result is certified and no
// worse than the constant baseline, infeasible bounds name the binding
// constraints, and the switched baseline runs its two sets and is never
// certified.

#include "vic/designer/designer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "designer_test_support.h"
#include "vic/designer/acceptance.h"
#include "vic/designer/design_constraints.h"
#include "vic/designer/objective.h"
#include "vic/designer/schedule_family.h"
#include "vic/designer/thread_pool.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/leg_yaml.h"

namespace vic::design {
namespace {

using vic::testing::Profile;
using vic::testing::ReducedDesignProblem;

TEST(Design, FixedSeedGivesTheSameResultTwice) {
  DesignProblem p = ReducedDesignProblem();
  p.search.threads = 2;
  const DesignResult a = Design(p, nullptr);
  p.search.threads = 1;  // and the thread count does not matter either
  const DesignResult b = Design(p, nullptr);
  ASSERT_TRUE(a.designed.feasible);
  EXPECT_EQ(a.designed.x, b.designed.x);
  EXPECT_EQ(a.designed.validation_objective_m(), b.designed.validation_objective_m());
  EXPECT_EQ(a.constant->x, b.constant->x);
  ASSERT_TRUE(a.switched.has_value());
  EXPECT_EQ(a.switched->x, b.switched->x);
}

TEST(Design, ReducedProblemIsCertifiedAndNoWorseThanConstant) {
  const DesignProblem p = ReducedDesignProblem();
  const DesignResult r = Design(p, nullptr);
  ASSERT_TRUE(r.constant.has_value());
  ASSERT_TRUE(r.designed.accepted)
      << (r.designed.assessment.reasons.empty() ? "" : r.designed.assessment.reasons[0]);
  ASSERT_TRUE(r.constant->accepted);
  EXPECT_TRUE(r.designed.assessment.certified);
  EXPECT_EQ(r.designed.assessment.overall, Verdict::kCertified);
  // The designed search starts from the constant optimum and keeps its best.
  EXPECT_LE(r.designed.design_objective_m, r.constant->design_objective_m);
  EXPECT_LE(r.ratio_to_constant,
            1.0 + 1e-3);  // validation at the fine step, within its 0.4 % of the design's
  // The accepted schedule re-certifies independently, for all t.
  CertifierOptions o;
  o.eps = p.eps;
  for (const ConditionResult& c :
       CertifySchedule(r.designed.assessment.schedule, ConditionSet::kRederived, o))
    EXPECT_EQ(c.verdict, Verdict::kCertified) << ConditionName(c.id);
  // The scores are the validation runs', term by term.
  EXPECT_EQ(r.designed.score.name, "designed");
  EXPECT_TRUE(r.designed.score.certified);
  EXPECT_EQ(r.designed.score.objective_m, r.designed.validation_objective_m());
  EXPECT_EQ(r.designed.score.peak_contact_force_N,
            r.designed.assessment.validation.runs[0].peak_contact_force_N);
  ASSERT_TRUE(r.switched.has_value());
  EXPECT_EQ(r.switched->score.name, "switched");
  EXPECT_FALSE(r.switched->score.certified);
  EXPECT_FALSE(r.switched->accepted);
  if (r.switched->assessment.validation_ok) {
    EXPECT_DOUBLE_EQ(r.ratio_to_switched,
                     r.designed.validation_objective_m() / r.switched->validation_objective_m());
  }
  // The paper's Table 1 schedule is infeasible for the reasons of docs/theory.md section 8.
  ASSERT_TRUE(r.paper.has_value()) << "the reduced problem has the paper's leg and gait";
  EXPECT_FALSE(r.paper->accepted());
  bool a3 = false;
  for (const std::string& why : r.paper->reasons) a3 = a3 || why.rfind("A3.lower", 0) == 0;
  EXPECT_TRUE(a3);
}

// The paper's schedule is assessed only on the leg and gait it was chosen
// for: the default problem's (read from data/), not another leg's, a moved
// gait's, or the same leg with a rotor's inertia.
TEST(Designer, ThePaperScheduleAppliesOnlyToThePapersLegAndGait) {
  const DesignProblem p = io::DefaultDesignProblem();
  EXPECT_TRUE(PaperScheduleApplies(p.leg, p.gait));
  EXPECT_TRUE(PaperScheduleApplies(PaperLeg(), GaitParameters{}));
  GaitParameters slower;
  slower.period_s = 1.1;
  EXPECT_FALSE(PaperScheduleApplies(PaperLeg(), slower));
  GaitParameters lower;
  lower.z_stance_m -= 0.01;
  EXPECT_FALSE(PaperScheduleApplies(PaperLeg(), lower));
  LegModel heavier = PaperLeg();
  heavier.link[2].mass_kg *= 1.01;
  EXPECT_FALSE(PaperScheduleApplies(heavier, GaitParameters{}));
  LegModel longer = PaperLeg();
  longer.joint[2].origin_xyz_m *= 1.05;
  UpdateChainShape(&longer);
  EXPECT_FALSE(PaperScheduleApplies(longer, GaitParameters{}));
  LegModel geared = PaperLeg();
  geared.joint[2].armature_kgm2 = 1e-3;
  EXPECT_FALSE(PaperScheduleApplies(geared, GaitParameters{}));
  EXPECT_FALSE(PaperScheduleApplies(
      io::LoadLegYaml(std::string(VIC_SOURCE_DIR) + "/data/go1_leg.yaml"), GaitParameters{}));
}

// The default problem without its body (the hip held, 0.3 N in stance)
// and with one short search (10 gradient evaluations, one start, no
// baselines): its schedule, compliant in stance, leans on C4 between the 64
// design samples, and the certifier sends it back.
DesignProblem ShortDefaultSearch() {
  DesignProblem p = io::DefaultDesignProblem();
  p.body.reset();
  for (DesignScenario& d : p.scenarios) {
    d.scenario.environment.stance_force_N = Vector3d(0.0, 0.0, 0.3);
    d.scenario.environment.body_mass_kg = 0.0;
  }
  p.search.gradient_evaluations = 10;
  p.search.random_starts = 0;
  p.search.best_point_restarts = 0;
  p.constant_baseline = false;
  p.switched_baseline = false;
  return p;
}

// The short search of the default problem (above): every round says what it
// changed, and the sample doublings it reports are the ones the last round
// used.
TEST(Design, EachTighteningRoundSaysWhatItChangedAndWhy) {
  const DesignProblem p = ShortDefaultSearch();
  const DesignResult r = Design(p, nullptr);
  const FamilyDesign& f = r.designed;
  ASSERT_TRUE(f.accepted);
  ASSERT_GE(f.tightening_rounds, 1) << "the short search needed no tightening round";
  std::vector<int> lines_of_round(f.tightening_rounds + 2, 0);
  int doublings = 0;
  for (const std::string& t : f.tightenings) {
    int round = 0;
    ASSERT_EQ(std::sscanf(t.c_str(), "round %d: ", &round), 1) << t;
    ASSERT_GE(round, 2) << t;
    ASSERT_LE(round, f.tightening_rounds + 1) << t;
    ++lines_of_round[round];
    if (t.find("design samples per period") != std::string::npos) ++doublings;
  }
  for (int k = 2; k <= f.tightening_rounds + 1; ++k)
    EXPECT_GT(lines_of_round[k], 0) << "round " << k << " does not say what it tightened";
  EXPECT_EQ(f.design_samples, p.design_samples << doublings);
  // A condition's line names it and the witness the certifier found.
  bool named = false;
  for (const std::string& t : f.tightenings)
    named = named || (t.find(" violated (the certifier's worst margin ") != std::string::npos &&
                      t.find(" at t = ") != std::string::npos);
  EXPECT_TRUE(named);
}

// A tightening round starts from the last design with its harmonics scaled
// just enough to satisfy the raised margins at the new samples: inside its
// cheap constraints, and with an objective next to the last design's (the
// scaling is slight), so the round improves on the last design instead of
// restarting from outside.
TEST(Design, ATighteningRoundStartsInsideItsConditionsNextToTheLastDesign) {
  const DesignProblem p = ShortDefaultSearch();
  const DesignResult r = Design(p, nullptr);
  const FamilyDesign& f = r.designed;
  ASSERT_GE(f.tightening_rounds, 1) << "the short search needed no tightening round";
  int rounds_seen = 0;
  for (std::size_t i = 1; i < f.stages.size(); ++i) {
    const StageReport& s = f.stages[i];
    if (s.stage.find(": start") == std::string::npos) continue;
    ++rounds_seen;
    EXPECT_NE(s.stop_reason.find("(0 outside the cheap constraints)"), std::string::npos)
        << s.stage << ": " << s.stop_reason;
    const double last = f.stages[i - 1].objective_after_m;  // the last round's result
    EXPECT_LE(s.objective_after_m, 1.05 * last) << s.stage;
  }
  EXPECT_EQ(rounds_seen, f.tightening_rounds);
}

// The number of starts a family's first stage simulated ("5 starts (2
// outside the cheap constraints)").
int StartCount(const FamilyDesign& f) {
  EXPECT_FALSE(f.stages.empty());
  EXPECT_EQ(f.stages.front().stage, "start");
  return std::stoi(f.stages.front().stop_reason);
}

// A Pareto sweep hands each design the one before it (WarmStarts): each
// family gets the warm point as one more start, simulated as the others,
// so that its first stage already knows a point as good as the earlier
// design; a vector of another family's size is not a start of this one.
TEST(Design, AWarmStartJoinsEachFamilysStartsAndOneOfAnotherSizeDoesNot) {
  const DesignProblem p = ReducedDesignProblem();
  const DesignResult cold = Design(p, nullptr);
  ASSERT_TRUE(cold.designed.feasible && cold.constant && cold.constant->feasible && cold.switched &&
              cold.switched->feasible);
  WarmStarts warm;
  warm.designed = cold.designed.x;
  warm.constant = cold.constant->x;
  warm.switched = cold.switched->x;
  const DesignResult r = Design(p, nullptr, warm);
  EXPECT_EQ(StartCount(r.designed), StartCount(cold.designed) + 1);
  EXPECT_EQ(StartCount(*r.constant), StartCount(*cold.constant) + 1);
  EXPECT_EQ(StartCount(*r.switched), StartCount(*cold.switched) + 1);
  // The cold design's result satisfies the first round's constraints (the
  // last round's were tighter), so the start stage knows its objective.
  EXPECT_LE(r.designed.stages.front().objective_after_m,
            cold.designed.design_objective_m * (1.0 + 1e-12));
  EXPECT_LE(r.designed.design_objective_m, cold.designed.design_objective_m * (1.0 + 1e-12));

  WarmStarts wrong;
  wrong.designed = cold.constant->x;  // the constant family's size
  const DesignResult same = Design(p, nullptr, wrong);
  EXPECT_EQ(StartCount(same.designed), StartCount(cold.designed));
  EXPECT_EQ(same.designed.x, cold.designed.x);
}

TEST(Design, InfeasibleBoundsEndWithTheBindingConstraints) {
  DesignProblem p = ReducedDesignProblem();
  // H below lambda_min(M_e) ~ 0.13 kg everywhere: Assumption 3 cannot hold.
  p.bounds.H_kg = {0.01, 0.05};
  p.start->H_kg = 0.05;
  const DesignResult r = Design(p, nullptr);
  EXPECT_FALSE(r.designed.feasible);
  EXPECT_FALSE(r.designed.accepted);
  ASSERT_FALSE(r.designed.binding.empty());
  bool a3 = false, bound = false;
  for (const std::string& b : r.designed.binding) {
    a3 = a3 || b.rfind("A3.lower", 0) == 0;
    bound = bound || b.find("bounds.H_kg upper") != std::string::npos;
  }
  EXPECT_TRUE(a3);
  EXPECT_TRUE(bound);
}

TEST(SwitchedFamily, EqualSetsRunAsTheConstantScheduleAndDifferentSetsSwitch) {
  const DesignProblem p = ReducedDesignProblem();
  ThreadPool pool(1);
  const TrackingObjective obj(p, 1e-3, &pool);
  ScheduleFamilyOptions o;
  o.harmonics = 0;
  o.switched = true;
  const ScheduleFamily f(o, p.bounds, p.omega_rad_per_s());
  ASSERT_EQ(f.size(), 2 * f.schedule_size());
  const ImpedanceSchedule a =
      ConstantSchedule(0.2 * Matrix3d::Identity(), 24 * Matrix3d::Identity(),
                       8000 * Matrix3d::Identity(), 5, p.omega_rad_per_s());
  ImpedanceSchedule b = a;
  b.K.constant = 800 * Matrix3d::Identity();
  std::vector<double> same, different;
  ASSERT_TRUE(f.Encode(a, &same, nullptr));
  ASSERT_TRUE(f.EncodeSwitched(a, b, &different, nullptr));
  // (Encode and Decode go through log and exp: equal to round-off.)
  const double J_a = obj.Evaluate(a).objective_m2;
  EXPECT_NEAR(obj.Evaluate(f, same.data()).objective_m2, J_a, 1e-9 * J_a);
  // Stiff in swing, soft in stance: the swing samples (t < 0.25 s, before
  // any switch) are those of `a`; the stance ones differ.
  std::vector<Trace> ta, tab;
  obj.Evaluate(a, &ta);
  obj.Evaluate(a, &tab, &b);
  ASSERT_EQ(ta[0].size(), tab[0].size());
  bool stance_differs = false;
  for (std::size_t k = 0; k < ta[0].size(); ++k) {
    if (ta[0][k].t_s < 0.25 - 1e-9) {
      EXPECT_EQ(ta[0][k].foot_m, tab[0][k].foot_m) << k;
    }
    if (ta[0][k].t_s > 0.26) stance_differs = stance_differs || ta[0][k].foot_m != tab[0][k].foot_m;
  }
  EXPECT_TRUE(stance_differs);
  const double J_ab = obj.Evaluate(a, &b).objective_m2;
  EXPECT_NEAR(obj.Evaluate(f, different.data()).objective_m2, J_ab, 1e-9 * J_ab);
  // The constraints hold for each set on its own; never certified.
  const TrajectoryProfile profile = Profile(p);
  const DesignConstraints c(p, f, profile, 16, ExtraMargins{});
  EXPECT_EQ(c.size(), 2 * c.per_schedule());
  const TrackingObjective validation(p, 0.0, &pool);
  const Assessment s = AssessSwitched(p, a, b, validation, "switched");
  EXPECT_FALSE(s.certified);
  EXPECT_FALSE(s.accepted());
  ASSERT_TRUE(s.stance_schedule.has_value());
  EXPECT_TRUE(s.validation_ok);
  ASSERT_FALSE(s.reasons.empty());
  EXPECT_NE(s.reasons[0].find("not certifiable"), std::string::npos);
}

}  // namespace
}  // namespace vic::design
