// Property tests of the leg's joint-space dynamics (vic/leg_dynamics.h,
// docs/theory.md section 2): the mass model against an independent reference
// built here from the definitions (rotations, link frames, rigid-body kinetic
// energy), the structural identities (symmetry and definiteness of M, Mdot -
// 2C skew, G = dP/dtheta, Lagrange's equations, Newton-Euler against the
// Christoffel symbols), the one-pass EvaluateDynamics against the single-term
// functions for double and for Jets, and energy conservation of the passive
// leg. The self-consistency properties would all pass on a consistently wrong
// mass model; the reference is what rules that out.
//
// Every property runs on random configurations (seeded) that move the hip
// roll theta1 as well (the paper's gait keeps theta1 = 0 and never exercises
// the roll coupling), on two legs: the paper's slender-rod leg and a leg with
// offset centres of mass and full (non-diagonal) inertia tensors
// (leg_dynamics_test_support.h).

#include "vic/leg_dynamics.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "leg_dynamics_test_support.h"
#include "vic/leg_model.h"

namespace vic {
namespace {

using namespace vic::testing;  // NOLINT(build/namespaces): the shared leg fixtures

// ---------------------------------------------------------------------------
// Independent reference, written from docs/theory.md sections 1-2 directly.

struct ReferenceLinks {
  Matrix3d R[3];  // link orientation in H
  Vector3d com[3];
};

// Any chain (vic/leg_model.h): link i's frame is link i-1's, moved by the
// joint origin and turned by theta_i about the joint axis (Eigen's
// AngleAxis, not the library's Rodrigues form).
ReferenceLinks ReferencePose(const LegModel& leg, const Vector3d& th) {
  ReferenceLinks r;
  Matrix3d parent = Matrix3d::Identity();
  Vector3d origin = Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const JointModel& j = leg.joint[i];
    origin += parent * j.origin_xyz_m;
    r.R[i] = parent * RpyToRotation(j.origin_rpy_rad) *
             Eigen::AngleAxisd(th[i], j.axis).toRotationMatrix();
    r.com[i] = origin + r.R[i] * leg.link[i].com_m;
    parent = r.R[i];
  }
  return r;
}

// sum_i 1/2 m_i |v_ci|^2 + 1/2 w_i^T R_i I_i R_i^T w_i, with v_ci and the
// angular velocity (from Rdot R^T) taken by finite differences along the motion.
double ReferenceKineticEnergy(const LegModel& leg, const Vector3d& th, const Vector3d& thd) {
  double T = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Vector3d v = CentralDifference(
        [&](double s) -> Vector3d { return ReferencePose(leg, th + s * thd).com[i]; });
    const Matrix3d Rdot = CentralDifference(
        [&](double s) -> Matrix3d { return ReferencePose(leg, th + s * thd).R[i]; });
    const Matrix3d R = ReferencePose(leg, th).R[i];
    const Matrix3d W = Rdot * R.transpose();
    const Vector3d w(W(2, 1), W(0, 2), W(1, 0));
    T += 0.5 * leg.link[i].mass_kg * v.squaredNorm() +
         0.5 * w.dot(R * leg.link[i].inertia_kgm2 * R.transpose() * w);
    // The rotor turns with the joint rate (times its gear ratio, which the
    // armature holds squared).
    T += 0.5 * leg.joint[i].armature_kgm2 * thd[i] * thd[i];
  }
  return T;
}

double ReferencePotentialEnergy(const LegModel& leg, const Vector3d& th) {
  const ReferenceLinks r = ReferencePose(leg, th);
  double P = 0.0;
  for (int i = 0; i < 3; ++i) P += leg.link[i].mass_kg * kGravity_m_per_s2 * r.com[i].z();
  return P;
}

