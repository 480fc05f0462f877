// Tests of the designer (SPEC 10): the decision vector, the cheap
// constraints, the objective and its Jacobian, the thread pool, the staged
// search and the acceptance, on a reduced problem (one 0.4 s scenario:
// swing and touch-down on stiff ground) that runs in about a second.

#include "vic/designer/designer.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <stdexcept>

#include "reduced_design_problem.h"
#include "test_support.h"
#include "vic/designer/acceptance.h"
#include "vic/designer/autodiff.h"
#include "vic/designer/design_constraints.h"
#include "vic/designer/objective.h"
#include "vic/designer/schedule_family.h"
#include "vic/designer/search.h"
#include "vic/designer/thread_pool.h"

namespace vic::design {
namespace {

using vic::testing::ReducedDesignProblem;

TrajectoryProfile Profile(const DesignProblem& p) {
  TrajectoryProfile profile;
  std::string why;
  EXPECT_TRUE(
      ComputeTrajectoryProfile(p.leg, CycloidGait(p.gait), p.trajectory_step_s, &profile, &why))
      << why;
  return profile;
}

std::vector<double> RandomPoint(const ScheduleFamily& f, std::mt19937* rng) {
  std::vector<double> x(f.size());
  for (int i = 0; i < f.size(); ++i) {
    std::uniform_real_distribution<double> u(f.lower()[i], f.upper()[i]);
    x[i] = u(*rng);
  }
  return x;
}

using Jet = ceres::Jet<double, kJacobianLanes>;

// ---------------------------------------------------------------------------

TEST(ScheduleFamily, EncodeInvertsDecode) {
  DesignBounds bounds;
  for (MatrixStructure structure : {MatrixStructure::kDiagonal, MatrixStructure::kFull}) {
    const ScheduleFamily f({2, structure}, bounds, 2 * M_PI);
    EXPECT_EQ(f.size(), (structure == MatrixStructure::kDiagonal ? 3 : 6) * 5 * 3 + 1);
    std::mt19937 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
      const std::vector<double> x = RandomPoint(f, &rng);
      std::vector<double> back;
      std::string why;
      ASSERT_TRUE(f.Encode(f.Decode(x), &back, &why)) << why;
      for (int i = 0; i < f.size(); ++i) EXPECT_NEAR(back[i], x[i], 1e-12) << f.names()[i];
    }
  }
}

TEST(ScheduleFamily, LogScaleSpansTheBoundsAndHarmonicsAreRelative) {
  DesignBounds bounds;
  const ScheduleFamily f({1, MatrixStructure::kDiagonal}, bounds, 2 * M_PI);
  std::vector<double> x(f.size(), 0.0);
  ImpedanceSchedule s = f.Decode(x);
  EXPECT_DOUBLE_EQ(s.H.constant(0, 0), bounds.H_kg.lower);
  EXPECT_DOUBLE_EQ(s.alpha, bounds.alpha_per_s.lower);
  for (int i = 0; i < f.size(); ++i) x[i] = f.upper()[i];
  s = f.Decode(x);
  EXPECT_NEAR(s.K.constant(2, 2), bounds.K_N_per_m.upper, 1e-9 * bounds.K_N_per_m.upper);
  EXPECT_NEAR(s.K.cos_coeff[0](2, 2), bounds.max_relative_harmonic * s.K.constant(2, 2), 1e-9);
  // Outside the box: not encodable, with a reason naming the bound.
  s.K.constant(0, 0) = 2 * bounds.K_N_per_m.upper;
  std::vector<double> back;
  std::string why;
  EXPECT_FALSE(f.Encode(s, &back, &why));
  EXPECT_NE(why.find("bounds.K_N_per_m"), std::string::npos) << why;
}

TEST(ScheduleFamily, JetDecodeCarriesTheDerivative) {
  const ScheduleFamily f({1, MatrixStructure::kFull}, DesignBounds{}, 2 * M_PI);
  std::mt19937 rng(3);
  const std::vector<double> x = RandomPoint(f, &rng);
  // d K(0.3 s)(0, 1) / d x_j by forward mode against a central difference.
  const double h = 1e-6;
  // Layout (full, 1 harmonic): per matrix 3 diagonal + 3 coupling + 6 cos + 6
  // sin; K starts at 36: K0_11, K0_22, K0_12 (coupling), Kc1_12, then alpha.
  ASSERT_EQ(f.size(), 55);
  for (int j : {36, 37, 39, 45, 54}) {
    std::vector<Jet> xj(f.size());
    for (int i = 0; i < f.size(); ++i) xj[i] = Jet(x[i]);
    xj[j].v[0] = 1.0;
    const ImpedanceScheduleT<Jet> sj = f.Decode<Jet>(xj.data());
    const Jet k01 = sj.K.Evaluate(sj.omega_rad_per_s, 0.3)(0, 1) + sj.alpha;
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const ImpedanceSchedule sp = f.Decode(xp), sm = f.Decode(xm);
    const double fd = ((sp.K.Evaluate(sp.omega_rad_per_s, 0.3)(0, 1) + sp.alpha) -
                       (sm.K.Evaluate(sm.omega_rad_per_s, 0.3)(0, 1) + sm.alpha)) /
                      (2 * h);
    EXPECT_NEAR(k01.v[0], fd, 1e-6 * std::max(1.0, std::abs(fd))) << f.names()[j];
  }
}

// ---------------------------------------------------------------------------

TEST(DesignConstraints, EqualTheConditionMarginsAtTheSamples) {
  const DesignProblem p = ReducedDesignProblem();
  const TrajectoryProfile profile = Profile(p);
  const ScheduleFamily f(p.family, p.bounds, p.omega_rad_per_s());
  const int samples = 16;
  const DesignConstraints c(p, f, profile, samples, ExtraMargins{}, 4);
  std::mt19937 rng(11);
  const ImpedanceSchedule s = f.Decode(RandomPoint(f, &rng));
  std::vector<double> g(c.size());
  c.Evaluate(s, g.data());
  // Recompute each constraint from the library's own margins (SPEC 8).
  for (int i = 0; i < c.size(); ++i) {
    const ConstraintInfo& info = c.info()[i];
    double worst = -1e300;
    if (IsScheduleCondition(info.id)) {
      for (int j = 0; j < samples; ++j) {
        const double t = j / static_cast<double>(samples);
        if (t < info.begin_s - 1e-12 || t >= info.end_s - 1e-12) continue;
        ScheduleState<double> state;
        EvaluateScheduleState(s, t, &state);
        worst = std::max(worst, -ConditionMargin(info.id, state, s.alpha, p.eps) / info.scale);
      }
    } else {
      for (int j = 0; j < profile.samples(); ++j) {
        const double t = profile.step_s * j;
        if (t < info.begin_s - 1e-12 || t >= info.end_s - 1e-12) continue;
        double lower, upper;
        Assumption3Margins(s.H.Evaluate(s.omega_rad_per_s, t), profile.me_min_kg[j],
                           profile.me_max_kg[j], p.eps, &lower, &upper);
        worst = std::max(worst, -(info.id == ConditionId::kA3Lower ? lower : upper) / info.scale);
      }
    }
    // The soft minimum is below the worst margin (g above the worst
    // sample's), by at most log(samples of the run) / sharpness.
    const double run_samples =
        IsScheduleCondition(info.id) ? samples / 4.0 : profile.samples() / 4.0;
    EXPECT_GE(g[i], worst - 1e-12) << ConditionName(info.id) << " run " << i;
    EXPECT_LE(g[i], worst + std::log(run_samples) / kSoftMinSharpness + 1e-12)
        << ConditionName(info.id) << " run " << i;
  }
}

TEST(DesignConstraints, JetEvaluationMatchesDoubleAndFiniteDifferences) {
  const DesignProblem p = ReducedDesignProblem();
  const TrajectoryProfile profile = Profile(p);
  const ScheduleFamily f(p.family, p.bounds, p.omega_rad_per_s());
  const DesignConstraints c(p, f, profile, 32, ExtraMargins{});
  std::mt19937 rng(5);
  const std::vector<double> x = RandomPoint(f, &rng);
  std::vector<double> g(c.size());
  c.Evaluate(x.data(), g.data());
  const int j = 13;  // a harmonic of D
  std::vector<Jet> xj(f.size());
  for (int i = 0; i < f.size(); ++i) xj[i] = Jet(x[i]);
  xj[j].v[0] = 1.0;
  std::vector<Jet> gj(c.size());
  c.Evaluate<Jet>(f.Decode<Jet>(xj.data()), gj.data());
  const double h = 1e-7;
  std::vector<double> xp = x, xm = x, gp(c.size()), gm(c.size());
  xp[j] += h;
  xm[j] -= h;
  c.Evaluate(xp.data(), gp.data());
  c.Evaluate(xm.data(), gm.data());
  for (int i = 0; i < c.size(); ++i) {
    EXPECT_DOUBLE_EQ(gj[i].a, g[i]);
    // The worst sample of a run can switch within +-h: then the difference
    // is not the derivative of either; skip those.
    const double fd = (gp[i] - gm[i]) / (2 * h);
    const double one_sided = (gp[i] - g[i]) / h;
    if (std::abs(fd - one_sided) > 1e-3 * std::max(1.0, std::abs(fd))) continue;
    EXPECT_NEAR(gj[i].v[0], fd, 1e-5 * std::max(1.0, std::abs(fd))) << i;
  }
}

TEST(DesignConstraints, DescribeNamesTheViolatedConditionAndWhen) {
  const DesignProblem p = ReducedDesignProblem();
  const TrajectoryProfile profile = Profile(p);
  const ScheduleFamily f(p.family, p.bounds, p.omega_rad_per_s());
  const DesignConstraints c(p, f, profile, 32, ExtraMargins{});
  // H far below lambda_min(M_e) = 0.13 kg: Assumption 3 fails everywhere.
  const ImpedanceSchedule s =
      ConstantSchedule(0.06 * Matrix3d::Identity(), 30 * Matrix3d::Identity(),
                       600 * Matrix3d::Identity(), 5, p.omega_rad_per_s());
  std::vector<double> g(c.size());
  c.Evaluate(s, g.data());
  const std::vector<std::string> lines = c.Describe(g.data(), 0.0);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("A3.lower", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("8 of 8"), std::string::npos) << lines[0];
}

// ---------------------------------------------------------------------------

TEST(ThreadPool, RunsEveryTaskOnceAndRethrowsTheFirstError) {
  ThreadPool pool(3);
  std::vector<std::atomic<int>> hits(100);
  pool.ParallelFor(100, [&](int i) { hits[i]++; });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
  EXPECT_THROW(pool.ParallelFor(10,
                                [](int i) {
                                  if (i == 7) throw std::runtime_error("task 7");
                                }),
               std::runtime_error);
  // Still usable afterwards.
  std::atomic<int> sum{0};
  pool.ParallelFor(10, [&](int i) { sum += i; });
  EXPECT_EQ(sum.load(), 45);
}

TEST(TrackingObjective, ResidualsSquaredSumToTheObjective) {
  const DesignProblem p = ReducedDesignProblem();
  ThreadPool pool(2);
  const TrackingObjective obj(p, 1e-3, &pool);
  const ScheduleFamily f(p.family, p.bounds, p.omega_rad_per_s());
  std::vector<double> x;
  ASSERT_TRUE(f.Encode(ConstantSchedule(0.2 * Matrix3d::Identity(), 24 * Matrix3d::Identity(),
                                        8000 * Matrix3d::Identity(), 5, p.omega_rad_per_s()),
                       &x, nullptr));
  std::vector<double> r(obj.residual_count());
  Evaluation e;
  ASSERT_TRUE(obj.Residuals(f, x.data(), r.data(), nullptr, &e));
  double sum = 0.0;
  for (double v : r) sum += v * v;
  EXPECT_NEAR(sum, e.objective_m2, 1e-12 * e.objective_m2);
  // 0.4 s at 500 Hz: 200 samples of 3 entries.
  EXPECT_EQ(obj.residual_count(), 600);
  EXPECT_EQ(e.runs[0].samples, 200);
  // And the same as Evaluate() of the decoded schedule.
  const Evaluation e2 = obj.Evaluate(f.Decode(x));
  EXPECT_DOUBLE_EQ(e2.objective_m2, e.objective_m2);
  EXPECT_GT(e.runs[0].peak_contact_force_N, 1.0);  // it does reach the ground
}

TEST(TrackingObjective, JacobianMatchesCentralDifferences) {
  DesignProblem p = ReducedDesignProblem();
  // Without ground damping the contact force is continuous at touch-down
  // (k pen = 0 there). With damping it jumps by c v, and the forward-mode
  // derivative, which holds the located crossing time fixed, misses that
  // jump's share (measured here: 0.15 % of dJ/dK0_33 with 20 N s/m).
  p.scenarios[0].scenario.environment.ground_damping_N_s_per_m = 0.0;
  ThreadPool pool(2);
  const TrackingObjective obj(p, 1e-3, &pool);
  const ScheduleFamily f(p.family, p.bounds, p.omega_rad_per_s());
  std::vector<double> x;
  ASSERT_TRUE(f.Encode(ConstantSchedule(0.2 * Matrix3d::Identity(), 24 * Matrix3d::Identity(),
                                        8000 * Matrix3d::Identity(), 5, p.omega_rad_per_s()),
                       &x, nullptr));
  // Layout (diagonal, 1 harmonic): H0 0-2, Hc1 3-5, Hs1 6-8, D 9-17, K 18-26, alpha 27.
  x[3] = 0.2;   // Hc1_11
  x[12] = 0.1;  // Dc1_11
  const int n = f.size(), m = obj.residual_count();
  std::vector<double> r(m), J(static_cast<std::size_t>(m) * n), limit_gradient;
  Evaluation e;
  ASSERT_TRUE(obj.Residuals(f, x.data(), r.data(), J.data(), &e, &limit_gradient));
  // The Jet run's values are the double run's.
  std::vector<double> r0(m);
  ASSERT_TRUE(obj.Residuals(f, x.data(), r0.data(), nullptr, nullptr));
  for (int i = 0; i < m; ++i) EXPECT_NEAR(r[i], r0[i], 1e-12);
  // Gradient of J = |r|^2 along a few variables against central differences
  // of J itself (the residuals are piecewise smooth: saturation and contact
  // switch, so compare the sum, step 1e-6 in the normalised variables).
  for (int j : {2, 12, 20, 23, n - 1}) {
    double g = 0.0;
    for (int i = 0; i < m; ++i) g += 2.0 * r[i] * J[static_cast<std::size_t>(i) * n + j];
    const double h = 1e-6;
    std::vector<double> xp = x, xm = x, rp(m), rm(m);
    xp[j] += h;
    xm[j] -= h;
    ASSERT_TRUE(obj.Residuals(f, xp.data(), rp.data(), nullptr, nullptr));
    ASSERT_TRUE(obj.Residuals(f, xm.data(), rm.data(), nullptr, nullptr));
    double jp = 0.0, jm = 0.0;
    for (int i = 0; i < m; ++i) {
      jp += rp[i] * rp[i];
      jm += rm[i] * rm[i];
    }
    const double fd = (jp - jm) / (2 * h);
    EXPECT_NEAR(g, fd, 1e-3 * std::abs(fd) + 1e-12) << f.names()[j];
  }
  ASSERT_EQ(limit_gradient.size(), static_cast<std::size_t>(4 * n));
}

// The search's gradient: dJ/dx by forward-mode Jets against central
// differences of J, on every variable of a harmonic family (ground damping 0:
// see JacobianMatchesCentralDifferences), and equal to 2 r^T dr/dx.
TEST(TrackingObjective, GradientMatchesCentralDifferencesAndTheJacobian) {
  DesignProblem p = ReducedDesignProblem();
  p.scenarios[0].scenario.environment.ground_damping_N_s_per_m = 0.0;
  ThreadPool pool(2);
  const TrackingObjective obj(p, 1e-3, &pool);
  const ScheduleFamily f({2, MatrixStructure::kDiagonal}, p.bounds, p.omega_rad_per_s());
  std::vector<double> x;
  ASSERT_TRUE(f.Encode(ConstantSchedule(0.2 * Matrix3d::Identity(), 24 * Matrix3d::Identity(),
                                        3000 * Matrix3d::Identity(), 5, p.omega_rad_per_s()),
                       &x, nullptr));
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int i = 0; i < f.size(); ++i) {
    if (f.names()[i].find('0') == std::string::npos) x[i] = u(rng);  // small harmonics
  }
  const int n = f.size(), m = obj.residual_count();
  double J = 0.0;
  std::vector<double> grad(n);
  Evaluation e;
  ASSERT_TRUE(obj.Gradient(f, x.data(), &J, grad.data(), &e));
  EXPECT_NEAR(J, e.objective_m2, 1e-12 * J);
  std::vector<double> r(m), jac(static_cast<std::size_t>(m) * n);
  ASSERT_TRUE(obj.Residuals(f, x.data(), r.data(), jac.data(), nullptr));
  // Central differences of J at h = 1e-5 (truncation and round-off below
  // 1e-4 of the gradient's scale). The forward-mode derivative holds each
  // located contact crossing time fixed, which the differences do not: up to
  // 0.12 % of the largest component measured here, hence 0.5 %.
  const double h = 1e-5;
  double scale = 0.0;
  for (double g : grad) scale = std::max(scale, std::abs(g));
  ASSERT_GT(scale, 0.0);
  for (int j = 0; j < n; ++j) {
    double from_jacobian = 0.0;
    for (int i = 0; i < m; ++i)
      from_jacobian += 2.0 * r[i] * jac[static_cast<std::size_t>(i) * n + j];
    EXPECT_NEAR(grad[j], from_jacobian, 1e-9 * scale) << f.names()[j];
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const double fd =
        (obj.Evaluate(f, xp.data()).objective_m2 - obj.Evaluate(f, xm.data()).objective_m2) /
        (2 * h);
    EXPECT_NEAR(grad[j], fd, 5e-3 * scale) << f.names()[j];
  }
}

