#pragma once
// A URDF's <inertial> elements in principal axes, computed here in double
// precision before MuJoCo reads the file. MuJoCo 2.2.2 stores every body's
// inertia as principal moments and axes; given a full tensor (ixy, ixz,
// iyz not all 0) it decomposes it itself and keeps the tensor only to
// about 1e-6 relative. Given principal moments already (off-diagonals 0)
// it has nothing to decompose. A principal moment below MuJoCo's floor
// (a slender rod's 0 about its axis) is given as the floor, as the MJCF
// writer does (io/mjcf.h). docs/mujoco.md says why and what is kept.

#include <string>
#include <vector>

#include "vic/types.h"

namespace vic::mujoco {

/// One <inertial> element as the URDF writes it: the origin of the
/// inertial frame in the link frame (xyz in m, rpy in rad: R = Rz(yaw)
/// Ry(pitch) Rx(roll)), the mass (kg) and the tensor about the centre of
/// mass in the inertial frame (kg m^2).
struct UrdfInertial {
  Vector3d xyz_m = Vector3d::Zero();
  Vector3d rpy_rad = Vector3d::Zero();
  double mass_kg = 0.0;
  Matrix3d inertia_kgm2 = Matrix3d::Zero();
  /// The tensor in the link frame: R I R^T.
  Matrix3d InLinkFrame() const;
};

/// Every <inertial> of `urdf`, in document order. Throws io::InputError
/// naming `source` and the element for an <inertial> without <mass> or
/// <inertia>, or a number that does not parse.
std::vector<UrdfInertial> ReadUrdfInertials(const std::string& urdf, const std::string& source);

/// `urdf` with every <inertial> whose tensor has an off-diagonal element
/// rewritten in principal axes: ixx <= iyy <= izz the principal moments,
/// ixy = ixz = iyz = 0, the origin's rpy the rotation R V (R the original
/// rotation, V the eigenvectors; each with its largest component positive,
/// the last one flipped if needed so that V is a proper rotation). The
/// tensor in the link frame, the mass and the centre of mass are unchanged
/// (to round-off); everything else in the document is kept as it is.
std::string UrdfInPrincipalAxes(const std::string& urdf, const std::string& source);

}  // namespace vic::mujoco