TEST(LegDynamicsFixture, TestLegsAreValidAndTheOffsetLegHasFullInertia) {
  for (const NamedLeg& l : TestLegs()) {
    std::string error;
    // The paper geometry on the general path has its flag cleared by hand:
    // valid once the flag is what its joints say.
    LegModel leg = l.leg;
    UpdateChainShape(&leg);
    EXPECT_TRUE(leg.IsValid(&error)) << l.name << ": " << error;
  }
  EXPECT_TRUE(PaperGeometryOnGeneralPath().chain.segment_length_m ==
              OffsetFullInertiaLeg().chain.segment_length_m);
  EXPECT_FALSE(GeneralChainLeg().chain.paper);
  // The second leg exercises what the paper's rods do not.
  const LegModel leg = OffsetFullInertiaLeg();
  for (int i = 0; i < 3; ++i) {
    const Matrix3d& I = leg.link[i].inertia_kgm2;
    EXPECT_GT(std::min({std::abs(I(0, 1)), std::abs(I(0, 2)), std::abs(I(1, 2))}), 5e-5) << i;
    EXPECT_GT(leg.link[i].com_m.cwiseAbs().minCoeff(), 5e-3) << i;
  }
}

// ---------------------------------------------------------------------------
// Mass model against the independent reference.

TEST(LegDynamics, KineticEnergyMatchesRigidBodySumOverLinks) {
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(7);
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      const double T = KineticEnergy(l.leg, s.theta, s.thetad);
      const double T_ref = ReferenceKineticEnergy(l.leg, s.theta, s.thetad);
      // Scale: the energy of the largest inertia at this speed.
      const double scale = JointInertia(l.leg, s.theta).norm() * s.thetad.squaredNorm();
      EXPECT_NEAR(T, T_ref, kFdRelTol * scale) << Describe(l, s);
    }
  }
}

TEST(LegDynamics, PotentialEnergyIsSumOfMassTimesGravityTimesComHeight) {
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(8);
    const double mgl = kGravity_m_per_s2 *
                       (l.leg.link[0].mass_kg + l.leg.link[1].mass_kg + l.leg.link[2].mass_kg) *
                       (l.leg.chain.segment_length_m[0] + l.leg.chain.segment_length_m[1] +
                        l.leg.chain.segment_length_m[2]);
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      EXPECT_NEAR(PotentialEnergy(l.leg, s.theta), ReferencePotentialEnergy(l.leg, s.theta),
                  kRoundOffRelTol * mgl)
          << Describe(l, s);
    }
  }
}

// ---------------------------------------------------------------------------
// Joint-space dynamics.

TEST(LegDynamics, KineticEnergyIsHalfThetadTransposeMThetad) {
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(11);
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      const double expected = 0.5 * s.thetad.dot(JointInertia(l.leg, s.theta) * s.thetad);
      EXPECT_NEAR(KineticEnergy(l.leg, s.theta, s.thetad), expected,
                  kRoundOffRelTol * std::abs(expected))
          << Describe(l, s);
    }
  }
}

TEST(LegDynamics, InertiaRateMatchesFiniteDifferenceAlongMotion) {
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(12);
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      const Matrix3d Mdot = InertiaRate(l.leg, s.theta, s.thetad);
      const Matrix3d Mdot_fd = CentralDifference(
          [&](double t) -> Matrix3d { return JointInertia(l.leg, Vector3d(LinearThetaAt(s, t))); });
      const double scale = JointInertia(l.leg, s.theta).norm() * s.thetad.norm();
      EXPECT_TRUE(Near(Mdot, Mdot_fd, scale, kFdRelTol)) << Describe(l, s);
    }
  }
}

TEST(LegDynamics, MdotMinusTwoCIsSkew) {
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(13);
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      const Matrix3d N =
          InertiaRate(l.leg, s.theta, s.thetad) - 2.0 * CoriolisMatrix(l.leg, s.theta, s.thetad);
      const double scale = JointInertia(l.leg, s.theta).norm() * s.thetad.norm();
      EXPECT_TRUE(Near(N, Matrix3d(-N.transpose()), scale, kRoundOffRelTol)) << Describe(l, s);
      // And not trivially: N itself is of the size of Mdot (C is not Mdot/2).
      EXPECT_GT(N.norm(), 1e-3 * scale) << Describe(l, s);
    }
  }
}

