#include "vic/io/urdf_leg.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "vic/format_number.h"
#include "vic/io/input_error.h"
#include "vic/io/sha256.h"

namespace vic::io {
namespace {

// The pose of a child frame in its parent's: x_parent = R x_child + p.
struct Pose {
  Matrix3d R = Matrix3d::Identity();
  Vector3d p = Vector3d::Zero();
};

Pose Compose(const Pose& a, const Pose& b) { return {a.R * b.R, a.p + a.R * b.p}; }

Pose FromUrdf(const urdf::Pose& u) {
  Pose out;
  const urdf::Rotation& q = u.rotation;
  out.R = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  // An identity rotation stays exactly identity (the paper chain's test).
  if (q.x == 0.0 && q.y == 0.0 && q.z == 0.0) out.R.setIdentity();
  out.p = Vector3d(u.position.x, u.position.y, u.position.z);
  return out;
}

// Fixed-axis roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll) (URDF's).
Vector3d RotationToRpy(const Matrix3d& R) {
  if (R.isIdentity(0.0)) return Vector3d::Zero();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  if (std::abs(R(2, 0)) > 1.0 - 1e-12) {  // gimbal lock: roll and yaw share an axis
    return Vector3d(0.0, pitch, std::atan2(-R(0, 1), R(1, 1)));
  }
  return Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

std::string JointTypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "of unknown type";
  }
}

bool Moves(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS;
}

// liburdfdom reports why it rejects a file through console_bridge; this
// keeps the messages for the error instead of printing them.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      text_ += (text_.empty() ? "" : "; ") + text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

class Reader {
 public:
  Reader(std::string file, const UrdfLegOptions& options, UrdfLegReport* report)
      : file_(std::move(file)), options_(options), report_(report) {}

  LegModel Read(const std::string& xml) {
    urdf::ModelInterfaceSharedPtr model;
    std::string why;
    {
      CapturedLog log;
      try {
        model = urdf::parseURDF(xml);
      } catch (const std::exception& e) {
        why = e.what();
      }
      if (why.empty()) why = log.text();
    }
    if (!model) {
      Fail("", "malformed URDF: liburdfdom could not read it" +
                   (why.empty() ? std::string() : " (" + why + ")"));
    }
    report_->robot_name = model->getName();
    report_->foot_link = options_.foot_link;
    if (options_.foot_link.empty()) Fail("", "no foot link given (the URDF link of the foot)");
    urdf::LinkConstSharedPtr foot = model->getLink(options_.foot_link);
    if (!foot) {
      std::vector<urdf::LinkSharedPtr> links;
      model->getLinks(links);
      std::string names;
      for (const auto& l : links) names += (names.empty() ? "" : ", ") + l->name;
      Fail("link '" + options_.foot_link + "'",
           "no such link in robot '" + model->getName() + "'; expected one of: " + names);
    }
    ReadBody(*model->getRoot());
    return Build(*foot);
  }

 private:
  // The root link and its fixed subtree; the moving joints off it.
  void ReadBody(const urdf::Link& root) {
    report_->body_link = root.name;
    std::vector<const urdf::Link*> stack{&root};
    while (!stack.empty()) {
      const urdf::Link* l = stack.back();
      stack.pop_back();
      if (l->inertial) report_->body_mass_kg += l->inertial->mass;
      for (const auto& j : l->child_joints) {
        if (j->type != urdf::Joint::FIXED) {
          ++report_->legs;
          continue;
        }
        for (const auto& c : l->child_links)
          if (c->name == j->child_link_name) stack.push_back(c.get());
      }
    }
  }

  [[noreturn]] void Fail(const std::string& element, const std::string& message) const {
    throw InputError(file_, element, message);
  }

