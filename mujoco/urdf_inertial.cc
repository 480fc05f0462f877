#include "vic/mujoco/urdf_inertial.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "vic/io/input_error.h"
#include "vic/io/mjcf.h"

namespace vic::mujoco {
namespace {

// A tag of the document: [begin, end) from '<' to past '>'.
struct Tag {
  size_t begin = std::string::npos;
  size_t end = std::string::npos;
  bool found() const { return begin != std::string::npos; }
};

// The first tag <name ...> (or <name/>) in [from, to).
Tag FindTag(const std::string& text, const std::string& name, size_t from, size_t to) {
  const std::string open = "<" + name;
  for (size_t p = text.find(open, from); p != std::string::npos && p < to;
       p = text.find(open, p + 1)) {
    const char next = p + open.size() < text.size() ? text[p + open.size()] : '\0';
    if (!(std::isspace(static_cast<unsigned char>(next)) || next == '/' || next == '>')) continue;
    char quote = '\0';
    for (size_t q = p + open.size(); q < text.size(); ++q) {
      const char c = text[q];
      if (quote != '\0') {
        if (c == quote) quote = '\0';
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        return Tag{p, q + 1};
      }
    }
    break;
  }
  return Tag{};
}

// The value of attribute `name` in the tag text, or false without one.
bool Attribute(const std::string& tag, const std::string& name, std::string* value) {
  for (size_t p = tag.find(name); p != std::string::npos; p = tag.find(name, p + 1)) {
    if (p == 0 || !std::isspace(static_cast<unsigned char>(tag[p - 1]))) continue;
    size_t q = p + name.size();
    while (q < tag.size() && std::isspace(static_cast<unsigned char>(tag[q]))) ++q;
    if (q >= tag.size() || tag[q] != '=') continue;
    ++q;
    while (q < tag.size() && std::isspace(static_cast<unsigned char>(tag[q]))) ++q;
    if (q >= tag.size() || (tag[q] != '"' && tag[q] != '\'')) return false;
    const size_t close = tag.find(tag[q], q + 1);
    if (close == std::string::npos) return false;
    *value = tag.substr(q + 1, close - q - 1);
    return true;
  }
  return false;
}

// `count` numbers from the attribute's text; throws naming the field.
void Numbers(const std::string& text, int count, double* out, const std::string& source,
             const std::string& field) {
  const char* p = text.c_str();
  for (int i = 0; i < count; ++i) {
    char* end = nullptr;
    out[i] = std::strtod(p, &end);
    if (end == p || !std::isfinite(out[i])) {
      throw io::InputError(
          source, field,
          "expected " + std::to_string(count) + " finite numbers, got '" + text + "'");
    }
    p = end;
  }
  while (std::isspace(static_cast<unsigned char>(*p))) ++p;
  if (*p != '\0') {
    throw io::InputError(source, field,
                         "expected " + std::to_string(count) + " numbers, got '" + text + "'");
  }
}

double Required(const std::string& tag, const std::string& name, const std::string& source,
                const std::string& field) {
  std::string text;
  if (!Attribute(tag, name, &text)) {
    throw io::InputError(source, field, "expected the attribute " + name);
  }
  double v = 0.0;
  Numbers(text, 1, &v, source, field + " " + name);
  return v;
}

Matrix3d Rotation(const Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Vector3d::UnitX()))
      .toRotationMatrix();
}

// rpy with Rotation(rpy) = R (pitch in [-pi/2, pi/2]; roll 0 at gimbal lock).
Vector3d Rpy(const Matrix3d& R) {
  const double c = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), c);
  if (c < 1e-12) return Vector3d(0.0, pitch, std::atan2(-R(0, 1), R(1, 1)));
  return Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

// An <inertial> element's parts: the element, its <origin> and <inertia>.
struct InertialElement {
  size_t begin = 0, end = 0;
  Tag open, origin, inertia;
  UrdfInertial value;
};