TEST(LegDynamics, CoriolisMatrixIsLinearInThetadAndVanishesAtRest) {
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(14);
    for (int n = 0; n < kSamples; ++n) {
      const State a = sampler.Next(), b = sampler.Next();
      const Matrix3d Ca = CoriolisMatrix(l.leg, a.theta, a.thetad);
      const Matrix3d Cb = CoriolisMatrix(l.leg, a.theta, b.thetad);
      const Matrix3d Cab = CoriolisMatrix(l.leg, a.theta, Vector3d(2.0 * a.thetad - b.thetad));
      EXPECT_TRUE(Near(Cab, Matrix3d(2.0 * Ca - Cb), Ca.norm() + Cb.norm(), kRoundOffRelTol));
      EXPECT_EQ(CoriolisMatrix(l.leg, a.theta, Vector3d(Vector3d::Zero())), Matrix3d::Zero());
    }
  }
}

TEST(LegDynamics, CoriolisMatrixTimesThetadEqualsNewtonEulerCoriolis) {
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(15);
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      DynamicsTerms<double> d;
      EvaluateDynamics(l.leg, s.theta, s.thetad, &d);
      const Vector3d Cqd = CoriolisMatrix(l.leg, s.theta, s.thetad) * s.thetad;
      const double scale = d.M.norm() * s.thetad.squaredNorm();
      EXPECT_TRUE(Near(d.coriolis, Cqd, scale, kRoundOffRelTol)) << Describe(l, s);
    }
  }
}

TEST(LegDynamics, GravityIsGradientOfPotentialEnergy) {
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(16);
    const double mgl = kGravity_m_per_s2 *
                       (l.leg.link[0].mass_kg + l.leg.link[1].mass_kg + l.leg.link[2].mass_kg) *
                       (l.leg.chain.segment_length_m[0] + l.leg.chain.segment_length_m[1] +
                        l.leg.chain.segment_length_m[2]);
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      const Vector3d G = GravityTorque(l.leg, s.theta);
      Vector3d G_fd;
      for (int j = 0; j < 3; ++j) {
        G_fd[j] = CentralDifference([&](double h) {
          return PotentialEnergy(l.leg, Vector3d(s.theta + h * Vector3d::Unit(j)));
        });
      }
      EXPECT_TRUE(Near(G, G_fd, mgl, kFdRelTol)) << Describe(l, s);
      // The same by automatic differentiation, exactly.
      Vec3<Jet3> q;
      for (int k = 0; k < 3; ++k) q[k] = Jet3(s.theta[k], k);
      const Jet3 P = PotentialEnergy(l.leg, q);
      EXPECT_TRUE(Near(G, Vector3d(P.v), mgl, kRoundOffRelTol)) << Describe(l, s);
    }
  }
}

TEST(LegDynamics, GravityTorqueOfPaperLegAtRestKnownAnswer) {
  // theta = [0, pi/2, 0]: thigh and calf straight out along -x. A centre at
  // distance d from the pitch axis has z = -d cos(theta2), dz/dtheta2 = d, so
  // G2 = g (m2 l2/2 + m3 (l2 + l3/2)) and G3 = g m3 l3/2.
  const LegModel leg = PaperLeg();
  const Vector3d G = GravityTorque(leg, Vector3d(0.0, 0.5 * M_PI, 0.0));
  const double g = kGravity_m_per_s2;
  const double G2 = g * (0.3 * 0.175 + 0.4 * (0.35 + 0.191));
  const double G3 = g * 0.4 * 0.191;
  EXPECT_NEAR(G[1], G2, kRoundOffRelTol * G2);
  EXPECT_NEAR(G[2], G3, kRoundOffRelTol * G2);
  // Roll: every centre lies on the plane y = -l1; a roll moves them by
  // dz = y dtheta1 = -l1 dtheta1, so G1 = -g l1 (m1/2 + m2 + m3).
  const double G1 = -g * 0.15 * (0.5 * 0.1 + 0.3 + 0.4);
  EXPECT_NEAR(G[0], G1, kRoundOffRelTol * G2);
}

