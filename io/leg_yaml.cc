#include "vic/io/leg_yaml.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>

#include "vic/check.h"
#include "vic/io/input_error.h"
#include "vic/io/urdf_leg.h"
#include "vic/output/write_file.h"

namespace vic::io {
namespace {

// Accepted asymmetry of a 3x3 inertia list, relative to its norm: URDF
// figures carry 6-9 digits, so anything above this is a typing error.
constexpr double kInertiaSymmetryRelTol = 1e-9;
// Smallest eigenvalue accepted as >= 0, relative to the largest (round-off
// of a rod's exact zero along its axis).
constexpr double kInertiaPsdRelTol = 1e-12;
// Relative slack of the triangle inequality of principal moments, as
// LegModel::IsValid's (URDF figures carry 6 or more digits).
constexpr double kInertiaTriangleRelTol = 1e-6;

// Direction of each link in its own frame and the axis of its rod (docs/theory.md section 1).
const Vector3d kLinkDirection[3] = {-Vector3d::UnitY(), -Vector3d::UnitZ(), -Vector3d::UnitZ()};
constexpr int kRodAxis[3] = {1, 2, 2};

Matrix3d ReadInertia(const YamlNode& node) {
  Matrix3d I;
  if (node.IsMap()) {
    node.CheckKeys({"ixx", "ixy", "ixz", "iyy", "iyz", "izz"});
    const double xx = node.Required("ixx").Number("kg m^2"),
                 xy = node.Required("ixy").Number("kg m^2"),
                 xz = node.Required("ixz").Number("kg m^2"),
                 yy = node.Required("iyy").Number("kg m^2"),
                 yz = node.Required("iyz").Number("kg m^2"),
                 zz = node.Required("izz").Number("kg m^2");
    I << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  } else if (node.IsSequence() && node.node().size() == 6) {
    double v[6];
    const std::vector<YamlNode> e = node.Elements();
    for (int i = 0; i < 6; ++i) v[i] = e[i].Number("kg m^2");
    I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  } else if (node.IsSequence() && node.node().size() == 3) {
    I = node.Matrix3("kg m^2");
    if ((I - I.transpose()).norm() > kInertiaSymmetryRelTol * I.norm()) {
      node.Fail("expected a symmetric inertia tensor, got an asymmetric 3x3 matrix");
    }
    I = 0.5 * (I + I.transpose());
  } else {
    node.Fail(
        "expected an inertia tensor in kg m^2 about the centre of mass: 6 numbers "
        "[ixx, ixy, ixz, iyy, iyz, izz], a 3x3 list of rows or {ixx: ..., izz: ...}, got " +
        node.Describe());
  }
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Matrix3d>(I).eigenvalues();
  if (eig.minCoeff() < -kInertiaPsdRelTol * std::max(eig.maxCoeff(), 0.0)) {
    std::ostringstream m;
    m << "expected a positive semi-definite inertia tensor, got one with eigenvalue "
      << eig.minCoeff() << " kg m^2";
    node.Fail(m.str());
  }
  // The library's test (LegModel::IsValid) again, here for the line number.
  if (eig(0) + eig(1) < eig(2) * (1.0 - kInertiaTriangleRelTol)) {
    std::ostringstream m;
    m << "expected an inertia tensor a rigid body can have, with principal moments "
         "I_a + I_b >= I_c; got "
      << eig(0) << ", " << eig(1) << ", " << eig(2) << " kg m^2 (" << eig(0) << " + " << eig(1)
      << " < " << eig(2) << ")";
    node.Fail(m.str());
  }
  return I;
}

LinkInertia ReadLink(const YamlNode& node, int i, double* length_m) {
  node.CheckKeys({"length_m", "mass_kg", "com_m", "inertia_kgm2", "attached_bodies"});
  *length_m = node.Required("length_m").Positive("m");
  LinkInertia link;
  const YamlNode mass_node = node.Required("mass_kg");
  link.mass_kg = mass_node.Positive("kg");
  // The dynamics multiply masses by squared lengths: a value whose rod
  // inertia m L^2 / 12 overflows is out of range, whatever it means.
  if (!std::isfinite(link.mass_kg * *length_m * *length_m)) {
    node.Required("length_m")
        .Fail("length_m = " + FormatYamlNumber(*length_m) +
              " m with mass_kg = " + FormatYamlNumber(link.mass_kg) +
              " kg is out of range: the link's inertia m L^2 / 12 overflows a double");
  }
  const auto com = node.Optional("com_m");
  link.com_m = com ? com->Vector3("m") : Vector3d(0.5 * *length_m * kLinkDirection[i]);
  const auto inertia = node.Optional("inertia_kgm2");
  link.inertia_kgm2 =
      inertia ? ReadInertia(*inertia) : SlenderRodInertia(link.mass_kg, *length_m, kRodAxis[i]);
  if (const auto bodies = node.Optional("attached_bodies")) {
    for (const YamlNode& body : bodies->Elements()) {
      body.CheckKeys({"name", "mass_kg", "com_m", "inertia_kgm2"});
      if (const auto name = body.Optional("name")) name->String();
      const double m = body.Required("mass_kg").Positive("kg");
      const Vector3d c = body.Required("com_m").Vector3("m");
      const auto I = body.Optional("inertia_kgm2");
      LinkInertia attached;
      attached.mass_kg = m;
      attached.com_m = c;
      attached.inertia_kgm2 = I ? ReadInertia(*I) : Matrix3d::Zero().eval();
      MergeRigidBody(attached, &link);
    }
  }
  if (!link.inertia_kgm2.allFinite() || !link.com_m.allFinite()) {
    node.Fail(
        "out of range: the link's merged centre of mass or inertia overflows a double (check "
        "the magnitudes of mass_kg, com_m and inertia_kgm2 here)");
  }
  return link;
}

void WriteVector(std::ostream& out, const Vector3d& v) {
  out << "[" << FormatYamlNumber(v.x()) << ", " << FormatYamlNumber(v.y()) << ", "
      << FormatYamlNumber(v.z()) << "]";
}

// Per-joint rotor inertia: armature_kgm2 [3], or gear_ratio [3] with
// rotor_inertia_kgm2 [3] (armature = ratio^2 rotor inertia).
std::optional<std::array<double, 3>> ReadArmature(const YamlNode& node) {
  const auto armature = node.Optional("armature_kgm2");
  const auto ratio = node.Optional("gear_ratio");
  const auto rotor = node.Optional("rotor_inertia_kgm2");
  auto three = [](const YamlNode& n, const char* unit, bool positive) {
    std::array<double, 3> v{};
    const std::vector<YamlNode> e = n.Elements();
    if (e.size() != 3) {
      n.Fail(std::string("expected a list of 3 numbers (joints 1-3) in ") + unit + ", got " +
             n.Describe());
    }
    for (int i = 0; i < 3; ++i) v[i] = positive ? e[i].Positive(unit) : e[i].NonNegative(unit);
    return v;
  };
  if (armature) {
    if (ratio || rotor) {
      armature->Fail("give either armature_kgm2 or gear_ratio with rotor_inertia_kgm2, not both");
    }
    return three(*armature, "kg m^2", false);
  }
  if (!ratio && !rotor) return std::nullopt;
  if (!ratio) rotor->Fail("rotor_inertia_kgm2 needs gear_ratio (joints 1-3) beside it");
  if (!rotor) ratio->Fail("gear_ratio needs rotor_inertia_kgm2 (joints 1-3) beside it");
  const std::array<double, 3> n = three(*ratio, "", true), J = three(*rotor, "kg m^2", false);
  return std::array<double, 3>{n[0] * n[0] * J[0], n[1] * n[1] * J[1], n[2] * n[2] * J[2]};
}

// leg: {urdf: path, foot_link: name, ...}: a leg from a URDF, the path
// taken from the YAML file's directory.
LegModel ReadUrdfReference(const YamlNode& node) {
  node.CheckKeys({"name", "urdf", "foot_link", "contact_offset_m", "armature_kgm2", "gear_ratio",
                  "rotor_inertia_kgm2", "reference_posture_rad"});
  UrdfLegOptions options;
  const YamlNode urdf = node.Required("urdf");
  const std::string path = ResolveIncludePath(node.file(), urdf.String());
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    urdf.Fail("no such file " + path + " (a relative path is taken from this file's directory)");
  }
  options.foot_link = node.Required("foot_link").String();
  if (const auto offset = node.Optional("contact_offset_m")) {
    options.contact_offset_m = offset->Vector3("m");
  }
  if (const auto armature = ReadArmature(node)) options.armature_kgm2 = *armature;
  if (const auto ref = node.Optional("reference_posture_rad")) {
    options.reference_posture_rad = ref->Vector3("rad");
  }
  LegModel leg = LoadUrdfLeg(path, options);
  if (const auto name = node.Optional("name")) leg.name = name->String();
  return leg;
}

}  // namespace

