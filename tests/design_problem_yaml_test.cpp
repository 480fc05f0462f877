// Tests of the design problem reader (io/design_problem_yaml.h): a bad
// value is reported with the file and the field, and the built-in default
// problem is data/default_design.yaml, valid and a problem where the gains
// matter.

#include "vic/io/design_problem_yaml.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "io_test_support.h"
#include "reduced_design_problem.h"
#include "test_support.h"
#include "vic/io/input_error.h"
#include "vic/io/yaml_util.h"
#include "vic/types.h"

namespace vic::design {
namespace {

TEST(DesignProblem, LoaderNamesTheFieldOfABadValue) {
  std::string text = vic::testing::kReducedProblem;
  text.replace(text.find("H_kg: 0.2"), 9, "H_kg: -1");
  try {
    io::ReadDesignProblem(io::YamlNode::LoadString(text, "bad.yaml"));
    FAIL() << "accepted a negative start H";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml: start.H_kg"), std::string::npos) << e.what();
  }
  text = vic::testing::kReducedProblem;
  text.replace(text.find("family: {harmonics: 1}"), 22, "family: {harmonic: 1}");
  EXPECT_THROW(io::ReadDesignProblem(io::YamlNode::LoadString(text, "bad.yaml")), io::InputError);
}

TEST(DesignProblem, LoaderReadsTheGradientMethodAndNamesTheChoices) {
  std::string base = vic::testing::kReducedProblem;
  base = base.substr(0, base.find("search:"));
  EXPECT_EQ(io::ReadDesignProblem(io::YamlNode::LoadString(base, "m.yaml")).search.gradient_method,
            GradientMethod::kCcsaq);
  const std::pair<const char*, GradientMethod> methods[] = {{"ccsaq", GradientMethod::kCcsaq},
                                                            {"slsqp", GradientMethod::kSlsqp},
                                                            {"mma", GradientMethod::kMma}};
  for (const auto& [name, method] : methods) {
    const DesignProblem p =
        io::ReadDesignProblem(io::YamlNode::LoadString(base + "search: {gradient_method: " + name +
                                                           ", best_point_restarts: 3, "
                                                           "screening_evaluations: 7}\n",
                                                       "m.yaml"));
    EXPECT_EQ(p.search.gradient_method, method) << name;
    EXPECT_STREQ(GradientMethodName(method), name);
    GradientMethod parsed = GradientMethod::kCcsaq;
    EXPECT_TRUE(ParseGradientMethod(name, &parsed));
    EXPECT_EQ(parsed, method);
    EXPECT_EQ(p.search.best_point_restarts, 3);
    EXPECT_EQ(p.search.screening_evaluations, 7);
  }
  try {
    io::ReadDesignProblem(
        io::YamlNode::LoadString(base + "search: {gradient_method: bfgs}\n", "m.yaml"));
    FAIL() << "accepted an unknown gradient method";
  } catch (const io::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("search.gradient_method"), std::string::npos) << what;
    for (const char* name : {"ccsaq", "slsqp", "mma"})
      EXPECT_NE(what.find(name), std::string::npos) << what;
  }
}

// validation.engines: ours, and MuJoCo besides when listed; every bad value
// is named at its field, with what was expected.
TEST(DesignProblemYaml, ValidationEnginesListOursAndMujocoBesides) {
  const std::string base = vic::testing::kReducedProblem;
  auto read = [&](const std::string& validation) {
    return io::ReadDesignProblem(io::YamlNode::LoadString(base + validation, "v.yaml"));
  };
  const DesignProblem none = read("");
  EXPECT_FALSE(none.validation.mujoco);
  EXPECT_FALSE(read("validation: {engines: [vic]}\n").validation.mujoco);
  const DesignProblem both = read("validation: {engines: [vic, mujoco]}\n");
  EXPECT_TRUE(both.validation.mujoco);
  EXPECT_EQ(both.validation.mujoco_contact_impedance, none.validation.mujoco_contact_impedance);
  EXPECT_EQ(read("validation: {engines: [mujoco, vic], mujoco_contact_impedance: 0.9}\n")
                .validation.mujoco_contact_impedance,
            0.9);
  const std::pair<const char*, std::vector<std::string>> bad[] = {
      {"{engines: [vic, bullet]}", {"v.yaml", "validation.engines[1]", "vic", "mujoco", "bullet"}},
      {"{engines: [mujoco]}", {"validation.engines", "expected vic in the list"}},
      {"{engines: [vic, mujoco, vic]}", {"validation.engines[2]", "'vic' is listed twice"}},
      {"{engines: []}", {"validation.engines"}},
      {"{engines: vic}", {"validation.engines"}},
      {"{engine: mujoco}", {"validation", "engine"}},
      {"{engines: [vic], mujoco_contact_impedance: 0.5}",
       {"validation.mujoco_contact_impedance", "no effect unless engines lists mujoco"}},
      {"{engines: [vic, mujoco], mujoco_contact_impedance: 1.5}",
       {"validation.mujoco_contact_impedance", "[0.0001, 0.9999]", "1.5"}},
      {"{engines: [vic, mujoco], mujoco_contact_impedance: 0}",
       {"validation.mujoco_contact_impedance"}},
  };
  for (const auto& [validation, expected] : bad) {
    try {
      read(std::string("validation: ") + validation + "\n");
      ADD_FAILURE() << "accepted validation: " << validation;
    } catch (const io::InputError& e) {
      for (const std::string& part : expected)
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
            << validation << ": " << e.what() << " lacks " << part;
    }
  }
}

TEST(DefaultDesignProblem, IsValidAndMakesGainsMatter) {
  const DesignProblem p = io::DefaultDesignProblem();
  std::string why;
  EXPECT_TRUE(p.IsValid(&why)) << why;
  ASSERT_EQ(p.scenarios.size(), 2u);
  for (const DesignScenario& d : p.scenarios) {
    EXPECT_GT(d.scenario.controller.rate_Hz, 0.0);
    EXPECT_TRUE(d.scenario.controller.torque_limits);
    EXPECT_GT(d.scenario.integration.initial_position_error_m.norm(), 0.0);
  }
  EXPECT_EQ(p.scenarios[0].scenario.environment.kind, sim::EnvironmentKind::kStanceForce);
  EXPECT_EQ(p.scenarios[1].scenario.environment.kind, sim::EnvironmentKind::kGround);
  EXPECT_NE(p.scenarios[1].scenario.environment.ground[0].stiffness_N_per_m,
            p.scenarios[1].scenario.environment.ground[1].stiffness_N_per_m);
  // The built-in text is the data file.
  EXPECT_EQ(io::DefaultDesignProblemText(),
            vic::testing::ReadText(std::string(VIC_SOURCE_DIR) + "/data/default_design.yaml"));
}

// The body section sets every stance-force scenario's stance force to the
// body's share; a scenario that states its own, or a problem with no
// stance-force scenario to carry it, is an error naming the field.
TEST(DesignProblemYaml, TheBodySectionLoadsEveryStanceForceAndGroundScenarioWithItsShare) {
  using vic::testing::Edit;
  // The default problem carries a body: 2.36 kg over 3 legs in stance.
  const std::string text = io::DefaultDesignProblemText();
  auto read = [](const std::string& t) {
    return io::ReadDesignProblem(io::YamlNode::LoadString(t, "p.yaml"));
  };
  const DesignProblem d = read(text);
  ASSERT_TRUE(d.body.has_value());
  EXPECT_EQ(d.body->body_mass_kg, 2.36);
  EXPECT_EQ(d.body->legs_in_stance, 3.0);
  EXPECT_EQ(d.body->max_sag_m, 0.01464);
  const double share = 2.36 / 3.0 * kGravity_m_per_s2;  // m_b / n, then g (BodyLoad)
  EXPECT_EQ(d.body->share_N(), share);
  EXPECT_EQ(d.scenarios[0].scenario.environment.stance_force_N, Vector3d(0.0, 0.0, share));
  // The ground scenario's hip rides on the slider carrying the share's mass.
  ASSERT_EQ(d.scenarios[1].scenario.environment.kind, sim::EnvironmentKind::kGround);
  EXPECT_EQ(d.scenarios[1].scenario.environment.body_mass_kg, 2.36 / 3.0);
  auto load = [&](const std::string& t) { return [&, t] { read(t); }; };
  vic::testing::ExpectInputError(
      load(Edit(text, "      kind: stance-force",
                "      kind: stance-force\n      stance_force_N: [0, 0, 5]")),
      {"p.yaml", "stance_force_N", "body section"}, "a stance force beside the body section");
  vic::testing::ExpectInputError(load(Edit(text, "legs_in_stance: 3", "legs_in_stance: 0")),
                                 {"p.yaml", "body.legs_in_stance"}, "no legs in stance");
  vic::testing::ExpectInputError(load(Edit(text, "      damping_N_s_per_m: 20",
                                           "      damping_N_s_per_m: 20\n      body_mass_kg: 1")),
                                 {"p.yaml", "body_mass_kg", "body section"},
                                 "a slider's mass beside the body section");
  // No scenario that could carry it: the problem says so.
  DesignProblem no_carrier = d;
  for (DesignScenario& s : no_carrier.scenarios) s.scenario.environment = sim::EnvironmentOptions{};
  std::string why;
  EXPECT_FALSE(no_carrier.IsValid(&why));
  EXPECT_NE(why.find("no stance-force or ground scenario carries"), std::string::npos) << why;
  // Without a body section a scenario may not carry one of its own.
  DesignProblem unbodied = d;
  unbodied.body.reset();
  unbodied.scenarios[0].scenario.environment.stance_force_N = Vector3d(0.0, 0.0, 0.3);
  EXPECT_FALSE(unbodied.IsValid(&why));
  EXPECT_NE(why.find("scenarios[1].environment.body_mass_kg"), std::string::npos) << why;
}

TEST(DesignProblemYaml, FuzzSeedsAreValidProblems) {
  // The fuzzer mutates these seeds; a seed the reader refuses at its first
  // key would leave the rest of the reader unexplored.
  int seeds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::string(VIC_SOURCE_DIR) + "/fuzz/corpus/design_problem_yaml")) {
    const std::string path = entry.path().string();
    ++seeds;
    try {
      const DesignProblem p = io::LoadDesignProblemYaml(path);
      std::string why;
      EXPECT_TRUE(p.IsValid(&why)) << path << ": " << why;
    } catch (const io::InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(seeds, 2);
}

}  // namespace
}  // namespace vic::design
