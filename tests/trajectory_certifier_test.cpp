// Assumption 3 and Theorem 1 for all t over a tube (src/vic/
// trajectory_certifier.h, inertia_enclosure.h): the enclosures hold every
// pose of their piece and tube, and schedules built to fail only between
// the 1 ms samples, or only off the desired path within the tube, are not
// certified.
#include "vic/trajectory_certifier.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "vic/certifier.h"
#include "vic/inertia_enclosure.h"
#include "vic/leg_dynamics.h"
#include "vic/leg_model.h"

namespace vic {
namespace {

// M_e and Mdot_e at a foot position and velocity (the leg's own functions).
void PoseAt(const LegModel& leg, const Vector3d& q, const Vector3d& qd, Matrix3d* me,
            Matrix3d* rate) {
  Vector3d theta;
  ASSERT_TRUE(InverseKinematics(leg, q, &theta, nullptr));
  const Matrix3d Jinv = FootJacobian(leg, theta).inverse();
  *me = Jinv.transpose() * JointInertia(leg, theta) * Jinv;
  *rate = OperationalInertiaRate(leg, theta, Jinv * qd);
}

// The paper's leg through the general chain's implementation (Rodrigues
// frames, composite sums), and a chain off the paper's shape: a tilted
// knee axis, the foot off the calf's axis, rotor inertia on every joint.
std::vector<std::pair<std::string, LegModel>> EnclosureLegs() {
  LegModel general = PaperLeg();
  general.chain.paper = false;
  general.reference_posture_rad = Vector3d(0.0, -0.8, 1.6);  // the knee bent, as the paper's IK
  LegModel tilted = PaperLeg();
  tilted.joint[2].axis = Vector3d(0.05, 1.0, 0.02).normalized();
  tilted.foot_m += Vector3d(0.01, 0.005, 0.0);
  for (int i = 0; i < 3; ++i) tilted.joint[i].armature_kgm2 = 0.002 * (i + 1);
  tilted.reference_posture_rad = Vector3d(0.0, -0.8, 1.6);
  UpdateChainShape(&tilted);
  return {{"paper", PaperLeg()}, {"paper-on-general-path", general}, {"tilted-knee", tilted}};
}

double LambdaMax(const Matrix3d& A) {
  return Eigen::SelfAdjointEigenSolver<Matrix3d>(0.5 * (A + A.transpose())).eigenvalues()(2);
}

void ExpectEnclosuresHoldEveryPose(const std::vector<std::pair<std::string, LegModel>>& legs) {
  const CycloidGait gait{GaitParameters{}};
  const Tube tube{0.0005, 0.5};
  for (const auto& [name, leg] : legs) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (double t0 : {0.0, 0.061, 0.124, 0.249, 0.25, 0.5, 0.999}) {
      const double t1 = t0 + 1e-3;
      InertiaEnclosure e;
      std::string why;
      ASSERT_TRUE(EncloseInertia(leg, gait, t0, t1, tube, &e, &why))
          << name << " " << t0 << ": " << why;
      for (int k = 0; k < 200; ++k) {
        const double t = t0 + (t1 - t0) * 0.5 * (1.0 + u(rng));
        const GaitSample g = gait.Evaluate(t);
        Vector3d dq(u(rng), u(rng), u(rng)), dv(u(rng), u(rng), u(rng));
        dq *= tube.radius_m / std::max(1.0, dq.norm());
        dv *= tube.velocity_mps / std::max(1.0, dv.norm());
        Matrix3d me, rate;
        PoseAt(leg, g.position_H + dq, g.velocity_H + dv, &me, &rate);
        EXPECT_TRUE(((me - e.me_mid).cwiseAbs().array() <= e.me_rad.array()).all())
            << name << " " << t;
        EXPECT_TRUE(((rate - e.rate_mid).cwiseAbs().array() <= e.rate_rad.array()).all())
            << name << " " << t;
      }
      // Not vacuous: the enclosure is narrower than M_e itself.
      EXPECT_LT(e.me_rad.norm(), 0.5 * e.me_mid.norm()) << name;
    }
  }
}

TEST(InertiaEnclosure, HoldsEveryPoseOfItsPieceAndTube) {
  ExpectEnclosuresHoldEveryPose({EnclosureLegs()[0]});
}

// The same on general chains (the general path's templates on intervals).
TEST(InertiaEnclosure, HoldsEveryPoseOnGeneralChains) {
  const auto legs = EnclosureLegs();
  ASSERT_FALSE(legs[1].second.chain.paper);
  ASSERT_FALSE(legs[2].second.chain.paper);
  ExpectEnclosuresHoldEveryPose({legs[1], legs[2]});
}

TEST(InertiaEnclosure, GaitAccelerationBoundHoldsDensely) {
  for (StanceMode mode : {StanceMode::kReturn, StanceMode::kHold}) {
    GaitParameters p;
    p.stance = mode;
    const Vector3d A = GaitAccelerationBound(p);
    const CycloidGait gait(p);
    Vector3d peak = Vector3d::Zero();
    for (int i = 0; i < 100000; ++i) {
      peak = peak.cwiseMax(gait.Evaluate(i * 1e-5).acceleration_H.cwiseAbs());
    }
    EXPECT_TRUE((peak.array() <= A.array()).all());
    EXPECT_TRUE((peak.array() >= A.array() * (1.0 - 1e-6)).all());  // and tight
  }
}

// The largest lambda_min(M_e) along the desired path: on the 1 ms samples,
// and the true one (a 10 us grid refined by golden-section search).
struct PathPeak {
  double sampled = -INFINITY, dense = -INFINITY, t_s = 0.0;
};
template <typename F>
PathPeak Peak(const F& f) {
  PathPeak out;
  for (int j = 0; j < 1000; ++j) out.sampled = std::max(out.sampled, f(j * 1e-3));
  for (int j = 0; j < 100000; ++j) {
    const double v = f(j * 1e-5);
    if (v > out.dense) out = {out.sampled, v, j * 1e-5};
  }
  double a = std::max(0.0, out.t_s - 1e-5), b = std::min(1.0, out.t_s + 1e-5);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 80; ++i) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    (f(x1) >= f(x2) ? b : a) = (f(x1) >= f(x2) ? x2 : x1);
  }
  out.t_s = 0.5 * (a + b);
  out.dense = std::max(out.dense, f(out.t_s));
  return out;
}

