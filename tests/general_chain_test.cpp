// The general chain's implementation against the paper chain's closed
// form (vic/leg_dynamics_impl.h), on the same leg: the offset, full-inertia
// test leg through both paths. The general chain's own properties
// (derivatives, energy, Newton-Euler against Lagrange) run in
// leg_kinematics_test.cpp and leg_dynamics_test.cpp on the general test
// legs of leg_dynamics_test_support.h.

#include <gtest/gtest.h>

#include <string>

#include "leg_dynamics_test_support.h"
#include "vic/leg_dynamics.h"
#include "vic/leg_dynamics_impl.h"
#include "vic/leg_model.h"

namespace vic {
namespace {

using namespace vic::testing;  // NOLINT(build/namespaces): the shared leg fixtures

// The vertical momentum rate as a 1 x 1 matrix, for Part() and Near().
template <typename T>
Eigen::Matrix<T, 1, 1> Vertical(const DynamicsTerms<T>& d) {
  return Eigen::Matrix<T, 1, 1>(d.vertical_momentum_rate);
}

template <typename T>
class GeneralChainOnScalar : public ::testing::Test {};
TYPED_TEST_SUITE(GeneralChainOnScalar, DynamicsScalars, DynamicsScalarNames);

TYPED_TEST(GeneralChainOnScalar, EqualsPaperFastPathOnThePapersGeometry) {
  // The same leg through both implementations: the paper chain's closed
  // form (EvaluateDynamics' hand-written path, ComputePaperFrames, the
  // closed-form IK's chain) and the general chain's (Rodrigues frames,
  // composite sums, Newton-Euler). Equal to round-off, value and lanes.
  using T = TypeParam;
  constexpr int kLanes = ScalarCase<T>::kLanes;
  const LegModel paper = OffsetFullInertiaLeg();
  const LegModel general = PaperGeometryOnGeneralPath();
  ASSERT_TRUE(paper.chain.paper);
  ASSERT_FALSE(general.chain.paper);
  StateSampler sampler(23);
  const double L = paper.chain.segment_length_m[1] + paper.chain.segment_length_m[2];
  for (int n = 0; n < kSamples; ++n) {
    const State s = sampler.Next();
    const Vec3<T> q = ScalarCase<T>::Lift(s.theta, &sampler.rng());
    const Vec3<T> qd = ScalarCase<T>::Lift(s.thetad, &sampler.rng());
    const Vec3<T> qdd = ScalarCase<T>::Lift(s.thetadd, &sampler.rng());
    DynamicsTerms<T> a, b;
    EvaluateDynamics(paper, q, qd, &a);
    EvaluateDynamics(general, q, qd, &b);
    const double m = Part(a.M, -1).norm(), w2 = s.thetad.squaredNorm();
    const double tau_scale = m * (1.0 + w2 + s.thetadd.norm()) + Part(a.gravity, -1).norm();
    for (int part = -1; part < kLanes; ++part) {
      const double lane = part < 0 ? 1.0 : 1.0 + w2;
      const std::string where = "theta = [" + std::to_string(s.theta[0]) + ", " +
                                std::to_string(s.theta[1]) + ", " + std::to_string(s.theta[2]) +
                                "] part " + std::to_string(part);
      EXPECT_TRUE(Near(Part(a.M, part), Part(b.M, part), m * lane, kRoundOffRelTol)) << where;
      EXPECT_TRUE(Near(Part(a.coriolis, part), Part(b.coriolis, part), m * (1.0 + w2) * lane,
                       kRoundOffRelTol))
          << where;
      EXPECT_TRUE(
          Near(Part(a.gravity, part), Part(b.gravity, part), tau_scale * lane, kRoundOffRelTol))
          << where;
      EXPECT_TRUE(Near(Part(a.foot_H, part), Part(b.foot_H, part), L * lane, kRoundOffRelTol))
          << where;
      EXPECT_TRUE(Near(Part(a.J, part), Part(b.J, part), L * lane, kRoundOffRelTol)) << where;
      EXPECT_TRUE(Near(Part(a.Jdot_thetadot, part), Part(b.Jdot_thetadot, part),
                       L * (1.0 + w2) * lane, kRoundOffRelTol))
          << where;
      EXPECT_TRUE(Near(Part(Vertical(a), part), Part(Vertical(b), part), m / L * (1.0 + w2) * lane,
                       kRoundOffRelTol))
          << where;
      EXPECT_TRUE(Near(Part(FootJacobianDot(paper, q, qd), part),
                       Part(FootJacobianDot(general, q, qd), part), L * (1.0 + w2) * lane,
                       kRoundOffRelTol))
          << where;
      EXPECT_TRUE(Near(Part(InverseDynamics(paper, q, qd, qdd), part),
                       Part(InverseDynamics(general, q, qd, qdd), part), tau_scale * lane,
                       kRoundOffRelTol))
          << where;
    }
  }
}

TYPED_TEST(GeneralChainOnScalar, PreparedLegGivesTheLegsOwnBits) {
  // The simulation evaluates a PreparedLeg (the leg's constant terms
  // computed once): every output, value and lanes, must be the very bits of
  // the evaluation on the leg itself, on both implementations.
  using T = TypeParam;
  constexpr int kLanes = ScalarCase<T>::kLanes;
  for (const LegModel& leg : {GeneralChainLeg(), OffsetFullInertiaLeg()}) {
    const PreparedLeg prepared(leg);
    StateSampler sampler(41);
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      const Vec3<T> q = ScalarCase<T>::Lift(s.theta, &sampler.rng());
      const Vec3<T> qd = ScalarCase<T>::Lift(s.thetad, &sampler.rng());
      DynamicsTerms<T> a, b;
      EvaluateDynamics(leg, q, qd, &a);
      EvaluateDynamics(prepared, q, qd, &b);
      for (int part = -1; part < kLanes; ++part) {
        EXPECT_TRUE(Part(a.M, part) == Part(b.M, part));
        EXPECT_TRUE(Part(a.coriolis, part) == Part(b.coriolis, part));
        EXPECT_TRUE(Part(a.gravity, part) == Part(b.gravity, part));
        EXPECT_TRUE(Part(a.foot_H, part) == Part(b.foot_H, part));
        EXPECT_TRUE(Part(a.foot_velocity_H, part) == Part(b.foot_velocity_H, part));
        EXPECT_TRUE(Part(a.J, part) == Part(b.J, part));
        EXPECT_TRUE(Part(a.Jdot_thetadot, part) == Part(b.Jdot_thetadot, part));
      }
    }
  }
}

TYPED_TEST(GeneralChainOnScalar, AlignedTurnsGiveTheMatrixPathsNumbers) {
  // On an x-y-y chain with unrotated origins the general chain builds its
  // turns as rotations about coordinate axes (ChainShape::aligned_axis);
  // they must give the numbers of the full turn matrices, value and lanes,
  // with the axes' signs as a mirrored or knee-reversed URDF writes them.
  using T = TypeParam;
  constexpr int kLanes = ScalarCase<T>::kLanes;
  LegModel base = OffsetFullInertiaLeg();
  base.joint[1].origin_xyz_m = Vector3d(0.02, -0.12, 0.01);
  base.joint[2].origin_xyz_m = Vector3d(0.01, 0.015, -0.30);
  base.foot_m = Vector3d(0.03, 0.01, -0.26);
  for (const Vector3d& signs : {Vector3d(1, 1, 1), Vector3d(-1, 1, -1), Vector3d(1, -1, -1)}) {
    LegModel leg = base;
    for (int i = 0; i < 3; ++i) leg.joint[i].axis *= signs[i];
    UpdateChainShape(&leg);
    ASSERT_FALSE(leg.chain.paper);
    ASSERT_TRUE((leg.chain.aligned_axis == std::array<int, 3>{0, 1, 1}));
    const internal::GeneralChainConstants k = internal::ComputeGeneralChainConstants(leg);
    StateSampler sampler(53);
    for (int n = 0; n < kSamples; ++n) {
      const State st = sampler.Next();
      const Vec3<T> q = ScalarCase<T>::Lift(st.theta, &sampler.rng());
      const Vec3<T> qd = ScalarCase<T>::Lift(st.thetad, &sampler.rng());
      T sn[3], cs[3];
      internal::SinCosOf(q, sn, cs);
      DynamicsTerms<T> a, b;
      internal::EvaluateGeneralDynamics(leg, k, sn, cs, qd, &a, internal::TurnPath::kFastest);
      internal::EvaluateGeneralDynamics(leg, k, sn, cs, qd, &b, internal::TurnPath::kMatrices);
      const double m = Part(b.M, -1).norm(), w2 = st.thetad.squaredNorm(), L = 0.6;
      for (int part = -1; part < kLanes; ++part) {
        const double lane = part < 0 ? 1.0 : 1.0 + w2;
        EXPECT_TRUE(Near(Part(a.M, part), Part(b.M, part), m * lane, kRoundOffRelTol));
        EXPECT_TRUE(Near(Part(a.coriolis, part), Part(b.coriolis, part), m * (1.0 + w2) * lane,
                         kRoundOffRelTol));
        EXPECT_TRUE(Near(Part(a.gravity, part), Part(b.gravity, part),
                         (Part(b.gravity, -1).norm() + m) * lane, kRoundOffRelTol));
        EXPECT_TRUE(Near(Part(a.foot_H, part), Part(b.foot_H, part), L * lane, kRoundOffRelTol));
        EXPECT_TRUE(Near(Part(a.foot_velocity_H, part), Part(b.foot_velocity_H, part),
                         L * (1.0 + w2) * lane, kRoundOffRelTol));
        EXPECT_TRUE(Near(Part(a.J, part), Part(b.J, part), L * lane, kRoundOffRelTol));
        EXPECT_TRUE(Near(Part(a.Jdot_thetadot, part), Part(b.Jdot_thetadot, part),
                         L * (1.0 + w2) * lane, kRoundOffRelTol));
        EXPECT_TRUE(Near(Part(Vertical(a), part), Part(Vertical(b), part),
                         m / L * (1.0 + w2) * lane, kRoundOffRelTol));
      }
    }
  }
  // A rotated origin or a tilted axis leaves the joint to the matrices.
  LegModel tilted = base;
  tilted.joint[1].origin_rpy_rad = Vector3d(0.0, 0.0, 1e-9);
  tilted.joint[2].axis = Vector3d(0.0, 1.0, 1e-9).normalized();
  UpdateChainShape(&tilted);
  EXPECT_EQ(tilted.chain.aligned_axis, (std::array<int, 3>{0, -1, -1}));
}

TEST(GeneralChain, ArmatureAddsToTheDiagonalOfMAndToInverseDynamics) {
  LegModel bare = GeneralChainLeg();
  for (JointModel& j : bare.joint) j.armature_kgm2 = 0.0;
  const LegModel leg = GeneralChainLeg();
  const Vector3d a(leg.joint[0].armature_kgm2, leg.joint[1].armature_kgm2,
                   leg.joint[2].armature_kgm2);
  ASSERT_GT(a.minCoeff(), 0.0);
  StateSampler sampler(31);
  for (int n = 0; n < kSamples; ++n) {
    const State s = sampler.Next();
    DynamicsTerms<double> with, without;
    EvaluateDynamics(leg, s.theta, s.thetad, &with);
    EvaluateDynamics(bare, s.theta, s.thetad, &without);
    const double m = without.M.norm();
    EXPECT_TRUE(
        Near(with.M, Matrix3d(without.M + a.asDiagonal().toDenseMatrix()), m, kRoundOffRelTol));
    // Constant: no Coriolis or gravity term of its own.
    EXPECT_TRUE(
        Near(with.coriolis, without.coriolis, m * (1.0 + s.thetad.squaredNorm()), kRoundOffRelTol));
    EXPECT_TRUE(Near(with.gravity, without.gravity, without.gravity.norm() + m, kRoundOffRelTol));
    const Vector3d tau = InverseDynamics(leg, s.theta, s.thetad, s.thetadd);
    const Vector3d tau_bare = InverseDynamics(bare, s.theta, s.thetad, s.thetadd);
    EXPECT_TRUE(Near(tau, Vector3d(tau_bare + a.cwiseProduct(s.thetadd)),
                     tau_bare.norm() + m * s.thetadd.norm(), kRoundOffRelTol));
  }
}

}  // namespace
}  // namespace vic