std::vector<InertialElement> Elements(const std::string& urdf, const std::string& source) {
  std::vector<InertialElement> out;
  size_t from = 0;
  for (Tag t = FindTag(urdf, "inertial", 0, urdf.size()); t.found();
       t = FindTag(urdf, "inertial", from, urdf.size())) {
    const std::string field = "inertial " + std::to_string(out.size() + 1);
    const size_t close = urdf.find("</inertial>", t.end);
    if (urdf[t.end - 2] == '/' || close == std::string::npos) {
      throw io::InputError(source, field, "expected <inertial> with <mass> and <inertia> inside");
    }
    InertialElement e;
    e.begin = t.begin;
    e.end = close + std::string("</inertial>").size();
    e.open = t;
    e.origin = FindTag(urdf, "origin", t.end, close);
    const Tag mass = FindTag(urdf, "mass", t.end, close);
    e.inertia = FindTag(urdf, "inertia", t.end, close);
    if (!mass.found()) throw io::InputError(source, field, "expected a <mass> element");
    if (!e.inertia.found()) throw io::InputError(source, field, "expected an <inertia> element");
    UrdfInertial& v = e.value;
    if (e.origin.found()) {
      const std::string tag = urdf.substr(e.origin.begin, e.origin.end - e.origin.begin);
      std::string text;
      if (Attribute(tag, "xyz", &text)) Numbers(text, 3, v.xyz_m.data(), source, field + " xyz");
      if (Attribute(tag, "rpy", &text)) Numbers(text, 3, v.rpy_rad.data(), source, field + " rpy");
    }
    v.mass_kg =
        Required(urdf.substr(mass.begin, mass.end - mass.begin), "value", source, field + " mass");
    const std::string tag = urdf.substr(e.inertia.begin, e.inertia.end - e.inertia.begin);
    const char* const names[6] = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
    double I[6];
    for (int i = 0; i < 6; ++i) I[i] = Required(tag, names[i], source, field + " inertia");
    v.inertia_kgm2 << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
    out.push_back(e);
    from = e.end;
  }
  return out;
}

std::string Format(const double* v, int n) {
  std::string out;
  char buf[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    out += (i ? " " : "") + std::string(buf);
  }
  return out;
}

bool IsDiagonal(const Matrix3d& I) { return I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 2) == 0.0; }

// The element rewritten in principal axes (see the header).
std::string InPrincipalAxes(const std::string& urdf, const InertialElement& e) {
  const Matrix3d& I = e.value.inertia_kgm2;
  Matrix3d V = Matrix3d::Identity();
  Vector3d d = I.diagonal();
  if (!IsDiagonal(I)) {
    Eigen::SelfAdjointEigenSolver<Matrix3d> eig(I);
    V = eig.eigenvectors();
    for (int c = 0; c < 3; ++c) {
      Eigen::Index k = 0;
      V.col(c).cwiseAbs().maxCoeff(&k);
      if (V(k, c) < 0.0) V.col(c) = -V.col(c);
    }
    if (V.determinant() < 0.0) V.col(2) = -V.col(2);
    d = eig.eigenvalues();
  }
  // A slender rod's 0 about its own axis is given as MuJoCo's floor (io/mjcf.h).
  d = d.cwiseMax(io::kMujocoMinPrincipalMoment_kgm2);
  const Vector3d rpy = IsDiagonal(I) ? e.value.rpy_rad : Rpy(Rotation(e.value.rpy_rad) * V);
  const std::string origin = "<origin xyz=\"" + Format(e.value.xyz_m.data(), 3) + "\" rpy=\"" +
                             Format(rpy.data(), 3) + "\"/>";
  const std::string inertia = "<inertia ixx=\"" + Format(&d[0], 1) + "\" iyy=\"" +
                              Format(&d[1], 1) + "\" izz=\"" + Format(&d[2], 1) +
                              "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>";
  // The element's text with the two tags replaced (or the origin added).
  std::string out;
  size_t at = e.begin;
  auto copy_to = [&](size_t p) {
    out += urdf.substr(at, p - at);
    at = p;
  };
  if (!e.origin.found()) {
    copy_to(e.open.end);
    out += origin;
  }
  const bool origin_first = e.origin.found() && e.origin.begin < e.inertia.begin;
  const Tag first = origin_first ? e.origin : e.inertia;
  const Tag second = origin_first ? e.inertia : e.origin;
  copy_to(first.begin);
  out += origin_first ? origin : inertia;
  at = first.end;
  if (second.found()) {
    copy_to(second.begin);
    out += origin_first ? inertia : origin;
    at = second.end;
  }
  copy_to(e.end);
  return out;
}

}  // namespace

Matrix3d UrdfInertial::InLinkFrame() const {
  const Matrix3d R = Rotation(rpy_rad);
  return R * inertia_kgm2 * R.transpose();
}

std::vector<UrdfInertial> ReadUrdfInertials(const std::string& urdf, const std::string& source) {
  std::vector<UrdfInertial> out;
  for (const InertialElement& e : Elements(urdf, source)) out.push_back(e.value);
  return out;
}

std::string UrdfInPrincipalAxes(const std::string& urdf, const std::string& source) {
  std::string out;
  size_t at = 0;
  for (const InertialElement& e : Elements(urdf, source)) {
    const Matrix3d& I = e.value.inertia_kgm2;
    // Principal already, and every moment one MuJoCo takes: nothing to rewrite.
    if (IsDiagonal(I) && I.diagonal().minCoeff() >= io::kMujocoMinPrincipalMoment_kgm2) continue;
    out += urdf.substr(at, e.begin - at);
    out += InPrincipalAxes(urdf, e);
    at = e.end;
  }
  return out + urdf.substr(at);
}

}  // namespace vic::mujoco