TEST(LegDynamics, JdotThetadEqualsNewtonEulerFootAcceleration) {
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(20);
    const double L = l.leg.chain.segment_length_m[1] + l.leg.chain.segment_length_m[2];
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      DynamicsTerms<double> d;
      EvaluateDynamics(l.leg, s.theta, s.thetad, &d);
      const Vector3d expected = FootJacobianDot(l.leg, s.theta, s.thetad) * s.thetad;
      EXPECT_TRUE(Near(d.Jdot_thetadot, expected, L * s.thetad.squaredNorm(), kRoundOffRelTol))
          << Describe(l, s);
      // And the foot's acceleration d^2 q_e/dt^2 = J thetadd + Jdot thetad by
      // differentiating FK twice along theta(t) (a second central difference).
      const double h = 1e-4;
      const Vector3d acc_fd = (ForwardKinematics(l.leg, Vector3d(ThetaAt(s, h))) -
                               2.0 * ForwardKinematics(l.leg, s.theta) +
                               ForwardKinematics(l.leg, Vector3d(ThetaAt(s, -h)))) /
                              (h * h);
      // Second difference: truncation ~ h^2 |q^(4)|/12, ~1e-7 of the scale for
      // thetadd up to 30 rad/s^2, cancellation ~ 4 eps L / h^2 ~ 1e-9 of it;
      // measured worst 1.4e-7, so 1e-6.
      constexpr double kSecondDifferenceRelTol = 1e-6;
      const Vector3d acc = d.J * s.thetadd + d.Jdot_thetadot;
      EXPECT_TRUE(Near(acc, acc_fd, L * (s.thetad.squaredNorm() + s.thetadd.norm()),
                       kSecondDifferenceRelTol))
          << Describe(l, s);
    }
  }
}

// The leg's vertical momentum is P_z = sum_i m_i zdot_ci = b^T thetad with
// b = G / g (G is g sum_i m_i dz_ci/dtheta), so along any motion
// dP_z/dt = b^T thetadd + p_z: p_z (vertical_momentum_rate, what the hip's
// slider needs) from the five-point difference of P_z along theta(t).
TEST(LegDynamics, VerticalMomentumRateIsTheRateOfBTransposeThetad) {
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(21);
    const double m = l.leg.link[0].mass_kg + l.leg.link[1].mass_kg + l.leg.link[2].mass_kg;
    const double L = l.leg.chain.segment_length_m[0] + l.leg.chain.segment_length_m[1] +
                     l.leg.chain.segment_length_m[2];
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      DynamicsTerms<double> d;
      EvaluateDynamics(l.leg, s.theta, s.thetad, &d);
      const Vector3d b = d.gravity / kGravity_m_per_s2;
      const double rate = CentralDifference([&](double t) {
        return GravityTorque(l.leg, Vector3d(ThetaAt(s, t))).dot(ThetadAt(s, t)) /
               kGravity_m_per_s2;
      });
      const double scale = m * L * (s.thetad.squaredNorm() + s.thetadd.norm());
      EXPECT_NEAR(d.vertical_momentum_rate, rate - b.dot(s.thetadd), kFdRelTol * scale)
          << Describe(l, s);
    }
  }
}