TrajectoryProfile PaperProfile() {
  TrajectoryProfile p;
  EXPECT_TRUE(
      ComputeTrajectoryProfile(PaperLeg(), CycloidGait(GaitParameters{}), 1e-3, &p, nullptr));
  return p;
}

TEST(TrajectoryCertifier, Assumption3BrokenBetweenSamplesIsNotCertified) {
  // H(t) = 0.2 + 0.15 cos(w (t - 0.5 ms)) I with a 2 ms period: 0.2 kg at
  // every 1 ms sample (above lambda_min(M_e) <= 0.133 kg on the path), down
  // to 0.05 kg at t = 1.5, 3.5, ... ms (below it).
  const double w = 2.0 * M_PI / 0.002;
  ImpedanceSchedule s = ConstantSchedule(0.2 * Matrix3d::Identity(), 20.0 * Matrix3d::Identity(),
                                         400.0 * Matrix3d::Identity(), 2.0, w);
  s.H.cos_coeff = {0.15 * std::cos(w * 0.0005) * Matrix3d::Identity()};
  s.H.sin_coeff = {0.15 * std::sin(w * 0.0005) * Matrix3d::Identity()};
  for (FourierMatrixSeries<double>* a : {&s.D, &s.K}) {
    a->cos_coeff = {Matrix3d::Zero()};
    a->sin_coeff = {Matrix3d::Zero()};
  }
  const TrajectoryProfile p = PaperProfile();
  CertifierOptions o;
  o.horizon_s = 0.01;
  o.certify_trajectory = false;
  EXPECT_EQ(CheckAssumption3(s, p, false, o).verdict, Verdict::kSampledOk);
  o.certify_trajectory = true;
  const ConditionResult r = CheckAssumption3(s, p, false, o);
  EXPECT_EQ(r.method, CheckMethod::kIntervalTube);
  EXPECT_EQ(r.verdict, Verdict::kViolated);
  // The earliest witness lies in the first dip, between the 1 and 2 ms samples.
  EXPECT_GT(r.witness_time_s, 0.001);
  EXPECT_LT(r.witness_time_s, 0.002);
  EXPECT_LT(r.witness_margin, 0.0);
  EXPECT_LE(r.margin_lower_bound, r.worst_margin);
  EXPECT_LT(r.worst_margin, -0.07);
}