LegModel ReadLeg(const YamlNode& node) {
  if (node.IsMap() && node.Has("urdf")) return ReadUrdfReference(node);
  node.CheckKeys({"name", "links", "torque_limit_Nm", "armature_kgm2", "gear_ratio",
                  "rotor_inertia_kgm2", "reference_posture_rad"});
  LegModel leg;
  if (const auto name = node.Optional("name")) {
    leg.name = name->Name();
  } else if (!node.file().empty() && node.path().empty()) {
    leg.name = std::filesystem::path(node.file()).stem().string();
  }
  const YamlNode links = node.Required("links");
  links.CheckKeys({kLegLinkNames[0], kLegLinkNames[1], kLegLinkNames[2]});
  std::array<double, 3> length_m{};
  std::array<LinkInertia, 3> link;
  for (int i = 0; i < 3; ++i) {
    link[i] = ReadLink(links.Required(kLegLinkNames[i]), i, &length_m[i]);
  }
  const std::string name = leg.name;
  leg = PaperChainLeg(length_m);
  leg.name = name;
  leg.link = link;
  if (const auto limits = node.Optional("torque_limit_Nm")) {
    if (!limits->IsSequence() || limits->node().size() != 3) {
      limits->Fail(
          "expected a list of 3 joint torque limits > 0 in N m (hip roll, hip pitch, "
          "knee; .inf for none), got " +
          limits->Describe());
    }
    const std::vector<YamlNode> e = limits->Elements();
    for (int i = 0; i < 3; ++i) leg.torque_limit_Nm[i] = e[i].PositiveOrInfinity("N m");
  }
  if (const auto armature = ReadArmature(node)) {
    for (int i = 0; i < 3; ++i) leg.joint[i].armature_kgm2 = (*armature)[i];
  }
  if (const auto ref = node.Optional("reference_posture_rad")) {
    leg.reference_posture_rad = ref->Vector3("rad");
  }
  std::string why;
  if (!leg.IsValid(&why)) throw InputError(node.file(), node.path(), why);
  return leg;
}