TEST(DesignConstraints, JacobianMatchesCentralDifferences) {
  const DesignProblem p = ReducedDesignProblem();
  const TrajectoryProfile profile = Profile(p);
  const ScheduleFamily f({2, MatrixStructure::kFull}, p.bounds, p.omega_rad_per_s());
  const DesignConstraints c(p, f, profile, 32, ExtraMargins{});
  std::mt19937 rng(23);
  std::vector<double> x = RandomPoint(f, &rng);
  const int n = f.size(), m = c.size();
  std::vector<double> g(m), jac(static_cast<std::size_t>(m) * n);
  c.Evaluate(x.data(), g.data(), jac.data());
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    std::vector<double> xp = x, xm = x, gp(m), gm(m);
    xp[j] += h;
    xm[j] -= h;
    c.Evaluate(xp.data(), gp.data());
    c.Evaluate(xm.data(), gm.data());
    for (int i = 0; i < m; ++i) {
      const double fd = (gp[i] - gm[i]) / (2 * h);
      // The soft minimum is smooth; lambda_min is smooth where it is simple
      // (a random full point: almost surely), so no kink lies within +-h.
      EXPECT_NEAR(jac[static_cast<std::size_t>(i) * n + j], fd, 1e-5 * std::max(1.0, std::abs(fd)))
          << "constraint " << i << ", " << f.names()[j];
    }
  }
}