TEST(TrajectoryCertifier, Theorem1BrokenBetweenSamplesIsNotCertified) {
  // X = x I: T1's margin is 2x - x^2 lambda_max(Mdot_e); with x = 2 /
  // lambda* for lambda* between the sampled and the true peak of
  // lambda_max(Mdot_e), every sample passes and the motion does not.
  const CycloidGait gait{GaitParameters{}};
  const PathPeak peak = Peak([&](double t) {
    Matrix3d me, rate;
    const GaitSample g = gait.Evaluate(t);
    PoseAt(PaperLeg(), g.position_H, g.velocity_H, &me, &rate);
    return LambdaMax(rate);
  });
  ASSERT_GT(peak.dense - peak.sampled, 1e-9);
  const double x = 2.0 / (0.5 * (peak.sampled + peak.dense));
  const TrajectoryProfile p = PaperProfile();
  CertifierOptions o;
  o.tube_radius_m = 0.0;
  o.tube_velocity_mps = 0.0;
  o.certify_trajectory = false;
  EXPECT_EQ(CheckTheorem1(x * Matrix3d::Identity(), p, o).verdict, Verdict::kSampledOk);
  o.certify_trajectory = true;
  const ConditionResult r = CheckTheorem1(x * Matrix3d::Identity(), p, o);
  EXPECT_NE(r.verdict, Verdict::kCertified);
  // The default gain is certified, over the default tube.
  o.certify_trajectory = true;
  const ConditionResult ok = CheckTheorem1(0.01 * Matrix3d::Identity(), p, o);
  EXPECT_EQ(ok.verdict, Verdict::kCertified);
}

}  // namespace
}  // namespace vic