  LegModel Build(const urdf::Link& foot) {
    // Up from the foot: the moving joints (nearest the foot first) and, for
    // each, the pose in its child link's frame of the frame below it (the
    // next moving joint's frame, or the foot link's). `acc` is the pose of
    // that lower frame in the link the walk has reached.
    std::vector<urdf::JointConstSharedPtr> moving;
    std::vector<Pose> below;
    Pose acc;
    for (const urdf::Link* link = &foot; link->parent_joint;) {
      const urdf::Joint& j = *link->parent_joint;
      if (Moves(j)) {
        moving.push_back(link->parent_joint);
        below.push_back(acc);
        acc = FromUrdf(j.parent_to_joint_origin_transform);
      } else if (j.type == urdf::Joint::FIXED) {
        acc = Compose(FromUrdf(j.parent_to_joint_origin_transform), acc);
      } else {
        Fail("joint '" + j.name + "'",
             "the joint is " + JointTypeName(j.type) + " on the chain from the foot link '" +
                 foot.name + "' to the root; expected revolute, continuous or fixed joints only");
      }
      const urdf::LinkSharedPtr parent = link->getParent();
      if (!parent) break;
      link = parent.get();
    }
    if (moving.size() != 3) {
      std::string names;
      for (auto it = moving.rbegin(); it != moving.rend(); ++it)
        names += (names.empty() ? "" : ", ") + (*it)->name;
      Fail("link '" + foot.name + "'",
           "the chain from the foot link to the root has " + std::to_string(moving.size()) +
               " revolute/continuous joints" + (names.empty() ? "" : " (" + names + ")") +
               "; expected exactly 3 (hip roll, hip pitch, knee)");
    }
    std::reverse(moving.begin(), moving.end());
    // Now joint 1 first: below[i] is joint i+1's frame (the foot for i = 2)
    // in link i's.
    std::reverse(below.begin(), below.end());
    LegModel leg;
    leg.name = report_->robot_name + " " + foot.name;
    const urdf::Joint& first = *moving[0];
    leg.frame_name = first.parent_link_name;
    for (int i = 0; i < 3; ++i) {
      const urdf::Joint& j = *moving[i];
      JointModel& jm = leg.joint[i];
      jm.name = j.name;
      if (i == 0) {
        const Pose origin = FromUrdf(j.parent_to_joint_origin_transform);
        leg.frame_offset_m = origin.p;
        jm.origin_rpy_rad = RotationToRpy(origin.R);
      } else {
        // Joint i's frame in link i-1's: the fixed joints between them
        // (below[i - 1] is the pose of joint i's frame in link i-1's).
        jm.origin_xyz_m = below[i - 1].p;
        jm.origin_rpy_rad = RotationToRpy(below[i - 1].R);
      }
      const Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
      if (!(axis.allFinite() && axis.norm() > 0.0)) {
        Fail("joint '" + j.name + "'", "axis xyz = \"" + FormatNumber(axis.x()) + " " +
                                           FormatNumber(axis.y()) + " " + FormatNumber(axis.z()) +
                                           "\", expected a non-zero direction");
      }
      jm.axis = axis.normalized();
      jm.armature_kgm2 = options_.armature_kgm2[i];
      ReadLimits(j, i, &leg);
      report_->link_names[i] = j.child_link_name;
    }
    const Pose& foot_pose = below[2];
    leg.foot_m = foot_pose.p + foot_pose.R * options_.contact_offset_m;
    UpdateChainShape(&leg);
    for (int i = 0; i < 3; ++i) {
      const urdf::Joint* next = i < 2 ? moving[i + 1].get() : nullptr;
      MergeLink(*model_link(moving[i]->child_link_name, foot), next, i, &leg.link[i]);
    }
    leg.reference_posture_rad = ReferencePosture(leg);
    std::string why;
    if (!leg.IsValid(&why)) {
      Fail("link '" + foot.name + "'", "the leg this URDF describes is not usable: " + why);
    }
    return leg;
  }

  const urdf::Link* model_link(const std::string& name, const urdf::Link& foot) const {
    // Walk up from the foot: every moving link is on that path.
    for (const urdf::Link* l = &foot; l; l = l->getParent().get()) {
      if (l->name == name) return l;
    }
    Fail("link '" + name + "'", "internal: not on the chain");
  }

  void ReadLimits(const urdf::Joint& j, int i, LegModel* leg) {
    report_->effort_Nm[i] = std::numeric_limits<double>::quiet_NaN();
    if (!j.limits) return;
    const urdf::JointLimits& lim = *j.limits;
    report_->effort_Nm[i] = lim.effort;
    if (!(lim.effort > 0.0) || lim.effort >= kPlaceholderEffort_Nm) {
      report_->notes.push_back("joint '" + j.name + "': <limit effort=\"" +
                               FormatNumber(lim.effort) +
                               "\"> is a placeholder, not a torque limit; the joint gets none");
    } else {
      leg->torque_limit_Nm[i] = lim.effort;
    }
    // A continuous joint's <limit> carries effort and velocity only: URDF
    // ignores its lower and upper.
    if (j.type == urdf::Joint::CONTINUOUS) return;
    const bool placeholder = !(lim.lower < lim.upper) ||
                             std::abs(lim.lower) >= kPlaceholderPosition_rad ||
                             std::abs(lim.upper) >= kPlaceholderPosition_rad;
    if (placeholder) {
      report_->notes.push_back("joint '" + j.name + "': <limit lower=\"" + FormatNumber(lim.lower) +
                               "\" upper=\"" + FormatNumber(lim.upper) +
                               "\"> is a placeholder, not a range; the joint gets none");
    } else {
      leg->joint[i].lower_rad = lim.lower;
      leg->joint[i].upper_rad = lim.upper;
    }
  }