LegModel LoadLegYaml(const std::string& path) { return ReadLeg(YamlNode::LoadFile(path)); }

LegModel LoadLeg(const std::string& path, const std::string& foot_link) {
  const bool is_urdf = std::filesystem::path(path).extension() == ".urdf";
  if (!is_urdf) {
    if (!foot_link.empty()) {
      throw InputError(path, "", "a foot link is given, but this is not a .urdf file");
    }
    return LoadLegYaml(path);
  }
  UrdfLegOptions options;
  options.foot_link = foot_link;
  return LoadUrdfLeg(path, options);
}

std::string LegToYaml(const LegModel& leg, const std::string& comment) {
  std::ostringstream out;
  if (!comment.empty()) {
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  }
  // Quoted so that any name (a colon, a leading '#') reads back as text.
  std::string name;
  for (char c : leg.name)
    name += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  out << "name: \"" << name << "\"\n";
  out << "links:\n";
  VIC_DEMAND(leg.chain.paper, "LegToYaml writes the paper's chain only (leg '" + leg.name + "')");
  for (int i = 0; i < 3; ++i) {
    const LinkInertia& b = leg.link[i];
    const Matrix3d& I = b.inertia_kgm2;
    out << "  " << kLegLinkNames[i] << ":\n"
        << "    length_m: " << FormatYamlNumber(leg.chain.segment_length_m[i]) << "\n"
        << "    mass_kg: " << FormatYamlNumber(b.mass_kg) << "\n"
        << "    com_m: ";
    WriteVector(out, b.com_m);
    out << "\n    inertia_kgm2: [" << FormatYamlNumber(I(0, 0)) << ", " << FormatYamlNumber(I(0, 1))
        << ", " << FormatYamlNumber(I(0, 2)) << ", " << FormatYamlNumber(I(1, 1)) << ", "
        << FormatYamlNumber(I(1, 2)) << ", " << FormatYamlNumber(I(2, 2))
        << "]  # ixx, ixy, ixz, iyy, iyz, izz\n";
  }
  bool any_limit = false;
  for (double l : leg.torque_limit_Nm) any_limit = any_limit || std::isfinite(l);
  if (any_limit) {
    out << "torque_limit_Nm: [" << FormatYamlNumber(leg.torque_limit_Nm[0]) << ", "
        << FormatYamlNumber(leg.torque_limit_Nm[1]) << ", "
        << FormatYamlNumber(leg.torque_limit_Nm[2]) << "]\n";
  }
  if (leg.reference_posture_rad != Vector3d::Zero()) {
    out << "reference_posture_rad: ";
    WriteVector(out, leg.reference_posture_rad);
    out << "  # the inverse kinematics' branch (the knee's sign)\n";
  }
  return out.str();
}

void WriteLegYaml(const std::string& path, const LegModel& leg, bool overwrite,
                  const std::string& comment) {
  output::WriteFile(path, LegToYaml(leg, comment), overwrite);
}

}  // namespace vic::io
