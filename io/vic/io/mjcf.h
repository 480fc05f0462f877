#pragma once
// The leg as MJCF, MuJoCo's model file: the plant of a simulation written
// so that MuJoCo (its `simulate` viewer, or the MuJoCo engine of
// `vic simulate`) runs the same leg.
//
// The base (frame H) is the world frame: fixed, x forward, y left, z up,
// gravity 9.81 m/s^2 along -z (docs/theory.md section 1). One body per
// link, each with the link's frame (origin at its joint), its merged
// <inertial> (mass, centre of mass, full inertia tensor about the centre of
// mass) and one hinge joint; the foot point is the site "foot" and the
// centre of the sphere geom "foot" (the contact geometry). Joints have no
// damping, friction loss, stiffness or limits; their armature is the leg's
// (0 where the leg states none). The links' capsules are visual only
// (contype = conaffinity = 0).
//
// The inertia tensor is written as principal moments (diaginertia) and the
// rotation of its principal axes (quat); a principal moment below 1e-14
// kg m^2 (a slender rod's 0 about its axis, which MuJoCo refuses below
// 1e-15) is written as 1e-14. The compiler is told to infer nothing:
// inertiafromgeom="false" (the geoms carry no mass), boundmass =
// boundinertia = 0, balanceinertia off, settotalmass off, angle="radian",
// fusestatic off. docs/mujoco.md lists every setting and why.

#include <string>

#include "vic/leg_model.h"

namespace vic::io {

/// MuJoCo refuses a moving body with a principal moment of inertia below
/// mjMINVAL = 1e-15 kg m^2; a slender rod has 0 about its own axis. Moments
/// below this floor are given to MuJoCo as the floor: a change of M far
/// below the plant check's 1e-8 (M's entries are 1e-4 kg m^2 and more).
inline constexpr double kMujocoMinPrincipalMoment_kgm2 = 1e-14;

/// The ground of an MJCF model: a plane at `height_m` (frame H) under a
/// foot sphere of radius `foot_radius_m`, with MuJoCo's contact parameters.
struct MjcfGround {
  double height_m = -0.482;  ///< z of the ground our plant sees, m
  /// MuJoCo's solref: negative values are -stiffness (1/s^2) and -damping
  /// (1/s) of the contact's reference acceleration.
  double solref[2] = {-1.0, -1.0};
  /// MuJoCo's solimp (d0, dwidth, width in m, midpoint, power).
  double solimp[5] = {0.99, 0.99, 0.001, 0.5, 2.0};
};

struct MjcfOptions {
  std::string model_name;       ///< <mujoco model=...>; empty: the leg's name
  double timestep_s = 1e-4;     ///< <option timestep>
  bool rk4 = true;              ///< integrator RK4 (else MuJoCo's default Euler)
  double foot_radius_m = 0.01;  ///< radius of the foot sphere (contact geometry), m
  bool with_ground = false;     ///< add the ground plane `ground`
  MjcfGround ground;
  std::string comment;  ///< written as an XML comment at the top, if not empty
};

/// `leg` as an MJCF document. With a ground, the plane is at
/// ground.height_m - foot_radius_m, so that MuJoCo's contact distance
/// (sphere to plane) equals our penetration of the foot point; the contact
/// is frictionless (condim 1), as our ground's normal force.
std::string LegToMjcf(const LegModel& leg, const MjcfOptions& options = {});

/// Writes LegToMjcf(leg, options) to `path` atomically; throws InputError if
/// `path` exists and !overwrite.
void WriteMjcf(const std::string& path, const LegModel& leg, const MjcfOptions& options,
               bool overwrite);

}  // namespace vic::io