namespace vic {
namespace {

// lambda_min(M_e) at a foot position.
double LambdaMinAt(const LegModel& leg, const Vector3d& q) {
  Matrix3d me, rate;
  PoseAt(leg, q, Vector3d::Zero(), &me, &rate);
  return Eigen::SelfAdjointEigenSolver<Matrix3d>(0.5 * (me + me.transpose())).eigenvalues()(0);
}

TEST(TrajectoryCertifier, Assumption3BrokenOnlyOffThePathWithinTheTubeIsNotCertified) {
  // H = c I over [0, 10] ms with c above lambda_min(M_e) everywhere on the
  // desired path (a dense search) but below it at foot positions within
  // R = 20 mm of the path (random points of the ball at each 1 ms sample).
  const LegModel leg = PaperLeg();
  const CycloidGait gait{GaitParameters{}};
  const double horizon = 0.01, R = 0.02;
  double path_max = -INFINITY;
  for (int j = 0; j <= 10000; ++j) {
    path_max = std::max(path_max, LambdaMinAt(leg, gait.Evaluate(j * horizon / 10000).position_H));
  }
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  double tube_max = -INFINITY;
  for (int j = 0; j <= 10; ++j) {
    const Vector3d q = gait.Evaluate(j * 1e-3).position_H;
    for (int k = 0; k < 400; ++k) {
      const Vector3d u = Vector3d(n(rng), n(rng), n(rng)).normalized();
      tube_max = std::max(tube_max, LambdaMinAt(leg, q + R * u));
    }
  }
  ASSERT_GT(tube_max - path_max, 1e-5);  // the tube reaches above the path's peak
  const double c = path_max + 0.5 * (tube_max - path_max);
  const ImpedanceSchedule s =
      ConstantSchedule(c * Matrix3d::Identity(), 20.0 * Matrix3d::Identity(),
                       400.0 * Matrix3d::Identity(), 2.0, 2.0 * M_PI);
  const TrajectoryProfile p = PaperProfile();
  CertifierOptions o;
  o.horizon_s = horizon;
  o.certify_trajectory = false;
  EXPECT_EQ(CheckAssumption3(s, p, false, o).verdict, Verdict::kSampledOk);
  o.certify_trajectory = true;
  const ConditionResult path = CheckAssumption3(s, p, false, o);
  EXPECT_EQ(path.verdict, Verdict::kCertified);  // the desired motion alone holds
  EXPECT_GT(path.margin_lower_bound, 0.0);
  o.tube_radius_m = R;
  const ConditionResult tube = CheckAssumption3(s, p, false, o);
  EXPECT_EQ(tube.method, CheckMethod::kIntervalTube);
  EXPECT_NE(tube.verdict, Verdict::kCertified);
  EXPECT_DOUBLE_EQ(tube.tube_radius_m, R);
}

TEST(TrajectoryCertifier, Theorem1BrokenOnlyOffThePathVelocityWithinTheTubeIsNotCertified) {
  // X = x I with 2 / x between the peak of lambda_max(Mdot_e) on the desired
  // motion (dense) and its peak over velocities within V of the desired one
  // (Mdot_e = dM_e[qd] is linear in qd: a random search of the ball).
  const LegModel leg = PaperLeg();
  const CycloidGait gait{GaitParameters{}};
  const double V = 0.5, horizon = 0.02;
  double path_peak = -INFINITY, tube_peak = -INFINITY;
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int j = 0; j <= 2000; ++j) {
    const GaitSample g = gait.Evaluate(j * horizon / 2000);
    Matrix3d me, rate;
    PoseAt(leg, g.position_H, g.velocity_H, &me, &rate);
    path_peak = std::max(path_peak, LambdaMax(rate));
    if (j % 100 != 0) continue;
    for (int k = 0; k < 200; ++k) {
      const Vector3d u = Vector3d(n(rng), n(rng), n(rng)).normalized();
      PoseAt(leg, g.position_H, g.velocity_H + V * u, &me, &rate);
      tube_peak = std::max(tube_peak, LambdaMax(rate));
    }
  }
  ASSERT_GT(tube_peak - path_peak, 0.01);
  const double x = 2.0 / (path_peak + 0.5 * (tube_peak - path_peak));
  const TrajectoryProfile p = PaperProfile();
  CertifierOptions o;
  o.horizon_s = horizon;
  const ConditionResult path = CheckTheorem1(x * Matrix3d::Identity(), p, o);
  EXPECT_EQ(path.verdict, Verdict::kCertified);
  o.tube_velocity_mps = V;
  const ConditionResult tube = CheckTheorem1(x * Matrix3d::Identity(), p, o);
  EXPECT_NE(tube.verdict, Verdict::kCertified);
  EXPECT_DOUBLE_EQ(tube.tube_velocity_mps, V);
}

// The eigenvalue bounds of an enclosure hold every pose of its piece and
// tube, and are far tighter than Weyl's on the entrywise radius.
TEST(InertiaEnclosure, EigenvalueBoundsHoldAndFollowTheEigenvalue) {
  const LegModel leg = PaperLeg();
  const CycloidGait gait{GaitParameters{}};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double R : {0.0, 0.0005}) {
    for (double t0 : {0.0, 0.12, 0.19, 0.5}) {
      const double t1 = t0 + 1e-3;
      InertiaEnclosure e;
      ASSERT_TRUE(EncloseInertia(leg, gait, t0, t1, Tube{R, 0.0}, &e, nullptr));
      double lmin_max = -INFINITY, lmax_min = INFINITY;
      for (int k = 0; k < 300; ++k) {
        const double t = t0 + (t1 - t0) * 0.5 * (1.0 + u(rng));
        Vector3d dq(u(rng), u(rng), u(rng));
        dq *= R / std::max(1.0, dq.norm());
        Matrix3d me, rate;
        PoseAt(leg, gait.Evaluate(t).position_H + dq, Vector3d::Zero(), &me, &rate);
        const Vector3d ev = Eigen::SelfAdjointEigenSolver<Matrix3d>(me).eigenvalues();
        lmin_max = std::max(lmin_max, ev(0));
        lmax_min = std::min(lmax_min, ev(2));
      }
      EXPECT_LE(lmin_max, e.lambda_min_hi) << t0;
      EXPECT_GE(lmax_min, e.lambda_max_lo) << t0;
      const Vector3d mid = Eigen::SelfAdjointEigenSolver<Matrix3d>(e.me_mid).eigenvalues();
      EXPECT_LT(e.lambda_min_hi, mid(0) + e.me_rad.norm()) << t0;
      EXPECT_GT(e.lambda_max_lo, mid(2) - e.me_rad.norm()) << t0;
    }
  }
}

