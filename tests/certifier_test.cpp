// Soundness tests of the certifier (docs/theory.md section 9): violations narrower than the
// first grid are never certified, a holding condition with a tiny margin is
// never called violated, the derivative bounds hold against dense sampling,
// verdicts agree with dense brute-force sampling on random schedules, and
// the paper's Table 1 gets the verdicts derived by hand.

#include "vic/certifier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "certifier_test_support.h"
#include "random_schedule.h"
#include "vic/gait.h"
#include "vic/leg_model.h"
#include "vic/limits.h"
#include "vic/numerics.h"
#include "vic/schedule.h"
#include "vic/stability_conditions.h"
#include "vic/verify.h"

namespace vic {
namespace {

using vic::testing::BaseSchedule;
using vic::testing::DipSchedule;
using vic::testing::ReferenceMargin;

// The Fejer kernel F_N(theta) = 1 + 2 sum_k (1 - k/(N+1)) cos(k theta): >= 0,
// peak N + 1 at theta = 0, width ~ 2 pi/(N + 1). As a series in t with its
// peak at t_peak: the coefficients of cos(k w t) and sin(k w t).
void FejerCoefficients(int N, double omega, double t_peak, std::vector<double>* c,
                       std::vector<double>* s) {
  c->clear();
  s->clear();
  for (int k = 1; k <= N; ++k) {
    const double a = 2.0 * (1.0 - static_cast<double>(k) / (N + 1));
    // cos(k w (t - t_peak)) = cos(k w t) cos(k w t_peak) + sin(k w t) sin(k w t_peak)
    c->push_back(a * std::cos(k * omega * t_peak));
    s->push_back(a * std::sin(k * omega * t_peak));
  }
}

// K(t) = k0 (I) - depth_scale F_N(w (t - t_peak)) on entry (e, e), optionally
// rotated by an orthogonal Q into a full matrix: A1.K then fails only where
// the kernel peaks, on a window far narrower than the first grid.
ImpedanceSchedule NeedleSchedule(int N, double t_peak, double overshoot, int e, bool rotate) {
  const double omega = 2.0 * M_PI;  // period 1 s
  ImpedanceSchedule s = BaseSchedule(omega);
  const double k0 = 400.0;
  const double a = k0 * (1.0 + overshoot) / (N + 1);  // min of K_ee = -k0 overshoot
  std::vector<double> c, sn;
  FejerCoefficients(N, omega, t_peak, &c, &sn);
  Matrix3d Q = Matrix3d::Identity();
  if (rotate) {
    Q = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  }
  Matrix3d E = Matrix3d::Zero();
  E(e, e) = 1.0;
  const Matrix3d QEQ = Q * E * Q.transpose();
  s.K.constant = k0 * Matrix3d::Identity() - a * QEQ;  // the kernel's constant term 1
  for (int k = 0; k < N; ++k) {
    s.K.cos_coeff.push_back(-a * c[k] * QEQ);
    s.K.sin_coeff.push_back(-a * sn[k] * QEQ);
  }
  s.H.cos_coeff.assign(N, Matrix3d::Zero());
  s.H.sin_coeff.assign(N, Matrix3d::Zero());
  s.D.cos_coeff.assign(N, Matrix3d::Zero());
  s.D.sin_coeff.assign(N, Matrix3d::Zero());
  return s;
}

TEST(Certifier, NeverCertifiesNeedleViolation) {
  // N = 300 harmonics on a 1 s period: the window where K's entry is
  // negative is under 1 ms wide, against a first grid of 1/64 s = 15.6 ms.
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> cell(0, 63);
  std::uniform_real_distribution<double> offset(0.1, 0.9);
  CertifierOptions o;
  for (int trial = 0; trial < 12; ++trial) {
    // Anywhere at least a tenth of a grid step from the grid points.
    const double t_peak = (cell(rng) + offset(rng)) / o.initial_intervals;
    const bool rotate = trial % 2 == 1;
    const double overshoot = trial < 6 ? 0.05 : 1e-3;
    const ImpedanceSchedule s = NeedleSchedule(300, t_peak, overshoot, trial % 3, rotate);
    // The violated window really is narrower than the grid: the margin at
    // t_peak +/- one grid step/2 is positive.
    const double h0 = s.period_s() / o.initial_intervals;
    ASSERT_LT(ReferenceMargin(s, ConditionId::kA1K, t_peak, 0.0), 0.0);
    ASSERT_GT(ReferenceMargin(s, ConditionId::kA1K, t_peak + 0.5 * h0, 0.0), 0.0);
    ASSERT_GT(ReferenceMargin(s, ConditionId::kA1K, t_peak - 0.5 * h0, 0.0), 0.0);
    for (int i = 0; i <= o.initial_intervals; ++i) {  // the first grid sees nothing
      ASSERT_GT(ReferenceMargin(s, ConditionId::kA1K, i * h0, 0.0), 0.0) << "trial " << trial;
    }

    const ConditionResult r = CertifyCondition(s, ConditionId::kA1K, o);
    EXPECT_NE(r.verdict, Verdict::kCertified) << "trial " << trial << " t_peak " << t_peak;
    EXPECT_EQ(r.verdict, Verdict::kViolated) << "trial " << trial;
    ASSERT_TRUE(r.has_witness);
    // The witness is a real violation (checked by the independent solver),
    // and lies in the needle's window.
    EXPECT_LT(ReferenceMargin(s, ConditionId::kA1K, r.witness_time_s, 0.0), 0.0);
    const double dist = std::remainder(r.witness_time_s - t_peak, s.period_s());
    EXPECT_LT(std::abs(dist), 0.5 * h0);
    ASSERT_EQ(r.violated_intervals.size(), 1u) << "trial " << trial;
    EXPECT_LE(r.violated_intervals[0].begin_s, r.witness_time_s);
    EXPECT_GE(r.violated_intervals[0].end_s, r.witness_time_s);
  }
}

TEST(Certifier, NeverCertifiesNeedleInADerivativeTerm) {
  // C3 = D - alpha H - Hdot/2 fails where Hdot spikes: a fast rise of H
  // narrower than the grid (its own series, 200 harmonics of H).
  const double omega = 2.0 * M_PI;
  ImpedanceSchedule s = BaseSchedule(omega);
  const int N = 200;
  std::vector<double> c, sn;
  FejerCoefficients(N, omega, 0.4321, &c, &sn);
  // H = 0.3 + b G(t) with G' = F_N - 1 (the kernel without its mean), so
  // Hdot = b (F_N - 1): C3's entry = 20 - 0.6 - b (F_N - 1)/2 < 0 near the peak.
  const double b = 2.0 * (20.0 - 0.6) * 1.02 / N;
  s.H.cos_coeff.resize(N);
  s.H.sin_coeff.resize(N);
  for (int k = 0; k < N; ++k) {
    // integral of (c cos(k w t) + s sin(k w t)) = (c sin - s cos)/(k w)
    const double kw = (k + 1) * omega;
    s.H.cos_coeff[k] = (-b * sn[k] / kw) * Matrix3d::Identity();
    s.H.sin_coeff[k] = (b * c[k] / kw) * Matrix3d::Identity();
  }
  s.D.cos_coeff.assign(N, Matrix3d::Zero());
  s.D.sin_coeff.assign(N, Matrix3d::Zero());
  s.K.cos_coeff.assign(N, Matrix3d::Zero());
  s.K.sin_coeff.assign(N, Matrix3d::Zero());
  ASSERT_LT(ReferenceMargin(s, ConditionId::kC3, 0.4321, 0.0), 0.0);
  for (int i = 0; i <= 64; ++i) {  // the first grid (64 intervals) sees nothing
    ASSERT_GT(ReferenceMargin(s, ConditionId::kC3, i / 64.0, 0.0), 0.0);
  }
  const ConditionResult r = CertifyCondition(s, ConditionId::kC3, CertifierOptions{});
  EXPECT_EQ(r.verdict, Verdict::kViolated);
  ASSERT_TRUE(r.has_witness);
  EXPECT_LT(ReferenceMargin(s, ConditionId::kC3, r.witness_time_s, 0.0), 0.0);
}

TEST(Certifier, TinyMarginIsNeverCalledViolated) {
  const double A = 100.0;
  const double t_min = 0.3 / 64.0 * 7.31;  // between grid points
  for (bool rotate : {false, true}) {
    for (double rel : {1e-4, 1e-6, 1e-9, 1e-12, 1e-15}) {
      const ImpedanceSchedule s = DipSchedule(rel * A, A, t_min, rotate);
      const ConditionResult r = CertifyCondition(s, ConditionId::kA1K, CertifierOptions{});
      EXPECT_NE(r.verdict, Verdict::kViolated) << "margin " << rel * A << " rotate " << rotate;
      EXPECT_FALSE(r.has_witness);
      // Margins well above round-off (64 (N+2) eps ||K|| ~ 1e-11 here) are proven.
      if (rel >= 1e-9) {
        EXPECT_EQ(r.verdict, Verdict::kCertified) << "margin " << rel * A << " rotate " << rotate;
        EXPECT_GE(r.margin_lower_bound, -r.roundoff);
        EXPECT_LE(r.margin_lower_bound, rel * A);
      }
    }
  }
}

TEST(Certifier, TinyViolationIsNeverCertified) {
  const double A = 100.0;
  const double t_min = 0.3 / 64.0 * 7.31;
  for (bool rotate : {false, true}) {
    for (double rel : {1e-4, 1e-6, 1e-9}) {
      const ImpedanceSchedule s = DipSchedule(-rel * A, A, t_min, rotate);
      const ConditionResult r = CertifyCondition(s, ConditionId::kA1K, CertifierOptions{});
      EXPECT_NE(r.verdict, Verdict::kCertified) << "margin " << -rel * A;
      EXPECT_EQ(r.verdict, Verdict::kViolated) << "margin " << -rel * A;
      // The worst sample is an upper bound on the true minimum -rel A.
      EXPECT_LT(r.worst_margin, 0.0);
      EXPECT_GE(r.worst_margin, -rel * A - r.roundoff);
    }
  }
}

TEST(Certifier, ExactlyZeroMarginIsInconclusive) {
  // C3 = D - alpha H = 0 exactly (D = 0.6, alpha H = 2 x 0.3): neither a
  // proof of > 0 nor a witness beyond round-off; the budget ends it.
  ImpedanceSchedule s = BaseSchedule(2.0 * M_PI);
  s.D.constant = 0.6 * Matrix3d::Identity();
  CertifierOptions o;
  o.max_evaluations = 5000;
  const ConditionResult r = CertifyCondition(s, ConditionId::kC3, o);
  EXPECT_EQ(r.verdict, Verdict::kInconclusive);
  EXPECT_FALSE(r.unresolved_intervals.empty());
  EXPECT_LE(r.samples, o.max_evaluations);
}

TEST(Certifier, DerivativeBoundsHoldAgainstDenseSampling) {
  // docs/theory.md section 7's bound sup ||A^(n)||_2 <= sum_k (k w)^n (||Ac_k|| + ||As_k||) for
  // H, D, K and n = 0..3, and each condition's own-series bound on ||Sdot||,
  // against 20000 samples per period. Both are upper bounds: no tolerance
  // beyond round-off (1e-12 relative).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr int kDense = 20000;
  for (int trial = 0; trial < 6; ++trial) {
    ImpedanceSchedule s = BaseSchedule(M_PI * (1.0 + 0.3 * trial));
    const bool diagonal = trial % 2 == 0;
    auto coeff = [&](double scale) {
      Matrix3d A = Matrix3d::Zero();
      for (int i = 0; i < 3; ++i) {
        for (int j = i; j < 3; ++j) {
          if (diagonal && i != j) continue;
          A(i, j) = A(j, i) = scale * u(rng);
        }
      }
      return A;
    };
    const int N = 1 + trial;
    for (int k = 0; k < N; ++k) {
      s.H.cos_coeff.push_back(coeff(0.05));
      s.H.sin_coeff.push_back(coeff(0.05));
      s.D.cos_coeff.push_back(coeff(5.0));
      s.D.sin_coeff.push_back(coeff(5.0));
      s.K.cos_coeff.push_back(coeff(100.0));
      s.K.sin_coeff.push_back(coeff(100.0));
    }
    const double P = s.period_s();
    for (const FourierMatrixSeries<double>* a : {&s.H, &s.D, &s.K}) {
      for (int n = 0; n <= 3; ++n) {
        double dense = 0.0;
        for (int i = 0; i < kDense; ++i) {
          const Matrix3d A = a->Evaluate(s.omega_rad_per_s, P * i / kDense, n);
          const Eigen::SelfAdjointEigenSolver<Matrix3d> e(A, Eigen::EigenvaluesOnly);
          dense = std::max(dense, e.eigenvalues().cwiseAbs().maxCoeff());
        }
        EXPECT_GE(a->DerivativeBound(s.omega_rad_per_s, n) * (1.0 + 1e-12), dense)
            << "trial " << trial << " n " << n;
      }
    }
    for (ConditionId id : ScheduleConditions(ConditionSet::kBoth)) {
      const PreparedCondition c(s, id);
      const FourierMatrixSeries<double> series = ConditionSeries(s, id);
      const FourierMatrixSeries<double> rate = DerivativeSeries(series, s.omega_rad_per_s, 1);
      double dense_rate = 0.0, dense_norm = 0.0, dense_slope = 0.0;
      double prev = c.Margin(0.0, 0.0);
      for (int i = 0; i < kDense; ++i) {
        const double t = P * i / kDense;
        dense_rate =
            std::max(dense_rate, SymmetricSpectralNorm(rate.Evaluate(s.omega_rad_per_s, t)));
        dense_norm =
            std::max(dense_norm, SymmetricSpectralNorm(series.Evaluate(s.omega_rad_per_s, t)));
        const double m = c.Margin(t + P / kDense, 0.0);
        dense_slope = std::max(dense_slope, std::abs(m - prev) / (P / kDense));
        prev = m;
      }
      const double slack = 1.0 + 1e-12;
      EXPECT_GE(c.derivative_bound() * slack, dense_rate) << ConditionName(id);
      EXPECT_GE(c.derivative_bound() * slack, dense_slope) << ConditionName(id);  // Weyl
      EXPECT_GE(c.norm_bound() * slack, dense_norm) << ConditionName(id);
      // Never looser than docs/theory.md section 7 applied to S, nor than the term-by-term bound.
      EXPECT_LE(c.derivative_bound(), series.DerivativeBound(s.omega_rad_per_s, 1) * slack);
      EXPECT_LE(c.derivative_bound(), c.termwise_derivative_bound() * slack) << ConditionName(id);
    }
  }
}

TEST(Certifier, OwnSeriesBoundIsTighterOnThePaperSchedule) {
  // C4p of Table 1: 0.005 w cos - 1e-4 w^2 sin per entry (w = pi/2), so
  // ||Sdot|| <= w sqrt((0.005 w)^2 + (1e-4 w^2)^2) exactly; term by term
  // 1.5 (0.01 w^2) + 0.01 w^2 + 1e-4 w^3 (docs/theory.md section 7 on K, D, H).
  const double w = M_PI / 2.0;
  const PreparedCondition c(PaperSchedule(), ConditionId::kC4p);
  EXPECT_NEAR(c.derivative_bound(), w * std::hypot(0.005 * w, 1e-4 * w * w), 1e-15);
  EXPECT_NEAR(c.termwise_derivative_bound(), 0.025 * w * w + 1e-4 * w * w * w, 1e-15);
  EXPECT_GT(c.termwise_derivative_bound() / c.derivative_bound(), 4.9);
}

// Brute force: the margin on a dense grid, its minimum, and its negative runs.
struct BruteForce {
  double min_margin = 1e300;
  std::vector<TimeInterval> negative;
};

BruteForce DenseSample(const ImpedanceSchedule& s, ConditionId id, double eps, int n) {
  BruteForce b;
  const double P = s.period_s();
  bool in = false;
  for (int i = 0; i <= n; ++i) {
    const double t = P * i / n;
    const double m = ReferenceMargin(s, id, t, eps);
    b.min_margin = std::min(b.min_margin, m);
    if (m < 0.0 && !in) b.negative.push_back({t, t});
    if (m < 0.0) b.negative.back().end_s = t;
    in = m < 0.0;
  }
  return b;
}

TEST(Certifier, AgreesWithDenseBruteForceSampling) {
  // Random full schedules with a few harmonics; eps set near each
  // condition's typical margin so that some conditions hold and some fail.
  // The verdict must match the brute force wherever the brute-force minimum
  // is clear of 0; the violated intervals must match the brute force's
  // negative runs to within the interval tolerance plus one dense step.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr int kDense = 20000;
  int certified = 0, violated = 0;
  for (int trial = 0; trial < 40; ++trial) {
    ImpedanceSchedule s = BaseSchedule(2.0 * M_PI / (0.5 + 0.05 * trial));
    const int N = 1 + trial % 5;
    s.H.constant += testing::RandomCoefficient(&rng, 0.05, 0.3);
    s.D.constant += testing::RandomCoefficient(&rng, 4.0, 0.3);
    s.K.constant += testing::RandomCoefficient(&rng, 80.0, 0.3);
    testing::AddRandomHarmonics(&rng, N, Vector3d(0.1, 8.0, 150.0), 0.3, 1, &s);
    s.alpha = 1.0 + 0.1 * trial;
    for (ConditionId id : {ConditionId::kA1K, ConditionId::kC2, ConditionId::kC3, ConditionId::kC4,
                           ConditionId::kC4p}) {
      // eps: the dense mean margin at eps = 0, so the minimum is usually below it.
      const BruteForce zero = DenseSample(s, id, 0.0, 200);
      const double scale = std::abs(zero.min_margin) + 1.0;
      CertifierOptions o;
      o.eps = std::max(0.0, zero.min_margin + 0.3 * scale * u(rng));
      const BruteForce b = DenseSample(s, id, o.eps, kDense);
      const ConditionResult r = CertifyCondition(s, id, o);
      // Clear of zero: the dense step times the slope bound.
      const double clear = r.derivative_bound * s.period_s() / kDense + 1e-9 * scale;
      const std::string what = std::string(ConditionName(id)) + " trial " + std::to_string(trial);
      if (b.min_margin < -clear) {
        EXPECT_EQ(r.verdict, Verdict::kViolated) << what;
        ++violated;
        ASSERT_TRUE(r.has_witness) << what;
        EXPECT_LT(ReferenceMargin(s, id, r.witness_time_s, o.eps), 0.0) << what;
        // Same runs, ends within tolerance + a dense step (+ the slack of
        // near-tangent crossings, where both methods see a sliver).
        const double tol = o.interval_tolerance_s + s.period_s() / kDense;
        size_t matched = 0;
        for (const TimeInterval& neg : b.negative) {
          if (neg.end_s - neg.begin_s < 2.0 * tol) continue;  // slivers may merge or vanish
          for (const TimeInterval& v : r.violated_intervals) {
            if (std::abs(v.begin_s - neg.begin_s) <= tol && std::abs(v.end_s - neg.end_s) <= tol) {
              ++matched;
              break;
            }
          }
        }
        size_t wide = 0;
        for (const TimeInterval& neg : b.negative) wide += neg.end_s - neg.begin_s >= 2.0 * tol;
        std::ostringstream runs;
        for (const TimeInterval& n : b.negative)
          runs << " dense [" << n.begin_s << ", " << n.end_s << "]";
        for (const TimeInterval& v : r.violated_intervals)
          runs << " found [" << v.begin_s << ", " << v.end_s << "]";
        EXPECT_EQ(matched, wide) << what << runs.str();
      } else if (b.min_margin > clear) {
        EXPECT_EQ(r.verdict, Verdict::kCertified) << what << " min " << b.min_margin;
        ++certified;
        EXPECT_LE(r.margin_lower_bound, b.min_margin) << what;  // a true lower bound
      }
      // Whatever the case, never certified when a dense sample fails, never
      // violated without a real witness.
      if (b.min_margin < 0.0) {
        EXPECT_NE(r.verdict, Verdict::kCertified) << what;
      }
      if (r.verdict == Verdict::kViolated) {
        EXPECT_LT(ReferenceMargin(s, id, r.witness_time_s, o.eps), 0.0) << what;
      }
    }
  }
  // The sample exercised both outcomes.
  EXPECT_GT(certified, 20);
  EXPECT_GT(violated, 20);
}

TEST(Certifier, PaperTable1Verdicts) {
  const ImpedanceSchedule s = PaperSchedule();
  const CertifierOptions o;
  for (ConditionId id : ScheduleConditions(ConditionSet::kRederived)) {
    const ConditionResult r = CertifyCondition(s, id, o);
    EXPECT_EQ(r.verdict, Verdict::kCertified) << ConditionName(id);
    EXPECT_TRUE(r.covers_period);
    EXPECT_DOUBLE_EQ(r.horizon_s, 4.0);
  }
  // C4p = 0.005 w cos(w t) - 1e-4 w^2 sin(w t) = R cos(w t + phi), phi =
  // atan2(1e-4 w, 0.005): negative for w t + phi in (pi/2, 3 pi/2).
  const double w = M_PI / 2.0, phi = std::atan2(1e-4 * w, 0.005);
  const double begin = (M_PI / 2.0 - phi) / w, end = (3.0 * M_PI / 2.0 - phi) / w;
  const ConditionResult c4p = CertifyCondition(s, ConditionId::kC4p, o);
  EXPECT_EQ(c4p.verdict, Verdict::kViolated);
  ASSERT_EQ(c4p.violated_intervals.size(), 1u);
  EXPECT_NEAR(c4p.violated_intervals[0].begin_s, begin, o.interval_tolerance_s);
  EXPECT_NEAR(c4p.violated_intervals[0].end_s, end, o.interval_tolerance_s);
  EXPECT_GT(c4p.witness_time_s, begin);
  EXPECT_LT(c4p.witness_time_s, begin + 4.0 / o.initial_intervals);  // the first grid point inside
  const double R = std::hypot(0.005 * w, 1e-4 * w * w);
  EXPECT_NEAR(c4p.worst_margin, -R, 1e-3 * R);  // grid resolution of the minimum

  // Along the paper's gait: H (~3e-4 kg) is far below lambda_min(M_e) ~ 0.13 kg.
  TrajectoryProfile p;
  ASSERT_TRUE(ComputeTrajectoryProfile(PaperLeg(), CycloidGait(GaitParameters{}),
                                       o.trajectory_step_s, &p, nullptr));
  CertifierOptions fast = o;
  fast.certify_trajectory = false;  // the sampled fast mode
  const ConditionResult lower = CheckAssumption3(s, p, false, fast);
  const ConditionResult upper = CheckAssumption3(s, p, true, fast);
  EXPECT_EQ(lower.verdict, Verdict::kSampledViolated);
  EXPECT_EQ(lower.method, CheckMethod::kSampled);
  EXPECT_DOUBLE_EQ(lower.horizon_s, 4.0);  // common period of 4 s and 1 s
  EXPECT_EQ(lower.samples, 4001);
  ASSERT_EQ(lower.violated_intervals.size(), 1u);  // every sample fails
  EXPECT_EQ(lower.violated_intervals[0].begin_s, 0.0);
  EXPECT_DOUBLE_EQ(lower.violated_intervals[0].end_s, 4.0);
  EXPECT_EQ(upper.verdict, Verdict::kSampledOk);
  const ConditionResult t1 = CheckTheorem1(0.01 * Matrix3d::Identity(), p, fast);
  EXPECT_EQ(t1.verdict, Verdict::kSampledOk);
  EXPECT_EQ(t1.samples, 1001);
  EXPECT_EQ(OverallVerdict({lower, upper, t1}), Verdict::kViolated);

  // The plotted margin curves: the certified bound and the sampled worst
  // margins bound them from below, and C4p's curve crosses zero.
  std::vector<double> t, m;
  const ConditionResult c2 = CertifyCondition(s, ConditionId::kC2, o);
  MarginCurve(s, nullptr, Matrix3d::Identity(), c2, 1000, &t, &m);
  ASSERT_EQ(t.size(), 1001u);
  EXPECT_DOUBLE_EQ(t.back(), 4.0);
  EXPECT_GE(*std::min_element(m.begin(), m.end()), c2.margin_lower_bound);
  MarginCurve(s, nullptr, Matrix3d::Identity(), c4p, 1000, &t, &m);
  EXPECT_LT(*std::min_element(m.begin(), m.end()), 0.0);
  EXPECT_GT(*std::max_element(m.begin(), m.end()), 0.0);
  MarginCurve(s, &p, Matrix3d::Identity(), lower, 1000, &t, &m);
  EXPECT_LE(t.size(), 1001u);
  EXPECT_GE(*std::min_element(m.begin(), m.end()), lower.lowest_sample_margin);
  // A sampled check has no worst margin: only its lowest sample.
  EXPECT_TRUE(std::isnan(lower.worst_margin));
  EXPECT_EQ(lower.margin_lower_bound, -INFINITY);
  EXPECT_LT(*std::max_element(m.begin(), m.end()), 0.0);
}

TEST(Certifier, C4pFailsForEveryPeriodicSchedule) {
  // docs/theory.md section 8: C4p's mean over a period is zero, so lambda_min(C4p) <= 0
  // somewhere; with eps > 0 it is violated for any non-constant schedule.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  CertifierOptions o;
  o.eps = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    ImpedanceSchedule s = BaseSchedule(2.0 * M_PI);
    s.H.cos_coeff = {0.01 * u(rng) * Matrix3d::Identity()};
    s.H.sin_coeff = {0.01 * u(rng) * Matrix3d::Identity()};
    s.D.cos_coeff = {u(rng) * Matrix3d::Identity()};
    s.D.sin_coeff = {u(rng) * Matrix3d::Identity()};
    s.K.cos_coeff = {10.0 * u(rng) * Matrix3d::Identity()};
    s.K.sin_coeff = {10.0 * u(rng) * Matrix3d::Identity()};
    EXPECT_EQ(CertifyCondition(s, ConditionId::kC4p, o).verdict, Verdict::kViolated);
  }
}

TEST(Certifier, ShortHorizonDoesNotCoverThePeriod) {
  CertifierOptions o;
  o.horizon_s = 1.0;  // the paper's period is 4 s
  const ConditionResult r = CertifyCondition(PaperSchedule(), ConditionId::kC2, o);
  EXPECT_EQ(r.verdict, Verdict::kCertified);
  EXPECT_FALSE(r.covers_period);
  EXPECT_DOUBLE_EQ(r.horizon_s, 1.0);
}

TEST(Certifier, OptionsValidityNamesTheField) {
  const std::pair<void (*)(CertifierOptions*), const char*> cases[] = {
      {[](CertifierOptions* o) { o->eps = -1.0; }, "eps"},
      {[](CertifierOptions* o) { o->horizon_s = NAN; }, "horizon_s"},
      {[](CertifierOptions* o) { o->initial_intervals = 0; }, "initial_intervals"},
      {[](CertifierOptions* o) { o->max_depth = kMaxDepthLimit + 1; }, "max_depth"},
      {[](CertifierOptions* o) { o->max_evaluations = 10; }, "max_evaluations"},
      {[](CertifierOptions* o) { o->interval_tolerance_s = 0.0; }, "interval_tolerance_s"},
      {[](CertifierOptions* o) { o->trajectory_step_s = -1.0; }, "trajectory_step_s"},
  };
  EXPECT_TRUE(CertifierOptions{}.IsValid(nullptr));
  for (const auto& c : cases) {
    CertifierOptions o;
    c.first(&o);
    std::string error;
    EXPECT_FALSE(o.IsValid(&error));
    EXPECT_NE(error.find(c.second), std::string::npos) << error;
  }
}

// The written preconditions are enforced: options beyond their limits (a
// max_depth of 200 overran the fixed split stack before), a condition that
// is not a schedule condition, and an invalid schedule all throw, naming the
// offending value.
TEST(Certifier, CertifyConditionEnforcesItsPreconditions) {
  CertifierOptions o;
  o.max_depth = 200;
  try {
    CertifyCondition(PaperSchedule(), ConditionId::kC2, o);
    ADD_FAILURE() << "max_depth = 200 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_depth = 200"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CertifyCondition(PaperSchedule(), ConditionId::kA3Lower, CertifierOptions{}),
               std::invalid_argument);
  EXPECT_THROW(PreparedCondition(PaperSchedule(), ConditionId::kT1), std::invalid_argument);
  ImpedanceSchedule bad = PaperSchedule();
  bad.omega_rad_per_s = NAN;
  EXPECT_THROW(CertifyCondition(bad, ConditionId::kC2, CertifierOptions{}), std::invalid_argument);
}

// K = 0 for all t with eps = 0: every margin is exactly 0, so no interval is
// ever decided and the depth-first split dives straight to the deepest
// allowed level: the split stack holds at max_depth = kMaxDepthLimit.
TEST(Certifier, DeepestAllowedSplitStaysWithinTheStack) {
  ImpedanceSchedule s = BaseSchedule(1.0);
  s.K.constant = Matrix3d::Zero();
  CertifierOptions o;
  o.initial_intervals = 1;
  o.max_depth = kMaxDepthLimit;
  o.max_evaluations = 10000;
  const ConditionResult r = CertifyCondition(s, ConditionId::kA1K, o);
  EXPECT_EQ(r.max_depth_reached, kMaxDepthLimit);
  EXPECT_EQ(r.verdict, Verdict::kInconclusive);
  EXPECT_FALSE(r.unresolved_intervals.empty());
}

TEST(Certifier, CommonPeriod) {
  EXPECT_DOUBLE_EQ(CommonPeriod(4.0, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(CommonPeriod(1.0, 4.0), 4.0);
  EXPECT_DOUBLE_EQ(CommonPeriod(1.5, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(CommonPeriod(2.0 * M_PI / (M_PI / 2.0), 1.0), 4.0);
  EXPECT_EQ(CommonPeriod(M_PI, 1.0), 0.0);
}

// A check that evaluated nothing never passes (issue 9): with a schedule
// period of 1e16 s (or 1e19, 1e300) or a horizon of 1e19 s, the sample
// count 1e19 wrapped to none and Assumption 3 and Theorem 1 reported
// "sampled-ok" with 0 samples. Now the sampled checks refuse a horizon
// beyond limits::kMaxSampledCheckSamples, and CheckVerifyWork says so
// before any work.
TEST(SampledChecks, NeverPassWithoutSamplesAndRefuseHorizonsBeyondTheLimit) {
  TrajectoryProfile p;
  ASSERT_TRUE(
      ComputeTrajectoryProfile(PaperLeg(), CycloidGait(GaitParameters{}), 1e-3, &p, nullptr));
  for (double period : {1e16, 1e19, 1e300}) {
    ImpedanceSchedule s = PaperSchedule();
    s.omega_rad_per_s = 2.0 * M_PI / period;
    for (bool upper : {false, true})
      for (bool all_t : {false, true}) {
        CertifierOptions options;
        options.certify_trajectory = all_t;
        try {
          const ConditionResult r = CheckAssumption3(s, p, upper, options);
          EXPECT_FALSE(r.verdict == Verdict::kSampledOk && r.samples == 0)
              << "period " << period << ": sampled-ok with 0 samples";
          ADD_FAILURE() << "period " << period << " s: " << VerdictName(r.verdict) << " with "
                        << r.samples << " samples instead of a refusal";
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("limit"), std::string::npos) << e.what();
        }
      }
    VerifyOptions v;
    std::string why;
    EXPECT_FALSE(CheckVerifyWork(s, GaitParameters{}, v, &why)) << period;
    EXPECT_NE(why.find("Assumption 3"), std::string::npos) << why;
    EXPECT_NE(why.find("limit"), std::string::npos) << why;
  }
  // A horizon that covers a common period is cut to it (PeriodicSpan): the
  // margins repeat. Periods 0.7001 s and 1 s have none within the search,
  // so there the whole horizon asked for is Assumption 3's to sample.
  CertifierOptions o;
  o.horizon_s = 1e19;
  ImpedanceSchedule odd = PaperSchedule();
  odd.omega_rad_per_s = 2.0 * M_PI / 0.7001;
  for (bool all_t : {false, true}) {
    o.certify_trajectory = all_t;
    EXPECT_EQ(CheckTheorem1(0.01 * Matrix3d::Identity(), p, o).horizon_s, 1.0);
    EXPECT_EQ(CheckAssumption3(PaperSchedule(), p, false, o).horizon_s, 4.0);
    EXPECT_THROW(CheckAssumption3(odd, p, false, o), std::invalid_argument);
  }
  VerifyOptions v;
  v.certifier = o;
  std::string why;
  EXPECT_TRUE(CheckVerifyWork(PaperSchedule(), GaitParameters{}, v, &why)) << why;
  EXPECT_FALSE(CheckVerifyWork(odd, GaitParameters{}, v, &why));
  EXPECT_NE(why.find("the horizon asked for"), std::string::npos) << why;
  // Within the limits: the paper's defaults pass the estimate and sample.
  EXPECT_TRUE(CheckVerifyWork(PaperSchedule(), GaitParameters{}, VerifyOptions{}, &why)) << why;
  EXPECT_EQ(SampledCheckSamples(4.0, 1e-3), 4001.0);
  // An empty profile is a broken precondition, not a pass.
  EXPECT_THROW(CheckTheorem1(Matrix3d::Identity(), TrajectoryProfile{}, CertifierOptions{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace vic