TEST(TrackingObjective, DoesNotDependOnTheThreadCount) {
  DesignProblem p = ReducedDesignProblem();
  // Two scenarios so that there is something to run in parallel.
  p.scenarios.push_back(p.scenarios[0]);
  p.scenarios[1].scenario.controller_model = ScaleMasses(p.leg, {1.2, 0.8, 1.2});
  const ImpedanceSchedule s =
      ConstantSchedule(0.2 * Matrix3d::Identity(), 24 * Matrix3d::Identity(),
                       8000 * Matrix3d::Identity(), 5, p.omega_rad_per_s());
  ThreadPool one(1), three(3);
  const Evaluation a = TrackingObjective(p, 1e-3, &one).Evaluate(s);
  const Evaluation b = TrackingObjective(p, 1e-3, &three).Evaluate(s);
  EXPECT_EQ(a.objective_m2, b.objective_m2);
  EXPECT_EQ(a.runs[1].peak_contact_force_N, b.runs[1].peak_contact_force_N);
}

// ---------------------------------------------------------------------------

// ---------------------------------------------------------------------------

TEST(Search, NeverLosesItsFeasibleStartAndEndsFeasible) {
  const DesignProblem p = ReducedDesignProblem();
  const TrajectoryProfile profile = Profile(p);
  ThreadPool pool(2);
  const ScheduleFamily f(p.family, p.bounds, p.omega_rad_per_s());
  const DesignConstraints c(p, f, profile, p.design_samples, ExtraMargins{});
  const TrackingObjective obj(p, p.search.design_dt_s, &pool);
  std::vector<double> start;
  ASSERT_TRUE(f.Encode(ConstantSchedule(0.2 * Matrix3d::Identity(), 24 * Matrix3d::Identity(),
                                        8000 * Matrix3d::Identity(), 5, p.omega_rad_per_s()),
                       &start, nullptr));
  SearchInput in;
  in.problem = &p;
  in.family = &f;
  in.constraints = &c;
  in.objective = &obj;
  in.starts = {start};
  in.label = "test";
  int reports = 0;
  const SearchResult r = RunSearch(in, [&](const SearchProgress&) { ++reports; });
  ASSERT_TRUE(r.feasible);
  EXPECT_TRUE(std::isfinite(r.start_objective_m));
  // The result is the best point seen: never worse than the feasible start,
  // and what it reports is what a fresh evaluation of it gives.
  EXPECT_LE(r.evaluation.objective_m(), r.start_objective_m);
  // (The gradient stage's values come from its Jet runs: equal to round-off.)
  EXPECT_NEAR(obj.Evaluate(f, r.x.data()).objective_m2, r.evaluation.objective_m2,
              1e-9 * r.evaluation.objective_m2);
  EXPECT_LE(c.MaxViolation(r.x.data()), 0.0);
  EXPECT_LE(r.evaluation.limit_violation, 0.0);
  EXPECT_GT(reports, 0);
  // Each stage starts from the best so far and never loses it.
  ASSERT_GE(r.stages.size(), 2u);
  for (std::size_t i = 1; i < r.stages.size(); ++i) {
    EXPECT_LE(r.stages[i].objective_after_m, r.stages[i].objective_before_m) << r.stages[i].stage;
  }
}