// Knee-back legs (theta3 < 0): the paper's chain with its knee bent back,
// and a general chain (the tilted knee above) on that branch.
std::vector<std::pair<std::string, LegModel>> KneeBackLegs() {
  LegModel paper = PaperLeg();
  paper.reference_posture_rad = Vector3d(0.0, 0.8, -1.6);
  LegModel tilted = EnclosureLegs()[2].second;
  tilted.reference_posture_rad = Vector3d(0.0, 0.8, -1.6);
  return {{"paper-knee-back", paper}, {"tilted-knee-back", tilted}};
}

TEST(InertiaEnclosure, HoldsEveryPoseOnKneeBackLegs) {
  const auto legs = KneeBackLegs();
  ASSERT_FALSE(legs[1].second.chain.paper);
  ExpectEnclosuresHoldEveryPose(legs);
}

// On a knee-back general chain: H = c I just above the largest
// lambda_min(M_e) along the desired path (a dense search), a small margin,
// is certified for all t over the whole cycle; H dipping between the 1 ms
// samples to just below lambda_min(M_e) is violated, and the fast mode does
// not see it.
TEST(TrajectoryCertifier, Assumption3OnAKneeBackGeneralChainIsDecidedForAllT) {
  const LegModel leg = KneeBackLegs()[1].second;
  const CycloidGait gait{GaitParameters{}};
  const PathPeak peak =
      Peak([&](double t) { return LambdaMinAt(leg, gait.Evaluate(t).position_H); });
  TrajectoryProfile p;
  ASSERT_TRUE(ComputeTrajectoryProfile(leg, gait, 1e-3, &p, nullptr));
  CertifierOptions o;
  o.tube_radius_m = 0.0;
  o.tube_velocity_mps = 0.0;
  const double small = 0.002;  // kg, about 2% of lambda_min(M_e)
  const ImpedanceSchedule above =
      ConstantSchedule((peak.dense + small) * Matrix3d::Identity(), 20.0 * Matrix3d::Identity(),
                       400.0 * Matrix3d::Identity(), 2.0, 2.0 * M_PI);
  const ConditionResult held = CheckAssumption3(above, p, false, o);
  EXPECT_EQ(held.method, CheckMethod::kIntervalTube);
  EXPECT_EQ(held.verdict, Verdict::kCertified);
  EXPECT_TRUE(held.covers_period);
  EXPECT_GT(held.margin_lower_bound, 0.0);
  EXPECT_LE(held.margin_lower_bound, small * (1.0 + 1e-9));
  EXPECT_GE(held.worst_margin, small * (1.0 - 1e-9));
  EXPECT_EQ(CheckTheorem1(0.01 * Matrix3d::Identity(), p, o).verdict, Verdict::kCertified);

  // H = c + a cos(w (t - 0.5 ms)) I, w for a 2 ms period: c at every 1 ms
  // sample, c - a at t = 1.5, 3.5, ... ms, 1 g below lambda_min(M_e) at 1.5 ms.
  const double w = 2.0 * M_PI / 0.002, a = 0.05;
  const double c = LambdaMinAt(leg, gait.Evaluate(0.0015).position_H) + a - 0.001;
  ImpedanceSchedule dip = ConstantSchedule(c * Matrix3d::Identity(), 20.0 * Matrix3d::Identity(),
                                           400.0 * Matrix3d::Identity(), 2.0, w);
  dip.H.cos_coeff = {a * std::cos(w * 0.0005) * Matrix3d::Identity()};
  dip.H.sin_coeff = {a * std::sin(w * 0.0005) * Matrix3d::Identity()};
  for (FourierMatrixSeries<double>* m : {&dip.D, &dip.K}) {
    m->cos_coeff = {Matrix3d::Zero()};
    m->sin_coeff = {Matrix3d::Zero()};
  }
  o.horizon_s = 0.01;
  o.certify_trajectory = false;
  EXPECT_EQ(CheckAssumption3(dip, p, false, o).verdict, Verdict::kSampledOk);
  o.certify_trajectory = true;
  const ConditionResult broken = CheckAssumption3(dip, p, false, o);
  EXPECT_EQ(broken.verdict, Verdict::kViolated);
  EXPECT_GT(broken.witness_time_s, 0.001);
  EXPECT_LT(broken.witness_time_s, 0.002);
  EXPECT_LT(broken.worst_margin, 0.0);
}