TEST(LegDynamics, LagrangeEquationsEqualInverseDynamics) {
  // d/dt (dT/dthetad) - dT/dtheta + dP/dtheta = tau. Partials of T and P by
  // automatic differentiation of KineticEnergy/PotentialEnergy (exact), the
  // time derivative by a central difference along the motion.
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(21);
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      auto dT_dthetad = [&](double t) -> Vector3d {
        const Vector3d th = ThetaAt(s, t), thd = ThetadAt(s, t);
        Vec3<Jet3> q, qd;
        for (int k = 0; k < 3; ++k) {
          q[k] = Jet3(th[k]);
          qd[k] = Jet3(thd[k], k);
        }
        return KineticEnergy(l.leg, q, qd).v;
      };
      Vec3<Jet3> q, qd;
      for (int k = 0; k < 3; ++k) {
        q[k] = Jet3(s.theta[k], k);
        qd[k] = Jet3(s.thetad[k]);
      }
      const Vector3d dT_dtheta = KineticEnergy(l.leg, q, qd).v;
      const Vector3d dP_dtheta = PotentialEnergy(l.leg, q).v;
      const Vector3d lagrange = CentralDifference(dT_dthetad) - dT_dtheta + dP_dtheta;
      const Vector3d tau = InverseDynamics(l.leg, s.theta, s.thetad, s.thetadd);
      const Matrix3d M = JointInertia(l.leg, s.theta);
      const double scale = M.norm() * (s.thetadd.norm() + s.thetad.squaredNorm()) +
                           GravityTorque(l.leg, s.theta).norm();
      EXPECT_TRUE(Near(lagrange, tau, scale, kFdRelTol)) << Describe(l, s);
    }
  }
}

// ---------------------------------------------------------------------------
// Properties of the templated functions that hold for every scalar: double,
// and Jets whose derivative lanes carry random directions, where they hold
// lane by lane (typed tests: LegDynamicsOnScalar/double, .../Jet3).

template <typename T>
class LegDynamicsOnScalar : public ::testing::Test {};
TYPED_TEST_SUITE(LegDynamicsOnScalar, DynamicsScalars, DynamicsScalarNames);

TYPED_TEST(LegDynamicsOnScalar, InertiaIsSymmetricPositiveDefinite) {
  using T = TypeParam;
  constexpr int kLanes = ScalarCase<T>::kLanes;
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(9);
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      const Vec3<T> q = ScalarCase<T>::Lift(s.theta, &sampler.rng());
      const Mat3<T> M = JointInertia(l.leg, q);
      const Matrix3d M_value = Part(M, -1);
      for (int part = -1; part < kLanes; ++part) {
        const Matrix3d P = Part(M, part);
        EXPECT_TRUE(Near(P, Matrix3d(P.transpose()), M_value.norm(), kRoundOffRelTol))
            << Describe(l, s) << " part " << part;
      }
      const Vector3d eig = Eigen::SelfAdjointEigenSolver<Matrix3d>(M_value).eigenvalues();
      // Definite, not just semi-definite: the calf's own inertia about the
      // knee bounds lambda_min away from zero (~1e-3 kg m^2 here), so a
      // lambda_min below 1e-6 of lambda_max would be a modelling error.
      EXPECT_GT(eig.minCoeff(), 1e-6 * eig.maxCoeff())
          << Describe(l, s) << " eig " << eig.transpose();
      // Cholesky succeeds (what the simulator's solve relies on).
      EXPECT_EQ(M_value.llt().info(), Eigen::Success) << Describe(l, s);
      if constexpr (kLanes > 0) {
        // The Jet value is the double result.
        EXPECT_TRUE(Near(M_value, JointInertia(l.leg, s.theta), M_value.norm(), kRoundOffRelTol))
            << Describe(l, s);
      }
      // Each derivative lane is the derivative of M along the seeded direction.
      for (int part = 0; part < kLanes; ++part) {
        const Vector3d dir = Part(q, part);
        const Matrix3d dM_fd = CentralDifference(
            [&](double h) -> Matrix3d { return JointInertia(l.leg, Vector3d(s.theta + h * dir)); });
        EXPECT_TRUE(Near(Part(M, part), dM_fd, M_value.norm() * dir.norm(), kFdRelTol))
            << Describe(l, s) << " part " << part;
      }
    }
  }
}