TEST(Design, FixedSeedGivesTheSameResultTwice) {
  DesignProblem p = ReducedDesignProblem();
  p.search.threads = 2;
  const DesignResult a = Design(p, nullptr);
  p.search.threads = 1;  // and the thread count does not matter either
  const DesignResult b = Design(p, nullptr);
  ASSERT_TRUE(a.variable.feasible);
  EXPECT_EQ(a.variable.x, b.variable.x);
  EXPECT_EQ(a.variable.validation_objective_m(), b.variable.validation_objective_m());
  EXPECT_EQ(a.constant->x, b.constant->x);
  ASSERT_TRUE(a.switched.has_value());
  EXPECT_EQ(a.switched->x, b.switched->x);
}

TEST(Design, ReducedProblemIsCertifiedAndNoWorseThanConstant) {
  const DesignProblem p = ReducedDesignProblem();
  const DesignResult r = Design(p, nullptr);
  ASSERT_TRUE(r.constant.has_value());
  ASSERT_TRUE(r.variable.accepted)
      << (r.variable.assessment.reasons.empty() ? "" : r.variable.assessment.reasons[0]);
  ASSERT_TRUE(r.constant->accepted);
  EXPECT_TRUE(r.variable.assessment.certified);
  EXPECT_EQ(r.variable.assessment.overall, Verdict::kCertified);
  // The variable search starts from the constant optimum and keeps its best.
  EXPECT_LE(r.variable.design_objective_m, r.constant->design_objective_m);
  EXPECT_LE(r.ratio_to_constant,
            1.0 + 1e-3);  // validation at the fine step, within its 0.4 % of the design's
  // The accepted schedule re-certifies independently, for all t.
  CertifierOptions o;
  o.eps = p.eps;
  for (const ConditionResult& c :
       CertifySchedule(r.variable.assessment.schedule, ConditionSet::kRederived, o))
    EXPECT_EQ(c.verdict, Verdict::kCertified) << ConditionName(c.id);
  // The scores are the validation runs', term by term.
  EXPECT_EQ(r.variable.score.name, "designed");
  EXPECT_TRUE(r.variable.score.certified);
  EXPECT_EQ(r.variable.score.objective_m, r.variable.validation_objective_m());
  EXPECT_EQ(r.variable.score.peak_contact_force_N,
            r.variable.assessment.validation.runs[0].peak_contact_force_N);
  ASSERT_TRUE(r.switched.has_value());
  EXPECT_EQ(r.switched->score.name, "switched");
  EXPECT_FALSE(r.switched->score.certified);
  EXPECT_FALSE(r.switched->accepted);
  if (r.switched->assessment.validation_ok) {
    EXPECT_DOUBLE_EQ(r.ratio_to_switched,
                     r.variable.validation_objective_m() / r.switched->validation_objective_m());
  }
  // The paper's Table 1 schedule is infeasible for the reasons of SPEC 8.
  EXPECT_FALSE(r.paper.accepted());
  bool a3 = false;
  for (const std::string& why : r.paper.reasons) a3 = a3 || why.rfind("A3.lower", 0) == 0;
  EXPECT_TRUE(a3);
}

