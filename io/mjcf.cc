#include "vic/io/mjcf.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <sstream>

#include "vic/format_number.h"
#include "vic/io/xml_escape.h"
#include "vic/output/write_file.h"

namespace vic::io {
namespace {

// Numbers with the digits that read back as the same double.
std::string N(double v) { return FormatExact(v == 0.0 ? 0.0 : v); }  // no "-0"

std::string Vec(const Vector3d& v) { return N(v[0]) + " " + N(v[1]) + " " + N(v[2]); }

// XML attribute text: the five characters XML reserves, escaped.

// A comment may not contain "--".
std::string CommentText(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += c;
  }
  return out;
}

// Where each joint sits in its parent's frame at theta = 0 (position and
// orientation, the URDF joint origin), its axis in its own link's frame, and
// the foot point in the last link's frame (docs/theory.md section 1).
struct Chain {
  Vector3d joint_origin[3];
  Eigen::Quaterniond joint_rotation[3];
  bool rotated[3];  // false: the joint frame has its parent's axes (no quat written)
  Vector3d axis[3];
  Vector3d link_end[3];  // the end of each link's visual capsule
  Vector3d foot;
};

// URDF fixed-axis roll-pitch-yaw as a quaternion: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Quaterniond RpyQuaternion(const Vector3d& rpy) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy[2], Vector3d::UnitZ())) *
         Eigen::Quaterniond(Eigen::AngleAxisd(rpy[1], Vector3d::UnitY())) *
         Eigen::Quaterniond(Eigen::AngleAxisd(rpy[0], Vector3d::UnitX()));
}

Chain ChainOf(const LegModel& leg) {
  Chain c;
  for (int i = 0; i < 3; ++i) {
    const JointModel& j = leg.joint[i];
    c.joint_origin[i] = j.origin_xyz_m;
    c.rotated[i] = !(j.origin_rpy_rad.array() == 0.0).all();
    c.joint_rotation[i] = RpyQuaternion(j.origin_rpy_rad).normalized();
    c.axis[i] = j.axis;
  }
  c.foot = leg.foot_m;
  c.link_end[0] = c.joint_origin[1];
  c.link_end[1] = c.joint_origin[2];
  c.link_end[2] = c.foot;
  return c;
}

std::string Quat(const Eigen::Quaterniond& q) {
  return N(q.w()) + " " + N(q.x()) + " " + N(q.y()) + " " + N(q.z());
}

// The inertia tensor as MuJoCo stores it: principal moments (kg m^2) and
// the rotation of the principal axes in the link frame. A diagonal tensor
// keeps the link's axes (no round-off).
struct PrincipalInertia {
  Vector3d moments;
  Eigen::Quaterniond frame = Eigen::Quaterniond::Identity();
};

PrincipalInertia PrincipalOf(const Matrix3d& I) {
  PrincipalInertia p;
  const bool diagonal = I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 2) == 0.0;
  if (diagonal) {
    p.moments = I.diagonal();
  } else {
    const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(I);
    Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
    p.moments = eig.eigenvalues();
    p.frame = Eigen::Quaterniond(axes).normalized();
  }
  for (int k = 0; k < 3; ++k) p.moments[k] = std::max(p.moments[k], kMujocoMinPrincipalMoment_kgm2);
  return p;
}

const char* const kBodyNames[3] = {"hip", "thigh", "calf"};
const char* const kJointNames[3] = {"theta1", "theta2", "theta3"};

