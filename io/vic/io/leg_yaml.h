#pragma once
// The leg YAML file: a LegModel (docs/theory.md section 1-2) read and written in one place.
//
//   name: Unitree Go1 front-right leg
//   links:
//     hip:   {length_m: 0.08,  mass_kg: 0.591, com_m: [...], inertia_kgm2: [...]}
//     thigh: {length_m: 0.213, mass_kg: 0.92}       # com, inertia: slender rod
//     calf:
//       length_m: 0.213
//       mass_kg: 0.135862
//       com_m: [-0.006197, 0.001408, -0.116695]      # m, calf frame
//       inertia_kgm2: [ixx, ixy, ixz, iyy, iyz, izz]  # kg m^2, about the COM
//       attached_bodies:                            # rigidly fixed to the link
//         - {name: foot, mass_kg: 0.06, com_m: [0, 0, -0.213], inertia_kgm2: [...]}
//   torque_limit_Nm: [23.7, 23.7, 35.55]            # joints 1-3; omit for none
//   reference_posture_rad: [0, 0.9, -1.8]           # optional IK branch: the knee's
//                                                   # sign (default 0: theta3 > 0)
//
// Per link: length_m and mass_kg are required. com_m (m, in the link's own
// frame, origin at the joint that moves it) defaults to mid-length along
// the link; inertia_kgm2 (kg m^2, about the centre of mass, link frame) is
// 6 numbers [ixx, ixy, ixz, iyy, iyz, izz] as in a URDF, a 3x3 list of
// rows, or a mapping {ixx: ..., ...}, and defaults to the slender rod of
// docs/theory.md section 2. attached_bodies (optional) are further rigid bodies fixed to the
// link (a motor rotor, a foot: the fixed joints of a URDF); each needs
// mass_kg and com_m, inertia_kgm2 defaults to 0 (a point mass). They are
// merged into the link by the parallel-axis theorem, so the LegModel has
// one body per link; LegToYaml writes the merged body.
//
// Rotor inertia (optional, per joint 1-3): armature_kgm2: [a1, a2, a3], or
// gear_ratio: [n1, n2, n3] with rotor_inertia_kgm2: [J1, J2, J3] (a = n^2 J).
//
// A leg from a URDF instead (io/vic/io/urdf_leg.h), the path taken from
// this file's directory:
//
//   leg: {urdf: robots/go1/go1.urdf, foot_link: FL_foot,
//         contact_offset_m: [0, 0, -0.02],       # optional, foot link frame
//         gear_ratio: [6, 6, 9], rotor_inertia_kgm2: [1.1e-4, 1.1e-4, 1.1e-4],
//         reference_posture_rad: [0, 0.9, -1.8]} # optional IK branch
//
// Every key is checked: a misspelt one is an error, not a silent default.

#include <string>

#include "vic/io/yaml_util.h"
#include "vic/leg_model.h"

namespace vic::io {

/// Reads the leg file `path`. Throws InputError naming the file, the field
/// and what was expected, also when the leg fails LegModel::IsValid.
LegModel LoadLegYaml(const std::string& path);

/// A leg file: a URDF (`path` ends in .urdf; `foot_link` names its foot
/// link) or a leg YAML file (`foot_link` must be empty).
LegModel LoadLeg(const std::string& path, const std::string& foot_link);

/// Reads a leg from `node` (a whole leg file, or a leg written inline in a
/// scenario; field paths in errors are those of `node`).
LegModel ReadLeg(const YamlNode& node);

/// `leg` as YAML in the format ReadLeg reads. Numbers are written with the
/// fewest digits that read back exactly, so LoadLegYaml(write(leg)) == leg.
/// `comment`, if not empty, is written first as `#` lines.
std::string LegToYaml(const LegModel& leg, const std::string& comment = "");

/// Writes LegToYaml(leg) to `path`; throws InputError if `path`
/// exists and !overwrite.
void WriteLegYaml(const std::string& path, const LegModel& leg, bool overwrite,
                  const std::string& comment = "");

/// Link names as they appear in the file: hip, thigh, calf (links 1-3).
inline const char* const kLegLinkNames[3] = {"hip", "thigh", "calf"};

}  // namespace vic::io