TEST(Design, InfeasibleBoundsEndWithTheBindingConstraints) {
  DesignProblem p = ReducedDesignProblem();
  // H below lambda_min(M_e) ~ 0.13 kg everywhere: Assumption 3 cannot hold.
  p.bounds.H_kg = {0.01, 0.05};
  p.start->H_kg = 0.05;
  const DesignResult r = Design(p, nullptr);
  EXPECT_FALSE(r.variable.feasible);
  EXPECT_FALSE(r.variable.accepted);
  ASSERT_FALSE(r.variable.binding.empty());
  bool a3 = false, bound = false;
  for (const std::string& b : r.variable.binding) {
    a3 = a3 || b.rfind("A3.lower", 0) == 0;
    bound = bound || b.find("bounds.H_kg upper") != std::string::npos;
  }
  EXPECT_TRUE(a3);
  EXPECT_TRUE(bound);
}

TEST(Acceptance, RejectsAScheduleThatBreaksC4OnlyBetweenTheSamplesOfACoarseGrid) {
  const DesignProblem p = ReducedDesignProblem();
  const TrajectoryProfile profile = Profile(p);
  ThreadPool pool(1);
  const TrackingObjective validation(p, 0.0, &pool);
  // D = D0 + Dc8 cos(8 w t): C4 = alpha K0 + 4 w alpha Dc8 sin(8 w t) (SPEC 8)
  // dips below 0 only where sin(8 w t) < -K0 / (4 w Dc8) = -0.995, eight
  // windows of 0.004 s around t = 3/32 + m/8 s, while every sample of a
  // 16-point grid (t = j/16 s, sin = 0) sees C4 = alpha K0 > 0.
  const double w = p.omega_rad_per_s(), K0 = 800.0, alpha = 5.0;
  const double Dc8 = K0 / (4.0 * w * 0.995);
  ImpedanceSchedule s = ConstantSchedule(0.2 * Matrix3d::Identity(), 40 * Matrix3d::Identity(),
                                         K0 * Matrix3d::Identity(), alpha, w);
  s.D.cos_coeff.assign(8, Matrix3d::Zero());
  s.D.sin_coeff.assign(8, Matrix3d::Zero());
  s.D.cos_coeff[7] = Dc8 * Matrix3d::Identity();
  const double period = 2.0 * M_PI / w;
  for (int j = 0; j < 16; ++j) {
    ScheduleState<double> state;
    EvaluateScheduleState(s, period * j / 16.0, &state);
    EXPECT_GT(ConditionMargin(ConditionId::kC4, state, s.alpha, p.eps), 0.0) << j;
  }
  const Assessment a = Assess(p, s, profile, validation, "narrow C4 dips");
  EXPECT_FALSE(a.certified);
  EXPECT_FALSE(a.accepted());
  bool c4 = false;
  for (const ConditionResult& r : a.results) {
    if (r.id != ConditionId::kC4) continue;
    c4 = true;
    EXPECT_EQ(r.verdict, Verdict::kViolated);
    ASSERT_TRUE(r.has_witness);
    // The witness lies in one of the dips (within 0.003 s of a centre).
    const double phase = std::fmod(r.witness_time_s - 3.0 / 32.0 + 1.0, 1.0 / 8.0);
    EXPECT_LT(std::min(phase, 1.0 / 8.0 - phase), 0.003) << r.witness_time_s;
    double violated = 0.0;
    for (const TimeInterval& i : r.violated_intervals) violated += i.end_s - i.begin_s;
    EXPECT_LT(violated, 0.05 * period);  // a few per cent of the period, not a third
  }
  EXPECT_TRUE(c4);
}