  // The zero pose moved inside the limits, or the user's.
  Vector3d ReferencePosture(const LegModel& leg) const {
    if (options_.reference_posture_rad) return *options_.reference_posture_rad;
    Vector3d q = Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
      q[i] = std::clamp(0.0, leg.joint[i].lower_rad, leg.joint[i].upper_rad);
    return q;
  }

  // One URDF link's body in the frame `pose` maps it into.
  LinkInertia BodyOf(const urdf::Link& l, const Pose& pose) const {
    LinkInertia b;
    if (!l.inertial) return b;
    const urdf::Inertial& in = *l.inertial;
    LinkInertia own;
    own.mass_kg = in.mass;
    own.inertia_kgm2 << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    std::string why;
    if (!IsPhysicalBody(own, &why)) {
      Fail("link '" + l.name + "'", "<inertial> " + why + " (in the <inertia> attributes)");
    }
    const Pose at = Compose(pose, FromUrdf(in.origin));
    b.mass_kg = in.mass;
    b.com_m = at.p;
    b.inertia_kgm2 = at.R * own.inertia_kgm2 * at.R.transpose();
    return b;
  }

  // Link i: the moving link and every link under it through fixed joints,
  // stopping at `next` (joint i + 1, which starts link i + 1).
  void MergeLink(const urdf::Link& top, const urdf::Joint* next, int i, LinkInertia* out) {
    std::vector<UrdfBody>& bodies = report_->bodies[i];
    struct Item {
      const urdf::Link* link;
      Pose pose;
    };
    std::vector<Item> stack{{&top, Pose()}};
    while (!stack.empty()) {
      const Item item = stack.back();
      stack.pop_back();
      MergeRigidBody(BodyOf(*item.link, item.pose), out);
      bodies.push_back({item.link->name, item.link->inertial ? item.link->inertial->mass : 0.0,
                        static_cast<bool>(item.link->inertial)});
      const auto& joints = item.link->child_joints;
      const auto& links = item.link->child_links;
      for (std::size_t k = 0; k < joints.size(); ++k) {
        const urdf::Joint& j = *joints[k];
        if (next && j.name == next->name) continue;
        if (j.type != urdf::Joint::FIXED) {
          Fail("joint '" + j.name + "'",
               "a " + JointTypeName(j.type) + " joint hangs off the leg's link '" +
                   item.link->name +
                   "' outside the chain to the foot; expected only fixed bodies there (the leg "
                   "model has three joints)");
        }
        const urdf::Link* child = nullptr;
        for (const auto& l : links)
          if (l->name == j.child_link_name) child = l.get();
        if (child) {
          stack.push_back(
              {child, Compose(item.pose, FromUrdf(j.parent_to_joint_origin_transform))});
        }
      }
    }
    std::string why;
    if (!IsPhysicalBody(*out, &why)) {
      Fail("link '" + top.name + "'",
           "the body merged from it and its fixed children is "
           "impossible: " +
               why);
    }
  }

  std::string file_;
  const UrdfLegOptions& options_;
  UrdfLegReport* report_;
};

}  // namespace

LegModel ReadUrdfLeg(const std::string& xml, const std::string& file, const UrdfLegOptions& options,
                     UrdfLegReport* report) {
  UrdfLegReport local;
  return Reader(file, options, report ? report : &local).Read(xml);
}

LegModel LoadUrdfLeg(const std::string& path, const UrdfLegOptions& options,
                     UrdfLegReport* report) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  LegModel leg = ReadUrdfLeg(text.str(), path, options, report);
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  leg.source.urdf_path = ec ? path : absolute.lexically_normal().string();
  leg.source.urdf_sha256 = Sha256Hex(text.str());
  leg.source.foot_link = options.foot_link;
  return leg;
}

}  // namespace vic::io