TYPED_TEST(LegDynamicsOnScalar, InverseDynamicsEqualsMThetaddPlusCThetadPlusG) {
  // tau = M thetadd + C thetad + G with the terms of EvaluateDynamics, lane by
  // lane when theta, thetad and thetadd all carry derivative lanes.
  using T = TypeParam;
  constexpr int kLanes = ScalarCase<T>::kLanes;
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(17);
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      const Vec3<T> q = ScalarCase<T>::Lift(s.theta, &sampler.rng());
      const Vec3<T> qd = ScalarCase<T>::Lift(s.thetad, &sampler.rng());
      const Vec3<T> qdd = ScalarCase<T>::Lift(s.thetadd, &sampler.rng());
      const Vec3<T> tau = InverseDynamics(l.leg, q, qd, qdd);
      DynamicsTerms<T> d;
      EvaluateDynamics(l.leg, q, qd, &d);
      const Vec3<T> expected = d.M * qdd + d.coriolis + d.gravity;
      const double scale = Part(d.M, -1).norm() * (s.thetadd.norm() + s.thetad.squaredNorm()) +
                           Part(d.gravity, -1).norm();
      for (int part = -1; part < kLanes; ++part) {
        EXPECT_TRUE(Near(Part(tau, part), Part(expected, part), scale, kRoundOffRelTol))
            << Describe(l, s) << " part " << part;
      }
      if constexpr (kLanes > 0) {
        // The Jet value is the double result.
        EXPECT_TRUE(Near(Part(tau, -1), InverseDynamics(l.leg, s.theta, s.thetad, s.thetadd), scale,
                         kRoundOffRelTol))
            << Describe(l, s);
      } else {
        // And with the single-term functions, C from the Christoffel symbols
        // (double only).
        const Vector3d single_terms = JointInertia(l.leg, s.theta) * s.thetadd +
                                      CoriolisMatrix(l.leg, s.theta, s.thetad) * s.thetad +
                                      GravityTorque(l.leg, s.theta);
        EXPECT_TRUE(Near(tau, single_terms, scale, kRoundOffRelTol)) << Describe(l, s);
      }
    }
  }
}