TEST(ExtraMargins, EveryConstrainedConditionHasItsOwnEntry) {
  std::vector<int> seen;
  for (int i = 0; i < static_cast<int>(ConditionId::kT1); ++i) {
    const int k = ExtraMarginIndex(static_cast<ConditionId>(i));
    EXPECT_GE(k, 0);
    EXPECT_LT(k, static_cast<int>(ExtraMargins{}.size()));
    EXPECT_EQ(std::count(seen.begin(), seen.end(), k), 0) << i;
    seen.push_back(k);
  }
  EXPECT_DEATH(ExtraMarginIndex(ConditionId::kT1), "Theorem 1");
}

// ---------------------------------------------------------------------------
// The constructors' written preconditions are enforced (check.h's throwing
// tier: a caller can pass these values), each message naming what is wrong.

template <typename F>
void ExpectInvalidArgument(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one naming '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Preconditions, ScheduleFamilyRejectsInvalidOptionsBoundsOrFrequency) {
  const DesignBounds good;
  EXPECT_NO_THROW(ScheduleFamily({8, MatrixStructure::kFull}, good, 2 * M_PI));
  ExpectInvalidArgument(
      [&] {
        ScheduleFamily({9, MatrixStructure::kDiagonal}, good, 2 * M_PI);
      },
      "family.harmonics = 9");
  ExpectInvalidArgument(
      [&] {
        ScheduleFamily({-1, MatrixStructure::kDiagonal}, good, 2 * M_PI);
      },
      "family.harmonics = -1");
  DesignBounds b = good;
  b.K_N_per_m = {100.0, 10.0};
  ExpectInvalidArgument(
      [&] {
        ScheduleFamily({1, MatrixStructure::kDiagonal}, b, 2 * M_PI);
      },
      "bounds.K_N_per_m");
  b = good;
  b.H_kg.lower = 0.0;
  ExpectInvalidArgument(
      [&] {
        ScheduleFamily({1, MatrixStructure::kDiagonal}, b, 2 * M_PI);
      },
      "bounds.H_kg");
  b = good;
  b.max_relative_harmonic = 1.0;
  ExpectInvalidArgument(
      [&] {
        ScheduleFamily({1, MatrixStructure::kDiagonal}, b, 2 * M_PI);
      },
      "bounds.max_relative_harmonic");
  for (double omega : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    ExpectInvalidArgument(
        [&] {
          ScheduleFamily({1, MatrixStructure::kDiagonal}, good, omega);
        },
        "omega_rad_per_s");
  }
}

