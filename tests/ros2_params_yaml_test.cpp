// Tests of io/ros2_params_yaml.h: the ROS 2 parameter file follows the
// rules of ROS 2 parameter files, read with yaml-cpp itself (one node with
// ros__parameters; scalars and 1-D arrays only, each array of one type;
// every double spelt with a decimal point, since the ROS 2 parser types a
// number by its spelling; the gain arrays and phase of one length; phase
// strictly increasing in [0, 1)), reads back as the table it was written
// from, bit for bit, and names a damaged field.

#include "vic/io/ros2_params_yaml.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "gain_table_fixture.h"
#include "io_test_support.h"
#include "vic/internal_error.h"
#include "vic/io/input_error.h"

namespace vic::io {
namespace {

using vic::testing::Edit;
using vic::testing::ExpectInputError;
using vic::testing::ExpectSameTable;
using vic::testing::FixtureTable;

const std::string kSha(64, 'a');

Ros2Params Fixture(bool full, bool certified = true) {
  Ros2Params p;
  p.leg = "test \"leg\"";
  p.certificate_sha256 = kSha;
  p.table = FixtureTable(full, certified);
  return p;
}

// How the ROS 2 YAML parser types a scalar: a quoted scalar is a string;
// a plain one is a bool (true/false), an integer (digits only) or a double
// (a number with a decimal point), else a string.
enum class Ros2Type { kBool, kInteger, kDouble, kString };

Ros2Type TypeOf(const YAML::Node& n) {
  const std::string v = n.Scalar();
  if (n.Tag() == "!") return Ros2Type::kString;  // quoted
  if (v == "true" || v == "false") return Ros2Type::kBool;
  if (std::regex_match(v, std::regex("[-+]?[0-9]+"))) return Ros2Type::kInteger;
  if (std::regex_match(v, std::regex("[-+]?[0-9]*\\.[0-9]*([eE][-+]?[0-9]+)?"))) {
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    if (*end == '\0') return Ros2Type::kDouble;
  }
  return Ros2Type::kString;
}

// Every parameter under `n` (nested maps are namespaces, "a.b"): a scalar
// or a 1-D array of scalars of one type. Records each one's type and, for
// arrays, its values.
struct Parameter {
  Ros2Type type;
  bool array = false;
  std::vector<std::string> values;
};

void Collect(const YAML::Node& n, const std::string& name, std::map<std::string, Parameter>* out) {
  if (n.IsMap()) {
    for (const auto& kv : n)
      Collect(kv.second, (name.empty() ? "" : name + ".") + kv.first.Scalar(), out);
    return;
  }
  Parameter p;
  if (n.IsScalar()) {
    p.type = TypeOf(n);
    p.values = {n.Scalar()};
  } else {
    ASSERT_TRUE(n.IsSequence()) << name;
    ASSERT_GT(n.size(), 0u) << name << ": an empty array has no type";
    p.array = true;
    p.type = TypeOf(n[0]);
    for (const YAML::Node& e : n) {
      ASSERT_TRUE(e.IsScalar()) << name << ": ROS 2 arrays are 1-D";
      EXPECT_TRUE(TypeOf(e) == p.type) << name << ": mixed types at " << e.Scalar();
      p.values.push_back(e.Scalar());
    }
  }
  (*out)[name] = p;
}

std::map<std::string, Parameter> Ros2Parameters(const std::string& text, const std::string& node) {
  const YAML::Node root = YAML::Load(text);
  EXPECT_TRUE(root.IsMap());
  EXPECT_EQ(root.size(), 1u) << "one node";
  const YAML::Node top = root[node];
  EXPECT_TRUE(top.IsMap());
  EXPECT_EQ(top.size(), 1u);
  std::map<std::string, Parameter> out;
  Collect(top["ros__parameters"], "", &out);
  return out;
}

TEST(Ros2ParamsYaml, FollowsTheRos2ParameterRules) {
  for (bool full : {false, true}) {
    Ros2Params p = Fixture(full);
    p.names.node = "cartesian_vic_controller";
    const std::string text = Ros2ParamsYamlText(p);
    const std::map<std::string, Parameter> params = Ros2Parameters(text, p.names.node);
    auto at = [&](const std::string& name) -> const Parameter& {
      static const Parameter none{Ros2Type::kString, false, {}};
      const auto it = params.find(name);
      EXPECT_NE(it, params.end()) << name;
      return it == params.end() ? none : it->second;
    };
    EXPECT_TRUE(at("format_version").type == Ros2Type::kInteger);
    EXPECT_TRUE(at("certified").type == Ros2Type::kBool);
    EXPECT_TRUE(at("leg").type == Ros2Type::kString);
    EXPECT_TRUE(at("joints").array && at("joints").type == Ros2Type::kString);
    EXPECT_EQ(at("joints").values.size(), 3u);
    for (const char* s : {"frame.base", "frame.tip", "interpolation", "table_sha256",
                          "certificate_sha256", "urdf_sha256"})
      EXPECT_TRUE(at(s).type == Ros2Type::kString && !at(s).array) << s;
    for (const char* d : {"period", "alpha"})
      EXPECT_TRUE(at(d).type == Ros2Type::kDouble && !at(d).array) << d << " " << at(d).values[0];
    // phase: doubles, strictly increasing in [0, 1).
    const Parameter& phase = at("phase");
    ASSERT_TRUE(phase.array && phase.type == Ros2Type::kDouble);
    const std::size_t rows = phase.values.size();
    EXPECT_EQ(rows, static_cast<std::size_t>(p.table.rows()));
    EXPECT_EQ(std::stod(phase.values.front()), 0.0);
    for (std::size_t k = 1; k < rows; ++k)
      EXPECT_LT(std::stod(phase.values[k - 1]), std::stod(phase.values[k])) << k;
    EXPECT_LT(std::stod(phase.values.back()), 1.0);
    // Every gain entry: a 1-D double array as long as phase, each with a
    // decimal point.
    int arrays = 0;
    for (const auto& [name, q] : params) {
      if (name.rfind("H_kg.", 0) && name.rfind("D_N_s_per_m.", 0) && name.rfind("K_N_per_m.", 0))
        continue;
      ++arrays;
      EXPECT_TRUE(q.array && q.type == Ros2Type::kDouble) << name;
      EXPECT_EQ(q.values.size(), rows) << name;
      for (const std::string& v : q.values)
        EXPECT_NE(v.find('.'), std::string::npos) << name << " " << v;
    }
    EXPECT_EQ(arrays, full ? 18 : 9);
  }
}

TEST(Ros2ParamsYaml, RoundTripsBitForBit) {
  for (bool full : {false, true}) {
    for (bool certified : {true, false}) {
      Ros2Params p = Fixture(full, certified);
      p.names.joints = {"FL_hip_joint", "FL_thigh_joint", "FL_calf_joint"};
      p.names.base_frame = "FL_hip";
      p.names.tip_frame = "FL_foot";
      p.names.urdf_sha256 = std::string(64, 'b');
      const std::string text = Ros2ParamsYamlText(p);
      const Ros2Params back = ParseRos2ParamsYaml(text, "ros2_params.yaml");
      ExpectSameTable(back.table, p.table);
      EXPECT_EQ(back.leg, p.leg);
      EXPECT_EQ(back.names.node, p.names.node);
      EXPECT_EQ(back.names.joints, p.names.joints);
      EXPECT_EQ(back.names.base_frame, p.names.base_frame);
      EXPECT_EQ(back.names.tip_frame, p.names.tip_frame);
      EXPECT_EQ(back.names.urdf_sha256, p.names.urdf_sha256);
      EXPECT_EQ(back.certificate_sha256, kSha);
      if (!certified) {
        EXPECT_NE(text.find("NOT CERTIFIED"), std::string::npos);
      }
    }
  }
}

TEST(Ros2ParamsYaml, EveryDoubleHasADecimalPointAndReadsBackExactly) {
  const std::vector<std::pair<double, std::string>> cases = {
      {500.0, "500.0"}, {0.0, "0.0"},       {-3.0, "-3.0"},  {1e-05, "1.0e-5"},
      {0.1, "0.1"},     {2.5e20, "2.5e20"}, {1e21, "1.0e21"}};
  for (const auto& [v, spelt] : cases) {
    EXPECT_EQ(Ros2Double(v), spelt) << v;
    EXPECT_EQ(std::stod(Ros2Double(v)), v) << v;
  }
  EXPECT_EQ(std::stod(Ros2Double(0.1 + 0.2)), 0.1 + 0.2);
  ExpectInputError([] { Ros2Double(std::numeric_limits<double>::infinity()); }, {"finite"},
                   "an infinite value");
}

TEST(Ros2ParamsYaml, ANodeNameROS2WouldRefuseIsRefusedWithWhatWasExpected) {
  for (const char* good : {"vic_impedance_controller", "a", "_x1", "Leg2"}) {
    std::string why = "untouched";
    EXPECT_TRUE(IsRos2NodeName(good, &why)) << good;
    EXPECT_EQ(why, "untouched") << good;
  }
  for (const char* bad : {"", "1node", "my-node", "a b", "ns/node"}) {
    std::string why;
    EXPECT_FALSE(IsRos2NodeName(bad, &why)) << bad;
    EXPECT_NE(why.find("ROS 2 node name"), std::string::npos) << why;
    EXPECT_NE(why.find("'" + std::string(bad) + "'"), std::string::npos) << why;
    // The library names no option; the command line adds --ros2-node.
    EXPECT_EQ(why.find("--"), std::string::npos) << why;
    // Writing the file is a precondition of the name, not a check of input.
    Ros2Params p = Fixture(false);
    p.names.node = bad;
    EXPECT_THROW(Ros2ParamsYamlText(p), PreconditionError) << bad;
  }
}

TEST(Ros2ParamsYaml, ADamagedFileNamesTheField) {
  const std::string text = Ros2ParamsYamlText(Fixture(false));
  const auto parse = [](const std::string& t) {
    return [t] { ParseRos2ParamsYaml(t, "ros2_params.yaml"); };
  };
  ExpectInputError(parse(Edit(text, "format_version: 2", "format_version: 1")),
                   {"ros2_params.yaml", "format_version"}, "an unknown format version");
  ExpectInputError(parse(Edit(text, "phase: [0.0, 0.01,", "phase: [0.0, 0.02,")),
                   {"ros2_params.yaml", "phase[1]"}, "phase not equally spaced");
  ExpectInputError(parse(Edit(text, "zz: [", "zz: [1.0, ")),
                   {"ros2_params.yaml", "H_kg.zz", "expected 100 entries"},
                   "an array longer than phase");
  ExpectInputError(parse(Edit(text, "alpha:", "alpah:")), {"ros2_params.yaml", "alpah"},
                   "a misspelt key");
  ExpectInputError(parse(Edit(text, "interpolation: \"previous\"", "interpolation: \"linear\"")),
                   {"ros2_params.yaml", "interpolation"}, "an unknown interpolation rule");
}

}  // namespace
}  // namespace vic::io