TYPED_TEST(LegDynamicsOnScalar, EvaluateDynamicsAgreesWithSingleTermFunctions) {
  // The hot path has its own (hip-frame) code; every field must equal the
  // generic single-term functions, in value and in every derivative lane.
  using T = TypeParam;
  constexpr int kLanes = ScalarCase<T>::kLanes;
  for (const NamedLeg& l : TestLegs()) {
    StateSampler sampler(19);
    const double L = l.leg.chain.segment_length_m[1] + l.leg.chain.segment_length_m[2];
    for (int n = 0; n < kSamples; ++n) {
      const State s = sampler.Next();
      const Vec3<T> q = ScalarCase<T>::Lift(s.theta, &sampler.rng());
      const Vec3<T> qd = ScalarCase<T>::Lift(s.thetad, &sampler.rng());
      DynamicsTerms<T> d;
      EvaluateDynamics(l.leg, q, qd, &d);
      const Mat3<T> M = JointInertia(l.leg, q);
      const Vec3<T> G = GravityTorque(l.leg, q);
      const Mat3<T> J = FootJacobian(l.leg, q);
      const Vec3<T> Jdqd = FootJacobianDot(l.leg, q, qd) * qd;
      const Vec3<T> cqd_g = InverseDynamics(l.leg, q, qd, Vec3<T>(Vec3<T>::Zero()));
      // Scales: of each value, and of its derivative along a random
      // direction of (theta, thetad) (a lane).
      const double m = Part(M, -1).norm(), g = Part(G, -1).norm(), w2 = s.thetad.squaredNorm();
      const double m_lane = m * (1.0 + w2), g_lane = g + m_lane, l_lane = L * (1.0 + w2);
      for (int part = -1; part < kLanes; ++part) {
        const bool value = part < 0;
        const std::string where = Describe(l, s) + " part " + std::to_string(part);
        EXPECT_TRUE(Near(Part(d.M, part), Part(M, part), value ? m : m_lane, kRoundOffRelTol))
            << where;
        EXPECT_TRUE(Near(Part(d.gravity, part), Part(G, part), value ? g : g_lane, kRoundOffRelTol))
            << where;
        // C thetad + G is InverseDynamics at zero acceleration.
        EXPECT_TRUE(Near(Part(Vec3<T>(d.coriolis + d.gravity), part), Part(cqd_g, part),
                         value ? m * w2 + g : g_lane, kRoundOffRelTol))
            << where;
        EXPECT_TRUE(
            Near(Part(d.foot_H, part), Part(ForwardKinematics(l.leg, q), part), L, kRoundOffRelTol))
            << where;
        EXPECT_TRUE(Near(Part(d.J, part), Part(J, part), value ? L : l_lane, kRoundOffRelTol))
            << where;
        EXPECT_TRUE(Near(Part(d.foot_velocity_H, part), Part(Vec3<T>(J * qd), part),
                         value ? L * s.thetad.norm() : l_lane, kRoundOffRelTol))
            << where;
        EXPECT_TRUE(Near(Part(d.Jdot_thetadot, part), Part(Jdqd, part), value ? L * w2 : l_lane,
                         kRoundOffRelTol))
            << where;
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Passive dynamics: energy conservation.

struct PassiveState {
  Vector3d theta, thetad;
};

// thetadd = M^-1 (-C thetad - G), the unactuated, unloaded leg.
// `coriolis_scale` = 1 is the model; other values make a wrong model.
PassiveState PassiveRate(const LegModel& leg, const PassiveState& x, double coriolis_scale) {
  DynamicsTerms<double> d;
  EvaluateDynamics(leg, x.theta, x.thetad, &d);
  return {x.thetad, d.M.llt().solve(-coriolis_scale * d.coriolis - d.gravity)};
}

PassiveState Rk4Step(const LegModel& leg, const PassiveState& x, double dt, double cs) {
  auto add = [](const PassiveState& a, const PassiveState& k, double h) {
    return PassiveState{a.theta + h * k.theta, a.thetad + h * k.thetad};
  };
  const PassiveState k1 = PassiveRate(leg, x, cs);
  const PassiveState k2 = PassiveRate(leg, add(x, k1, 0.5 * dt), cs);
  const PassiveState k3 = PassiveRate(leg, add(x, k2, 0.5 * dt), cs);
  const PassiveState k4 = PassiveRate(leg, add(x, k3, dt), cs);
  return {x.theta + dt / 6.0 * (k1.theta + 2.0 * k2.theta + 2.0 * k3.theta + k4.theta),
          x.thetad + dt / 6.0 * (k1.thetad + 2.0 * k2.thetad + 2.0 * k3.thetad + k4.thetad)};
}

double TotalEnergy(const LegModel& leg, const PassiveState& x) {
  return KineticEnergy(leg, x.theta, x.thetad) + PotentialEnergy(leg, x.theta);
}

// max_t |E(t) - E(0)| / (T(0) + |P(0)|) over `duration_s` of RK4 steps of dt.
double RelativeEnergyDrift(const LegModel& leg, const PassiveState& x0, double dt,
                           double duration_s, double coriolis_scale = 1.0) {
  const double E0 = TotalEnergy(leg, x0);
  const double scale =
      KineticEnergy(leg, x0.theta, x0.thetad) + std::abs(PotentialEnergy(leg, x0.theta));
  PassiveState x = x0;
  double drift = 0.0;
  const int steps = static_cast<int>(std::lround(duration_s / dt));
  for (int i = 0; i < steps; ++i) {
    x = Rk4Step(leg, x, dt, coriolis_scale);
    drift = std::max(drift, std::abs(TotalEnergy(leg, x) - E0));
  }
  return drift / scale;
}

PassiveState RandomPassiveStart(unsigned seed) {
  StateSampler sampler(seed);
  const State s = sampler.Next();
  // Rates up to 4 rad/s plus the fall under gravity: the calf whips round at
  // up to ~35 rad/s within the second (seed 32), several swings in all.
  return {s.theta, s.thetad};
}

// RK4's energy error is its truncation error, O(dt^4) and growing with the
// peak joint rate w as ~(w dt)^4: with dt = 1e-4 s, measured over 1 s from
// the three starts below, relative to T0 + |P0|:
//   paper leg   5.2e-13, 9.1e-11, 4.0e-15   (peak rates 23, 35, 4 rad/s)
//   offset leg  3.4e-13, 7.3e-11, 4.0e-14
// (the 4e-15 is the round-off floor; halving dt divides the others by 16).
// 1e-9 bounds the worst by a factor 11; a 1% Coriolis error gives ~1e-2.
constexpr double kRk4EnergyDriftRelTol = 1e-9;
constexpr double kRk4Step_s = 1e-4;
constexpr double kPassiveDuration_s = 1.0;
const unsigned kPassiveSeeds[] = {31u, 32u, 33u};

TEST(PassiveLeg, Rk4ConservesTotalEnergy) {
  for (const NamedLeg& l : TestLegs()) {
    for (unsigned seed : kPassiveSeeds) {
      const PassiveState x0 = RandomPassiveStart(seed);
      const double drift = RelativeEnergyDrift(l.leg, x0, kRk4Step_s, kPassiveDuration_s);
      EXPECT_LT(drift, kRk4EnergyDriftRelTol)
          << l.name << " seed " << seed << " theta0 = [" << x0.theta.transpose() << "]";
      RecordProperty(l.name + "_seed" + std::to_string(seed) + "_relative_energy_drift",
                     std::to_string(drift));
      std::printf("  energy drift, %s leg, seed %u, dt %.0e s: %.2e of T0 + |P0|\n", l.name.c_str(),
                  seed, kRk4Step_s, drift);
    }
  }
}

TEST(PassiveLeg, EnergyDriftIsFourthOrderInStep) {
  // What drift there is comes from the integrator, not the model: an error in
  // C, M or G pumps energy at a rate that does not shrink with dt, while RK4's
  // drift falls 16-fold per halving. Checked on the starts whose drift at 2 dt
  // is well above the round-off floor (~1e-14); measured ratios 15.8-16.1.
  constexpr double kRoundOffFloor = 1e-12;
  constexpr double kMinRatio = 12.0, kMaxRatio = 20.0;  // 2^4 = 16, +-25%
  int checked = 0;
  for (const NamedLeg& l : TestLegs()) {
    for (unsigned seed : kPassiveSeeds) {
      const PassiveState x0 = RandomPassiveStart(seed);
      const double coarse = RelativeEnergyDrift(l.leg, x0, 2.0 * kRk4Step_s, kPassiveDuration_s);
      if (coarse < kRoundOffFloor) continue;
      const double fine = RelativeEnergyDrift(l.leg, x0, kRk4Step_s, kPassiveDuration_s);
      std::printf("  drift(2 dt) / drift(dt), %s leg, seed %u: %.2f\n", l.name.c_str(), seed,
                  coarse / fine);
      EXPECT_GT(coarse / fine, kMinRatio) << l.name << " seed " << seed;
      EXPECT_LT(coarse / fine, kMaxRatio) << l.name << " seed " << seed;
      ++checked;
    }
  }
  EXPECT_GE(checked, 2);  // not vacuous
}

TEST(PassiveLeg, EnergyCheckDetectsOnePercentCoriolisError) {
  // The energy test is only as good as its sensitivity: C scaled by 0.99
  // pumps energy at 0.01 thetad^T C thetad = 0.005 thetad^T Mdot thetad.
  for (const NamedLeg& l : TestLegs()) {
    const PassiveState x0 = RandomPassiveStart(31u);
    const double drift = RelativeEnergyDrift(l.leg, x0, kRk4Step_s, kPassiveDuration_s, 0.99);
    std::printf("  energy drift with 0.99 C, %s leg: %.2e\n", l.name.c_str(), drift);
    EXPECT_GT(drift, 1e3 * kRk4EnergyDriftRelTol) << l.name;
  }
}

}  // namespace
}  // namespace vic