TEST(Preconditions, DesignConstraintsRejectAnInvalidProblemOrAProfileOfAnotherGait) {
  const DesignProblem p = ReducedDesignProblem();
  const TrajectoryProfile profile = Profile(p);
  const ScheduleFamily f(p.family, p.bounds, p.omega_rad_per_s());
  EXPECT_NO_THROW(DesignConstraints(p, f, profile, 16, ExtraMargins{}));
  DesignProblem bad = p;
  bad.eps = -1.0;
  ExpectInvalidArgument([&] { DesignConstraints(bad, f, profile, 16, ExtraMargins{}); }, "eps");
  bad = p;
  bad.scenarios.clear();
  ExpectInvalidArgument([&] { DesignConstraints(bad, f, profile, 16, ExtraMargins{}); },
                        "scenarios");
  // A profile of a gait twice as long: its samples are not the problem's times.
  DesignProblem longer = p;
  longer.gait.period_s *= 2.0;
  const TrajectoryProfile other = Profile(longer);
  ExpectInvalidArgument([&] { DesignConstraints(p, f, other, 16, ExtraMargins{}); },
                        "is not one of the problem's gait");
  // A profile that lost its samples.
  TrajectoryProfile empty = profile;
  empty.me_min_kg.clear();
  empty.me_max_kg.clear();
  empty.me_rate.clear();
  ExpectInvalidArgument([&] { DesignConstraints(p, f, empty, 16, ExtraMargins{}); },
                        "is not one of the problem's gait");
  // A family of another frequency.
  const ScheduleFamily g(p.family, p.bounds, 2.0 * p.omega_rad_per_s());
  ExpectInvalidArgument([&] { DesignConstraints(p, g, profile, 16, ExtraMargins{}); },
                        "the family's omega");
  ExpectInvalidArgument([&] { DesignConstraints(p, f, profile, 0, ExtraMargins{}); },
                        "samples = 0");
  ExpectInvalidArgument([&] { DesignConstraints(p, f, profile, 16, ExtraMargins{}, 0); },
                        "groups = 0");
}

