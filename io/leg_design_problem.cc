#include "vic/io/leg_design_problem.h"

#include <filesystem>
#include <stdexcept>

#include "vic/designer/leg_problem.h"
#include "vic/format_number.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/io/input_error.h"
#include "vic/io/leg_provenance.h"
#include "vic/io/scenario_yaml.h"
#include "vic/io/yaml_util.h"

namespace vic::io {
LegDesignProblem BuildLegDesignProblem(const LegDesignRequest& request,
                                       const std::string& problem_path) {
  LegDesignProblem out;
  UrdfLegOptions options;
  options.foot_link = request.foot_link;
  const LegModel leg = LoadUrdfLeg(request.urdf_path, options, &out.urdf);
  design::LegProblemFacts facts;
  namespace ref = design::paper_reference;
  // A URDF whose root has no mass (a leg on its own) is given a
  // quadruped's body by rule, unless a body is stated.
  const bool by_rule = !request.body_mass_kg && !(out.urdf.body_mass_kg > 0.0);
  if (request.body_mass_kg) {
    facts.body_mass_kg = *request.body_mass_kg;
    facts.body_source = "stated";
  } else if (by_rule) {
    facts.body_mass_kg = ref::kBodyToLegMass * LegMass(leg);
    facts.body_source = "the URDF's root link '" + out.urdf.body_link +
                        "' has no mass: " + FormatNumber(ref::kBodyToLegMass) +
                        " x the leg's mass, Go1's body to leg, on " +
                        std::to_string(ref::kRuleLegs) + " legs (--body-mass states one)";
  } else {
    facts.body_mass_kg = out.urdf.body_mass_kg;
    facts.body_source =
        "the URDF's root link '" + out.urdf.body_link + "' with the bodies fixed to it";
  }
  if (request.legs) {
    facts.legs = *request.legs;
  } else {
    facts.legs = by_rule ? ref::kRuleLegs : std::max(1, out.urdf.legs);
  }
  if (!request.gait_path.empty()) facts.gait = LoadGaitYaml(request.gait_path);
  design::LegProblem lp;
  try {
    lp = design::ScaledDesignProblem(leg, facts);
  } catch (const std::invalid_argument& e) {
    throw InputError(request.gait_path.empty() ? request.urdf_path : request.gait_path, "",
                     std::string("cannot build a design problem for the leg ending at '") +
                         request.foot_link + "': " + e.what());
  }
  out.derivations = lp.derivations;
  std::vector<std::string> comment = {
      "The default design problem scaled to " + leg.name + " (vic design --leg).",
      "Edit it and run it again with: vic design problem.yaml --out DIR",
      "Units: m, s, kg, N, N m; H in kg, D in N s/m, K in N/m, alpha in 1/s.", "",
      "How every number was derived from the leg (docs/design.md):"};
  for (const std::string& d : lp.derivations) comment.push_back("  " + d);
  const std::string folder = std::filesystem::path(problem_path).parent_path().string();
  const std::string leg_value =
      "{urdf: " + QuoteYamlString(PathFromFolder(folder, request.urdf_path)) +
      ", foot_link: " + QuoteYamlString(request.foot_link) + "}";
  out.yaml = DesignProblemToYaml(lp.problem, leg_value, comment);
  out.problem = ReadDesignProblem(YamlNode::LoadString(out.yaml, problem_path));
  return out;
}

}  // namespace vic::io
