#pragma once
// Enclosures of the operational-space inertia M_e and its rate Mdot_e over a
// piece of the gait, for every motion of a tube around the desired one
// (docs/theory.md section 9, "Assumption 3 and Theorem 1 for all t"):
//
//  1. the desired foot position and velocity over the piece [t0, t1], by
//     Taylor's theorem about the midpoint with the gait's acceleration bound
//     (GaitAccelerationBound), widened by the tube;
//  2. every joint angle the leg's inverse-kinematics branch takes on that
//     position box, by Krawczyk's test on the forward kinematics (a box the
//     Krawczyk operator maps into itself holds the unique solution for every
//     target of the position box);
//  3. M(theta), J(theta) and their rates along every thetad = J^-1 qd of the
//     velocity box, in interval arithmetic with a tangent (interval.h),
//     through the leg's own templated kinematics (leg_dynamics_impl.h), and
//     M_e = J^-T M J^-1 with J^-1 enclosed by a preconditioned Neumann
//     series;
//  4. where the tube is most of the position box, the same on each of its
//     2 x 2 x 2 parts, joined.
//
// Example:
//
//   vic::InertiaEnclosure e;
//   if (vic::EncloseInertia(leg, gait, 0.10, 0.101, {0.02, 0.5}, &e)) {
//     // lambda_min(M_e(t)) <= lambda_min(e.me_mid) + ||e.me_rad||_F on [0.1, 0.101] s
//   }
//
// Common mistakes:
//  - The piece must lie within one gait cycle: in the `hold` stance mode the
//    desired x jumps at each cycle start.
//  - A failed enclosure (false) is not a violation: the box reached a
//    singular pose or the edge of the reach, or was too wide; split it.

#include <string>

#include "vic/gait.h"
#include "vic/leg_model.h"
#include "vic/types.h"

namespace vic {

/// The motions a certificate of Assumption 3 and Theorem 1 covers: at each
/// t, every foot position within radius_m (m) of the desired q_ed(t) with a
/// velocity within velocity_mps (m/s) of the desired qd_ed(t), both in the
/// Euclidean norm. {0, 0} is the desired motion alone.
struct Tube {
  double radius_m = 0.0;
  double velocity_mps = 0.0;
};

/// Entrywise enclosures: |M_e - me_mid| <= me_rad (kg) and |Mdot_e -
/// rate_mid| <= rate_rad (kg/s), for every t of the piece and every motion
/// of the tube. And bounds of the extreme eigenvalues that keep the
/// structure of M_e: lambda_min(M_e) <= lambda_min_hi and lambda_max(M_e) >=
/// lambda_max_lo (kg) for every such M_e. They bound v^T M_e v / v^T v for v
/// the eigenvectors of the centre pose's extreme eigenvalues (the desired
/// motion at the piece's midpoint), by the mean value theorem on the joint
/// box with the slopes of that scalar form, so they move with the
/// eigenvalue's own slope, far less than ||dM_e||.
struct InertiaEnclosure {
  Matrix3d me_mid, me_rad;
  Matrix3d rate_mid, rate_rad;
  double lambda_min_hi = 0.0, lambda_max_lo = 0.0;
};

/// |qdd_ed(t)| <= this, per axis, for every t (m/s^2): the cycloid's peak
/// accelerations in swing and in the stance return, slightly widened.
Vector3d GaitAccelerationBound(const GaitParameters& p);

/// Encloses M_e and Mdot_e over [t0, t1] (s, within one gait cycle) for the
/// tube. Returns false (with the reason in `why`, when not null) when the
/// piece's poses cannot be enclosed: out of reach, near a singular pose, or
/// too wide a box for Krawczyk's test.
bool EncloseInertia(const LegModel& leg, const CycloidGait& gait, double t0, double t1,
                    const Tube& tube, InertiaEnclosure* out, std::string* why);

}  // namespace vic