TEST(Preconditions, TrackingObjectiveRejectsAnInvalidProblemStepOrPool) {
  const DesignProblem p = ReducedDesignProblem();
  ThreadPool pool(1);
  EXPECT_NO_THROW(TrackingObjective(p, 1e-3, &pool));
  DesignProblem bad = p;
  bad.scenarios[0].weight = -1.0;
  ExpectInvalidArgument([&] { TrackingObjective(bad, 1e-3, &pool); }, "scenarios[0].weight");
  for (double dt : {-1e-3, std::nan(""), HUGE_VAL}) {
    ExpectInvalidArgument([&] { TrackingObjective(p, dt, &pool); }, "dt_s");
  }
  ExpectInvalidArgument([&] { TrackingObjective(p, 1e-3, nullptr); }, "no thread pool");
}

// ---------------------------------------------------------------------------
// The objective's terms and the switched baseline (SPEC 10).

TEST(TrackingObjective, CountsTheNormalAxisOnlyInSwingAndNeverIntoTheGround) {
  DesignProblem p = ReducedDesignProblem();
  p.scenarios[0].scenario.integration.duration_s = 0.6;  // swing, early touch-down, stance
  ThreadPool pool(1);
  const TrackingObjective obj(p, 1e-3, &pool);
  const ImpedanceSchedule s =
      ConstantSchedule(0.2 * Matrix3d::Identity(), 24 * Matrix3d::Identity(),
                       3000 * Matrix3d::Identity(), 5, p.omega_rad_per_s());
  std::vector<Trace> traces;
  const Evaluation e = obj.Evaluate(s, &traces);
  ASSERT_TRUE(e.ok);
  const double z_g = p.scenarios[0].scenario.environment.ground[0].height_m;
  double swing = 0.0, stance = 0.0, all = 0.0;
  int n_swing = 0, n_stance = 0, touching_in_swing = 0;
  for (const TraceSample& t : traces[0]) {
    const Vector3d err = t.foot_m - t.desired_foot_m;
    const double tangential = err.head<2>().squaredNorm();
    all += err.squaredNorm();
    if (t.swing) {
      // Below the ground the desired path cannot be followed: only the
      // foot's height above the ground counts there.
      const double normal =
          t.desired_foot_m.z() < z_g ? std::max(0.0, t.foot_m.z() - z_g) : err.z();
      swing += tangential + normal * normal;
      ++n_swing;
      touching_in_swing += t.force_N.norm() > 0.0;
    } else {
      stance += tangential;
      ++n_stance;
    }
  }
  ASSERT_GT(n_swing, 0);
  ASSERT_GT(n_stance, 0);
  EXPECT_GT(touching_in_swing, 0);  // the ground 3 mm above: an early touch-down
  const ScenarioRun& r = e.runs[0];
  EXPECT_NEAR(r.swing_rms_error_m, std::sqrt(swing / n_swing), 1e-12);
  EXPECT_NEAR(r.stance_tangential_rms_error_m, std::sqrt(stance / n_stance), 1e-12);
  EXPECT_NEAR(e.objective_m2, (swing + stance) / (n_swing + n_stance), 1e-15);
  // The uncounted normal-axis error is most of the error on this ground.
  EXPECT_LT(e.objective_m2, 0.5 * all / (n_swing + n_stance));
  EXPECT_GT(e.peak_contact_force_N, 1.0);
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