// A tube's box is enclosed in parts where the tube is most of it: on the
// paper's leg and gait a 5 mm tube holds A3.upper of the paper's Table 1
// schedule and Theorem 1 at the default gain (the margins' lower bounds
// are positive), which one box over the whole tube leaves undecided.
TEST(TrajectoryCertifier, AFiveMillimetreTubeIsDecidedOnThePaperLeg) {
  const TrajectoryProfile p = PaperProfile();
  CertifierOptions o;
  o.tube_radius_m = 0.005;
  o.tube_velocity_mps = 0.0;
  const ConditionResult upper = CheckAssumption3(PaperSchedule(), p, true, o);
  EXPECT_EQ(upper.verdict, Verdict::kCertified);
  EXPECT_GT(upper.margin_lower_bound, 0.0);
  const ConditionResult t1 = CheckTheorem1(0.01 * Matrix3d::Identity(), p, o);
  EXPECT_EQ(t1.verdict, Verdict::kCertified);
  EXPECT_GT(t1.margin_lower_bound, 0.0);
}

// On the desired motion the worst margin of Assumption 3 is refined into
// an enclosure that holds the true minimum (a dense search refined by
// golden sections, independently of the certifier): H = c I just above the
// largest lambda_min(M_e), and just below the smallest lambda_max(M_e).
TEST(TrajectoryCertifier, Assumption3WorstMarginEnclosuresHoldTheTrueMinimumNarrowly) {
  const LegModel leg = PaperLeg();
  CertifierOptions o;
  o.tube_radius_m = 0.0;
  o.tube_velocity_mps = 0.0;
  // The `hold` stance jumps at the cycle's start: the bound of second order
  // must not reach across it.
  for (StanceMode mode : {StanceMode::kReturn, StanceMode::kHold}) {
    GaitParameters gp;
    gp.stance = mode;
    const CycloidGait gait(gp);
    TrajectoryProfile p;
    ASSERT_TRUE(ComputeTrajectoryProfile(leg, gait, 1e-3, &p, nullptr));
    for (bool upper : {false, true}) {
      const PathPeak peak = Peak([&](double t) {
        Matrix3d me, rate;
        PoseAt(leg, gait.Evaluate(t).position_H, Vector3d::Zero(), &me, &rate);
        const Vector3d ev = Eigen::SelfAdjointEigenSolver<Matrix3d>(me).eigenvalues();
        return upper ? -ev(2) : ev(0);
      });
      // A3.lower's margin c - lambda_min, A3.upper's lambda_max - c.
      const double c = upper ? -peak.dense - 0.01 : peak.dense + 0.01;
      const ImpedanceSchedule s =
          ConstantSchedule(c * Matrix3d::Identity(), 20.0 * Matrix3d::Identity(),
                           400.0 * Matrix3d::Identity(), 2.0, 2.0 * M_PI);
      const double true_min = 0.01;  // at the dense peak, to its refinement
      const ConditionResult r = CheckAssumption3(s, p, upper, o);
      const std::string which = std::string(upper ? "upper" : "lower") +
                                (mode == StanceMode::kHold ? ", hold" : ", return");
      EXPECT_EQ(r.verdict, Verdict::kCertified) << which;
      EXPECT_LE(r.margin_lower_bound, true_min + 1e-12) << which;
      EXPECT_GE(r.worst_margin, true_min - 1e-12) << which;
      // A tenth of the margin or better within the work limit (a bound of
      // first order over each piece leaves about the whole margin open).
      if (mode == StanceMode::kReturn) {
        EXPECT_LT(r.worst_margin - r.margin_lower_bound, 0.15 * true_min) << which;
      }
    }
  }
}

}  // namespace
}  // namespace vic
