// Tests of the design problem's validity check (designer/design_problem.h):
// a scenario where the gains cannot matter is refused, and every message
// names the field as the YAML key the user wrote, so that it can be found
// in the problem file.

#include "vic/designer/design_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "reduced_design_problem.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/input_error.h"
#include "vic/io/yaml_util.h"

namespace vic::design {
namespace {

using vic::testing::ReducedDesignProblem;

TEST(DesignProblem, RejectsAScenarioWhereGainsCannotMatter) {
  DesignProblem p = ReducedDesignProblem();
  sim::Scenario& s = p.scenarios[0].scenario;
  s.controller_model = s.plant;
  s.controller.rate_Hz = 0.0;
  s.controller.torque_limits = false;
  s.environment.kind = sim::EnvironmentKind::kFree;
  s.integration.initial_position_error_m.setZero();
  std::string why;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("e = 0 for every schedule"), std::string::npos) << why;
}

TEST(DesignProblem, ObjectiveMessagesNameTheYamlKey) {
  // For each objective weight: a bad value set in code is refused with a
  // message that starts with the section and key of the problem file, and
  // that key is one the reader accepts under `objective`.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* key;
    std::function<void(ObjectiveWeights*)> spoil;
  };
  const Case cases[] = {
      {"stance_weight", [&](ObjectiveWeights* w) { w->stance_weight = -1.0; }},
      {"force_error_weight_m2_per_N2",
       [&](ObjectiveWeights* w) { w->force_error_m2_per_N2 = nan; }},
      {"contact_force_weight_m2_per_N2",
       [&](ObjectiveWeights* w) { w->contact_force_m2_per_N2 = -1.0; }},
      {"effort_weight_m2_per_N2m2", [&](ObjectiveWeights* w) { w->effort_m2_per_N2m2 = nan; }},
      {"continuous_sample_interval_s",
       [&](ObjectiveWeights* w) { w->continuous_sample_interval_s = 0.0; }},
  };
  for (const Case& c : cases) {
    DesignProblem p = ReducedDesignProblem();
    c.spoil(&p.weights);
    std::string why;
    EXPECT_FALSE(p.IsValid(&why)) << c.key;
    EXPECT_EQ(why.rfind(std::string("objective.") + c.key + " = ", 0), 0u) << why;
    const std::string text =
        std::string(vic::testing::kReducedProblem) + "objective: {" + c.key + ": 0.5}\n";
    EXPECT_NO_THROW(io::ReadDesignProblem(io::YamlNode::LoadString(text, "key.yaml"))) << c.key;
  }
}

TEST(DesignProblem, CertifierIntervalsMessageNamesTheYamlKey) {
  DesignProblem p = ReducedDesignProblem();
  p.acceptance.certifier.initial_intervals = 0;
  std::string why;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_EQ(why.rfind("acceptance.certifier_intervals = 0", 0), 0u) << why;
}

TEST(DesignProblem, ExportRateMustGiveAWholeNumberOfRows) {
  // The rule of the gain-table export (GainTableRowCount), named at the key.
  DesignProblem p = ReducedDesignProblem();
  p.export_rate_Hz = 333.3;
  std::string why;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_EQ(why.rfind("export_rate_Hz: ", 0), 0u) << why;
  EXPECT_NE(why.find("whole number"), std::string::npos) << why;
  p.export_rate_Hz = 250.0;
  EXPECT_TRUE(p.IsValid(&why)) << why;
}

TEST(DesignProblem, CountsBeyondTheirLimitsAreRefusedByTheLibraryAndTheReader) {
  // The library owns each cap; the reader reports the same one at its key.
  struct Case {
    const char* yaml;  // appended to the reduced problem (its search key is replaced)
    const char* field;
    std::function<void(DesignProblem*)> spoil;
  };
  const Case cases[] = {
      {"search: {random_starts: 1001}\n", "random_starts",
       [](DesignProblem* p) { p->search.random_starts = kMaxRandomStarts + 1; }},
      {"search: {threads: 1025}\n", "threads",
       [](DesignProblem* p) { p->search.threads = kMaxThreads + 1; }},
      {"search: {gradient_evaluations: 100001}\n", "gradient_evaluations",
       [](DesignProblem* p) { p->search.gradient_evaluations = kMaxGradientEvaluations + 1; }},
      {"search: {screening_evaluations: 100001}\n", "screening_evaluations",
       [](DesignProblem* p) { p->search.screening_evaluations = kMaxScreeningEvaluations + 1; }},
      {"search: {best_point_restarts: 101}\n", "best_point_restarts",
       [](DesignProblem* p) { p->search.best_point_restarts = kMaxBestPointRestarts + 1; }},
      {"search: {local_evaluations: 1000001}\n", "local_evaluations",
       [](DesignProblem* p) { p->search.local_evaluations = kMaxLocalEvaluations + 1; }},
      {"search: {}\nacceptance: {max_tightening_rounds: 11}\n", "max_tightening_rounds",
       [](DesignProblem* p) { p->acceptance.max_tightening_rounds = kMaxTighteningRounds + 1; }},
      {"search: {}\nacceptance: {tube_m: 0.2}\n", "tube_m",
       [](DesignProblem* p) { p->acceptance.certifier.tube_radius_m = 0.2; }},
      {"search: {}\nacceptance: {tube_velocity_mps: 11}\n", "tube_velocity_mps",
       [](DesignProblem* p) { p->acceptance.certifier.tube_velocity_mps = 11.0; }},
      {"search: {}\ndesign_samples: 100001\n", "design_samples",
       [](DesignProblem* p) { p->design_samples = kMaxDesignSamples + 1; }},
  };
  std::string text = vic::testing::kReducedProblem;
  text = text.substr(0, text.find("search:"));
  for (const Case& c : cases) {
    DesignProblem p = ReducedDesignProblem();
    c.spoil(&p);
    std::string why;
    EXPECT_FALSE(p.IsValid(&why)) << c.field;
    EXPECT_NE(why.find(c.field), std::string::npos) << why;
    try {
      io::ReadDesignProblem(io::YamlNode::LoadString(text + c.yaml, "caps.yaml"));
      ADD_FAILURE() << c.yaml << " was accepted";
    } catch (const io::InputError& e) {
      EXPECT_NE(e.field().find(c.field), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vic::design