void WriteBody(std::ostream& o, const LegModel& leg, const Chain& c, const MjcfOptions& opt, int i,
               const std::string& indent) {
  const LinkInertia& b = leg.link[i];
  o << indent << "<body name=\"" << kBodyNames[i] << "\" pos=\"" << Vec(c.joint_origin[i]) << "\"";
  if (c.rotated[i]) o << " quat=\"" << Quat(c.joint_rotation[i]) << "\"";
  o << ">\n";
  const std::string in = indent + "  ";
  o << in << "<joint name=\"" << kJointNames[i] << "\" type=\"hinge\" pos=\"0 0 0\" axis=\""
    << Vec(c.axis[i])
    << "\" limited=\"false\" damping=\"0\" frictionloss=\"0\" stiffness=\"0\" armature=\""
    << N(leg.joint[i].armature_kgm2) << "\"/>\n";
  const PrincipalInertia p = PrincipalOf(b.inertia_kgm2);
  o << in << "<inertial pos=\"" << Vec(b.com_m) << "\" mass=\"" << N(b.mass_kg) << "\" quat=\""
    << Quat(p.frame) << "\" diaginertia=\"" << Vec(p.moments) << "\"/>\n";
  // A link whose next joint sits at its own origin has no length: a sphere.
  o << in << "<geom name=\"" << kBodyNames[i] << "\" ";
  if (c.link_end[i].norm() > 0.0) {
    o << "type=\"capsule\" fromto=\"0 0 0 " << Vec(c.link_end[i]) << "\"";
  } else {
    o << "type=\"sphere\"";
  }
  o << " size=\"" << N(0.5 * opt.foot_radius_m)
    << "\" contype=\"0\" conaffinity=\"0\" group=\"1\" rgba=\"0.6 0.6 0.7 1\"/>\n";
  if (i < 2) {
    WriteBody(o, leg, c, opt, i + 1, in);
  } else {
    o << in << "<site name=\"foot\" pos=\"" << Vec(c.foot) << "\" size=\""
      << N(0.5 * opt.foot_radius_m) << "\"/>\n";
    o << in << "<geom name=\"foot\" type=\"sphere\" pos=\"" << Vec(c.foot) << "\" size=\""
      << N(opt.foot_radius_m) << "\" contype=\"1\" conaffinity=\"0\" condim=\"1\"";
    if (opt.with_ground) {
      o << " solref=\"" << N(opt.ground.solref[0]) << " " << N(opt.ground.solref[1])
        << "\" solimp=\"" << N(opt.ground.solimp[0]);
      for (int k = 1; k < 5; ++k) o << " " << N(opt.ground.solimp[k]);
      o << "\"";
    }
    o << " rgba=\"0.9 0.4 0.2 1\"/>\n";
  }
  o << indent << "</body>\n";
}

}  // namespace

std::string LegToMjcf(const LegModel& leg, const MjcfOptions& opt) {
  std::ostringstream o;
  const Chain c = ChainOf(leg);
  o << "<mujoco model=\"" << XmlEscape(opt.model_name.empty() ? leg.name : opt.model_name)
    << "\">\n";
  if (!opt.comment.empty()) o << "  <!-- " << CommentText(opt.comment) << " -->\n";
  // Nothing inferred: masses and inertias are the <inertial> elements' only.
  o << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" "
       "boundinertia=\"0\" balanceinertia=\"false\" settotalmass=\"-1\" fusestatic=\"false\"/>\n";
  o << "  <option timestep=\"" << N(opt.timestep_s) << "\" integrator=\""
    << (opt.rk4 ? "RK4" : "Euler") << "\" gravity=\"0 0 " << N(-kGravity_m_per_s2) << "\"/>\n";
  o << "  <worldbody>\n";
  if (opt.with_ground) {
    // Lowered by the foot's radius: sphere-to-plane distance = our penetration.
    const MjcfGround& g = opt.ground;
    o << "    <geom name=\"ground\" type=\"plane\" pos=\"0 0 " << N(g.height_m - opt.foot_radius_m)
      << "\" size=\"1 1 0.1\" contype=\"0\" "
      << "conaffinity=\"1\" condim=\"1\" solref=\"" << N(g.solref[0]) << " " << N(g.solref[1])
      << "\" solimp=\"" << N(g.solimp[0]);
    for (int k = 1; k < 5; ++k) o << " " << N(g.solimp[k]);
    o << "\" rgba=\"0.5 0.7 0.5 1\"/>\n";
  }
  WriteBody(o, leg, c, opt, 0, "    ");
  o << "  </worldbody>\n</mujoco>\n";
  return o.str();
}

void WriteMjcf(const std::string& path, const LegModel& leg, const MjcfOptions& options,
               bool overwrite) {
  output::WriteFile(path, LegToMjcf(leg, options), overwrite);
}

}  // namespace vic::io
