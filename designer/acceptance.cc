#include "vic/designer/acceptance.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "vic/designer/design_constraints.h"
#include "vic/verify.h"

namespace vic::design {

CertifierOptions AcceptanceCertifierOptions(const DesignProblem& problem) {
  CertifierOptions o = problem.acceptance.certifier;
  o.eps = problem.eps;
  o.trajectory_step_s = problem.trajectory_step_s;
  return o;
}

std::vector<Matrix3d> ObserverGains(const DesignProblem& problem) {
  std::vector<Matrix3d> out;
  for (const DesignScenario& d : problem.scenarios) {
    if (d.scenario.controller.force_feedback != sim::ForceFeedback::kObserver) continue;
    const Matrix3d& X = d.scenario.controller.observer_gain_X;
    bool seen = false;
    for (const Matrix3d& y : out) seen = seen || y == X;
    if (!seen) out.push_back(X);
  }
  return out;
}

std::string DescribeFailure(const ConditionResult& r) {
  std::ostringstream m;
  m.precision(4);
  m << ConditionName(r.id) << " (" << ConditionFormula(r.id) << ") " << VerdictName(r.verdict)
    << (r.method == CheckMethod::kSampled ? ": lowest sample " : ": worst margin ")
    << WorstMarginOrLowestSample(r) << " " << ConditionUnit(r.id)
    << " at t = " << WorstMarginOrLowestSampleTime(r) << " s";
  if (r.has_witness && r.method != CheckMethod::kSampled) {
    m << ", first violation at t = " << r.witness_time_s << " s";
  }
  if (!r.violated_intervals.empty()) {
    double total = 0.0;
    for (const TimeInterval& i : r.violated_intervals) total += i.end_s - i.begin_s;
    m << " (violated over " << total << " s of the " << r.horizon_s << " s checked)";
  } else if (!r.unresolved_intervals.empty()) {
    m << " (" << r.unresolved_intervals.size() << " intervals left undecided)";
  }
  return m.str();
}

std::string TubeCoverageNote(double radius_m, double error_m) {
  std::ostringstream m;
  m.precision(3);
  m << "Assumption 3 and Theorem 1 are certified for all t over a tube of " << radius_m * 1e3
    << " mm around the desired motion; the validation runs' largest tracking error is "
    << error_m * 1e3 << " mm, so ";
  if (radius_m >= error_m) {
    m << "the tube covers the simulated motions (positions; the runs do not record velocity "
         "errors against the tube's velocity allowance)";
  } else {
    m << "the certificate does NOT cover the simulated motions: they leave the tube (raise "
         "acceptance.tube_m to at least that error, if the margins allow)";
  }
  return m.str();
}

namespace {

// The tube against the validation runs (docs/theory.md section 10,
// "Acceptance"); a run that did not complete has no largest error to
// compare, and is covered by nothing.
void CheckTubeCoverage(const CertifierOptions& o, Assessment* a) {
  a->tube_radius_m = o.certify_trajectory ? o.tube_radius_m : 0.0;
  a->largest_tracking_error_m = 0.0;
  bool complete = !a->validation.runs.empty();
  for (const ScenarioRun& r : a->validation.runs) {
    complete = complete && r.ok;
    if (r.ok) a->largest_tracking_error_m = std::max(a->largest_tracking_error_m, r.max_error_m);
  }
  a->tube_covers_validation =
      o.certify_trajectory && complete && a->tube_radius_m >= a->largest_tracking_error_m;
  if (!o.certify_trajectory || a->validation.runs.empty()) return;
  a->notes.push_back(complete ? TubeCoverageNote(a->tube_radius_m, a->largest_tracking_error_m)
                              : "a validation run did not complete: the certificate's tube "
                                "cannot be compared with the simulated motions");
}

void Validate(const ImpedanceSchedule& s, const ImpedanceSchedule* stance,
              const TrackingObjective& validation, Assessment* a) {
  a->validation = validation.Evaluate(s, &a->traces, stance);
  a->validation_ok = a->validation.ok && a->validation.limit_violation <= 0.0;
  for (std::size_t i = 0; i < a->validation.runs.size(); ++i) {
    const ScenarioRun& r = a->validation.runs[i];
    if (!r.ok) {
      a->reasons.push_back("validation: scenario '" + validation.scenarios()[i].name +
                           "' did not complete: " + r.failure);
    }
    // A ground scenario whose foot never reaches the ground validates no
    // contact at all (a problem copied onto a longer leg): said loudly.
    const sim::Scenario& sc = validation.scenarios()[i];
    if (r.ok && sc.environment.kind == sim::EnvironmentKind::kGround &&
        !(r.peak_contact_force_N > 0.0)) {
      a->notes.push_back(std::string(kNeverTouchesPrefix) + "scenario '" + sc.name +
                         "' is a ground scenario whose foot never touches the ground (peak "
                         "contact force 0 N over the run): its ground lies out of the gait's "
                         "reach, so it validates no contact");
    }
  }
  for (const std::string& v : validation.DescribeLimitViolations(a->validation)) {
    a->reasons.push_back("validation: " + v);
  }
}

}  // namespace

Assessment AssessSwitched(const DesignProblem& problem, const ImpedanceSchedule& swing,
                          const ImpedanceSchedule& stance, const TrackingObjective& validation,
                          const std::string& label) {
  (void)problem;
  Assessment a;
  a.label = label;
  a.schedule = swing;
  a.stance_schedule = stance;
  a.overall = Verdict::kInconclusive;
  a.certified = false;
  std::string why;
  for (const ImpedanceSchedule* s : {&swing, &stance}) {
    if (!IsValidSchedule(*s, &why)) {
      a.reasons.push_back("not a valid schedule: " + why);
      return a;
    }
  }
  a.reasons.push_back(
      "not certifiable: the gains jump at lift-off and touch-down, where the conditions of "
      "docs/theory.md section 8 (which need their time derivatives) do not apply");
  Validate(swing, &stance, validation, &a);
  return a;
}

Assessment Assess(const DesignProblem& problem, const ImpedanceSchedule& s,
                  const TrajectoryProfile& profile, const TrackingObjective& validation,
                  const std::string& label) {
  Assessment a;
  a.label = label;
  a.schedule = s;
  std::string why;
  if (!IsValidSchedule(s, &why)) {
    a.reasons.push_back("not a valid schedule: " + why);
    return a;
  }
  VerifyOptions options;
  options.conditions = problem.conditions;
  options.certifier = AcceptanceCertifierOptions(problem);
  VerifyResult verified = VerifySchedule(s, profile, ObserverGains(problem), options);
  a.results = std::move(verified.results);
  a.overall = verified.overall;
  a.certified = a.overall == Verdict::kCertified;
  a.notes = std::move(verified.notes);
  for (const ConditionResult& r : a.results) {
    if (r.verdict != Verdict::kCertified && r.verdict != Verdict::kSampledOk) {
      a.reasons.push_back(DescribeFailure(r));
    }
  }
  const double gait_period = problem.gait.period_s;
  if (std::abs(s.period_s() - gait_period) > 1e-9 * gait_period) {
    std::ostringstream m;
    m << "its period " << s.period_s() << " s is not the gait's " << gait_period
      << " s: it is not locked to the gait cycle (docs/theory.md section 7)";
    a.notes.push_back(m.str());
  }
  Validate(s, nullptr, validation, &a);
  CheckTubeCoverage(options.certifier, &a);
  return a;
}

}  // namespace vic::design
