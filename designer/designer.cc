#include "vic/designer/designer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "vic/designer/objective.h"
#include "vic/designer/schedule_family.h"
#include "vic/designer/thread_pool.h"
#include "vic/format_number.h"
#include "vic/sim/closed_loop.h"

namespace vic::design {
namespace {

using Clock = std::chrono::steady_clock;

// A condition the certifier rejects gets its margin raised by twice the
// deficit it found, and by at least this fraction of the condition's
// typical magnitude (an inconclusive check has no deficit to go by).
constexpr double kMinimumRaise = 1e-4;
// The smoothed switched start: Lanczos sigma factors damp the Gibbs
// overshoot of the truncated step; harmonics beyond the box are scaled back
// to this fraction of bounds.max_relative_harmonic.
constexpr double kStartHarmonicFraction = 0.95;

// The search holds the simulated limits this fraction inside the problem's:
// its coarser step (design_dt_s, 1 ms by default) measures peaks up to about
// 0.5 % below what the validation step (0.1 ms) finds.
constexpr double kDesignLimitMargin = 0.01;
// A validation run over a limit scales the search's limit by the ratio of
// the peak the search saw to the one validation found, and by this much
// more, so that the next round lands inside.
constexpr double kLimitBackoff = 0.005;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// The problem the search of `options` solves: the limits held
// kDesignLimitMargin inside the problem's.
DesignProblem SearchProblem(const DesignProblem& problem, const ScheduleFamilyOptions& options) {
  DesignProblem work = problem;
  work.family = options;
  work.limits.peak_contact_force_N *= 1.0 - kDesignLimitMargin;
  for (double& t : work.limits.max_torque_Nm) t *= 1.0 - kDesignLimitMargin;
  return work;
}

// The start schedules in `family`'s coordinates, and the warm start when it
// fits; the first start must fit, a later one that does not is skipped.
std::vector<std::vector<double>> EncodeStarts(const ScheduleFamily& family,
                                              const std::vector<ImpedanceSchedule>& schedules,
                                              const std::vector<double>& warm) {
  std::vector<std::vector<double>> starts;
  for (std::size_t i = 0; i < schedules.size(); ++i) {
    std::vector<double> x;
    std::string why;
    if (family.Encode(schedules[i], &x, &why)) {
      starts.push_back(x);
    } else if (i == 0) {
      throw std::invalid_argument("start: " + why);
    }
  }
  if (!warm.empty() && static_cast<int>(warm.size()) == family.size()) starts.push_back(warm);
  return starts;
}

// The last design usually fails the raised margins at the new samples by a
// hair: a later round starts from it scaled just inside them, so that it
// improves on it instead of hoping that its gradient method, started
// outside, lands near it (on a 30 N m variant of the default problem one
// such round ended at 8.8 mm from a 0.81 mm design).
void StartInsideRaisedMargins(const ScheduleFamily& family, const DesignConstraints& constraints,
                              int round, std::vector<double>* start,
                              std::vector<std::string>* tightenings) {
  if (round == 0 || family.harmonics() == 0) return;
  const double f = ScaleHarmonicsInside(family, constraints, start);
  if (f > 0.0 && f < 1.0) {
    tightenings->push_back("round " + std::to_string(round + 1) +
                           ": the last design's harmonics scaled by " + FormatNumber(f, "%.6f") +
                           " to start inside the raised margins and new samples");
  }
}

// One search of a design round.
SearchResult SearchRound(const DesignProblem& problem, const DesignProblem& work,
                         const ScheduleFamily& family, const DesignConstraints& constraints,
                         ThreadPool* pool, const ProgressCallback& progress,
                         const std::string& label, int round,
                         const std::vector<std::vector<double>>& starts) {
  const TrackingObjective objective(work, problem.search.design_dt_s, pool);
  SearchInput in;
  in.problem = &work;
  in.family = &family;
  in.constraints = &constraints;
  in.objective = &objective;
  in.starts = starts;
  // Later rounds repair the last design from there.
  in.random_starts = round == 0 ? problem.search.random_starts : 0;
  in.gradient_evaluations = problem.search.gradient_evaluations;
  in.best_point_restarts = problem.search.best_point_restarts;
  in.screening_evaluations = problem.search.screening_evaluations;
  in.label = round == 0 ? label : label + " (round " + std::to_string(round + 1) + ")";
  return RunSearch(in, progress);
}

// What a round's search did, into `d`: its stages, its simulations and the
// margins, samples and limits it searched under.
void RecordRound(const SearchResult& s, int round, int samples, const ExtraMargins& extra,
                 const ScenarioLimits& limits, FamilyDesign* d) {
  for (StageReport stage : s.stages) {
    if (round > 0) stage.stage = "round " + std::to_string(round + 1) + ": " + stage.stage;
    d->stages.push_back(stage);
  }
  d->simulations += s.simulations;
  if (round == 0) d->start_objective_m = s.start_objective_m;
  d->design_samples = samples;
  d->extra_margin = extra;
  d->design_limits = limits;
  d->x = s.x;
}

// A search that found no feasible point: what binds, into `d`.
void RecordInfeasible(const SearchResult& s, const std::string& label, FamilyDesign* d) {
  d->feasible = false;
  d->binding = s.binding;
  for (const std::string& b : s.binding) {
    if (b.find(" > limit ") == std::string::npos) continue;
    d->binding.push_back("(the limits above are the search's: it holds each one " +
                         std::to_string(static_cast<int>(kDesignLimitMargin * 100 + 0.5)) +
                         " % inside the problem's, for its coarser step)");
    break;
  }
  d->assessment.label = label;
  d->assessment.schedule = s.schedule;
  d->assessment.reasons = s.binding;
}

// Raises the search's margin of each condition the certifier rejected, and
// doubles the design samples when a schedule condition is among them; one
// line each into `why`. True if a margin was raised.
bool RaiseFailedMargins(const DesignProblem& problem, const Assessment& assessment, int round,
                        ExtraMargins* extra, int* samples, std::vector<std::string>* why) {
  bool tightened = false, refine_samples = false;
  const std::string next_round = "round " + std::to_string(round + 2) + ": ";
  for (const ConditionResult& r : assessment.results) {
    const bool passing = r.verdict == Verdict::kCertified || r.verdict == Verdict::kSampledOk;
    if (passing || r.id == ConditionId::kT1) continue;  // Theorem 1 is the observer's, not ours
    const double deficit = std::max(0.0, -WorstMarginOrLowestSample(r));
    const double raise = std::max(2.0 * deficit, kMinimumRaise * ConditionScale(problem, r.id));
    (*extra)[ExtraMarginIndex(r.id)] += raise;
    const std::string unit = ConditionUnit(r.id);
    why->push_back(
        next_round + ConditionName(r.id) + " " + VerdictName(r.verdict) +
        " (the certifier's worst margin " + FormatNumber(WorstMarginOrLowestSample(r), "%.4g") +
        " " + unit + " at t = " + FormatNumber(WorstMarginOrLowestSampleTime(r), "%.4g") +
        " s): its margin in the search raised by " + FormatNumber(raise, "%.4g") + " " + unit +
        " to " + FormatNumber(problem.eps + (*extra)[ExtraMarginIndex(r.id)], "%.4g") + " " + unit);
    tightened = true;
    refine_samples = refine_samples || IsScheduleCondition(r.id);
  }
  if (refine_samples) {
    why->push_back(next_round + "design samples per period " + std::to_string(*samples) + " -> " +
                   std::to_string(2 * *samples));
    *samples *= 2;
  }
  return tightened;
}

// A limit the validation run exceeds: the search's copy in `design_limits`
// shrinks by the ratio of the search's peak to the validation's; one line
// each into `why`. True if a limit shrank.
bool TightenExceededLimits(const DesignProblem& problem, const Evaluation& searched_runs,
                           const Evaluation& validation, int round, ScenarioLimits* design_limits,
                           std::vector<std::string>* why) {
  bool tightened = false;
  const std::string next_round = "round " + std::to_string(round + 2) + ": ";
  auto tighten = [&](double searched, double validated, double limit, double* design_limit,
                     const std::string& what, const char* unit, std::size_t scenario) {
    if (!(validated > limit)) return;
    *design_limit = std::min(*design_limit, limit * searched / validated * (1.0 - kLimitBackoff));
    why->push_back(next_round + "validation of '" + problem.scenarios[scenario].scenario.name +
                   "': " + what + " " + FormatNumber(validated, "%.4g") + " " + unit + " > limit " +
                   FormatNumber(limit, "%.4g") + " " + unit + " (" +
                   FormatNumber(searched, "%.4g") + " " + unit +
                   " at the search's step): the search's limit now " +
                   FormatNumber(*design_limit, "%.4g") + " " + unit);
    tightened = true;
  };
  for (std::size_t i = 0; i < validation.runs.size(); ++i) {
    const ScenarioRun& searched = searched_runs.runs[i];
    const ScenarioRun& validated = validation.runs[i];
    tighten(searched.peak_contact_force_N, validated.peak_contact_force_N,
            problem.limits.peak_contact_force_N, &design_limits->peak_contact_force_N,
            "peak contact force", "N", i);
    for (int j = 0; j < 3; ++j) {
      tighten(searched.max_torque_Nm[j], validated.max_torque_Nm[j],
              problem.limits.max_torque_Nm[j], &design_limits->max_torque_Nm[j],
              "max |tau_" + std::to_string(j + 1) + "|", "N m", i);
    }
  }
  return tightened;
}

// Rounds of search, certification and validation: each round the search
// ends, its design is assessed; a rejected condition raises its margin in
// the search (RaiseFailedMargins), an exceeded limit shrinks the search's
// (TightenExceededLimits), and the next round repairs the design from there,
// until it is accepted, nothing is left to tighten, or
// acceptance.max_tightening_rounds have run.
FamilyDesign DesignFamily(const DesignProblem& problem, const ScheduleFamilyOptions& options,
                          const std::vector<ImpedanceSchedule>& start_schedules,
                          const TrajectoryProfile& profile, ThreadPool* pool,
                          const TrackingObjective& validation, const ProgressCallback& progress,
                          const std::string& label, const std::vector<double>& warm) {
  const Clock::time_point t0 = Clock::now();
  FamilyDesign d;
  d.label = label;
  d.family = options;
  DesignProblem work = SearchProblem(problem, options);
  const ScheduleFamily family(options, problem.bounds, problem.omega_rad_per_s());
  d.decision_variables = family.size();
  std::vector<std::vector<double>> starts = EncodeStarts(family, start_schedules, warm);
  int samples = problem.design_samples;
  ExtraMargins extra{};
  for (int round = 0;; ++round) {
    const DesignConstraints constraints(work, family, profile, samples, extra);
    StartInsideRaisedMargins(family, constraints, round, &starts.front(), &d.tightenings);
    const SearchResult s =
        SearchRound(problem, work, family, constraints, pool, progress, label, round, starts);
    RecordRound(s, round, samples, extra, work.limits, &d);
    if (!s.feasible) {
      RecordInfeasible(s, label, &d);
      break;
    }
    d.feasible = true;
    d.design_objective_m = s.evaluation.objective_m();
    d.design_evaluation = s.evaluation;
    d.assessment = family.switched() ? AssessSwitched(problem, s.schedule, family.DecodeStance(s.x),
                                                      validation, label)
                                     : Assess(problem, s.schedule, profile, validation, label);
    if (d.assessment.accepted() || round >= problem.acceptance.max_tightening_rounds) break;

    // What this round tightens, for the report (one line each).
    std::vector<std::string> why;
    bool tightened = RaiseFailedMargins(problem, d.assessment, round, &extra, &samples, &why);
    const Evaluation& v = d.assessment.validation;
    if (!v.ok) break;  // a fine-step run diverged: nothing to tighten
    tightened =
        TightenExceededLimits(problem, s.evaluation, v, round, &work.limits, &why) || tightened;
    if (!tightened) break;
    d.tightenings.insert(d.tightenings.end(), why.begin(), why.end());
    ++d.tightening_rounds;
    starts = {s.x};
  }
  d.accepted = d.feasible && d.assessment.accepted();
  d.score = ScoreOf(label, d.assessment.certified, d.assessment.validation);
  d.seconds = Seconds(t0);
  return d;
}

// The constant schedule is a member of every designed family (its harmonics
// zero). When the designed search's accepted result validates worse than
// the accepted best constant one (the search's step is coarser than the
// validation's, so the two can disagree by a little where the harmonics
// gain nothing), the constant schedule is the designed one, with its
// assessment, and a note says so.
void KeepTheConstantIfItValidatesBetter(const DesignProblem& problem,
                                        const std::optional<FamilyDesign>& constant,
                                        FamilyDesign* designed, std::vector<std::string>* notes) {
  if (!constant || !constant->accepted || !designed->accepted || designed->family.harmonics == 0)
    return;
  const double own = designed->validation_objective_m();
  if (!(constant->validation_objective_m() < own)) return;
  const ScheduleFamily family(designed->family, problem.bounds, problem.omega_rad_per_s());
  std::vector<double> x;
  if (!family.Encode(constant->assessment.schedule, &x, nullptr)) return;
  designed->x = std::move(x);
  designed->design_objective_m = constant->design_objective_m;
  designed->design_evaluation = constant->design_evaluation;
  designed->assessment = constant->assessment;
  designed->assessment.label = designed->label;
  designed->score =
      ScoreOf(designed->label, designed->assessment.certified, designed->assessment.validation);
  notes->push_back("the designed search's schedule validated at " + FormatNumber(1e3 * own) +
                   " mm, above the best constant one's " +
                   FormatNumber(1e3 * constant->validation_objective_m()) +
                   " mm (each scenario's own dt): the designed schedule is that constant one, "
                   "a member of its family");
}

// Designed / baseline validation objective, NaN unless both validated (and,
// for a certifiable baseline, accepted).
double Ratio(const FamilyDesign& designed, const std::optional<FamilyDesign>& baseline,
             bool baseline_must_be_accepted) {
  if (!baseline || !designed.accepted || !baseline->feasible) return std::nan("");
  if (baseline_must_be_accepted ? !baseline->accepted : !baseline->assessment.validation_ok)
    return std::nan("");
  return designed.validation_objective_m() / baseline->validation_objective_m();
}

// The N-harmonic schedule nearest a switch from `swing` (t in [0, swing_s)
// of each cycle) to `stance`: A(t) = A_st + (A_sw - A_st) chi(t), chi the
// swing phase's indicator as a Fourier series of N terms with Lanczos
// factors, alpha the smaller of the two (C2, C3 bound alpha from above).
ImpedanceSchedule SmoothedSwitch(const ImpedanceSchedule& swing, const ImpedanceSchedule& stance,
                                 int harmonics, double swing_s, double period_s,
                                 double max_relative_harmonic) {
  const double w = 2.0 * M_PI / period_s;
  ImpedanceSchedule s = stance;
  s.omega_rad_per_s = w;
  s.alpha = std::min(swing.alpha, stance.alpha);
  const double d = swing_s / period_s;
  std::vector<double> a(harmonics), b(harmonics);
  for (int k = 1; k <= harmonics; ++k) {
    const double sigma = std::sin(M_PI * k / (harmonics + 1)) / (M_PI * k / (harmonics + 1));
    a[k - 1] = sigma * std::sin(k * w * swing_s) / (k * M_PI);
    b[k - 1] = sigma * (1.0 - std::cos(k * w * swing_s)) / (k * M_PI);
  }
  FourierMatrixSeries<double>* out[3] = {&s.H, &s.D, &s.K};
  const FourierMatrixSeries<double>* sw[3] = {&swing.H, &swing.D, &swing.K};
  const FourierMatrixSeries<double>* st[3] = {&stance.H, &stance.D, &stance.K};
  for (int m = 0; m < 3; ++m) {
    const Matrix3d delta = sw[m]->constant - st[m]->constant;
    out[m]->constant = st[m]->constant + d * delta;
    out[m]->cos_coeff.assign(harmonics, Matrix3d::Zero());
    out[m]->sin_coeff.assign(harmonics, Matrix3d::Zero());
    for (int i = 0; i < 3; ++i) {
      double total = 0.0;
      for (int k = 0; k < harmonics; ++k)
        total += std::abs(a[k] * delta(i, i)) + std::abs(b[k] * delta(i, i));
      const double mean = out[m]->constant(i, i);
      double scale = 1.0;
      for (int k = 0; k < harmonics; ++k) {
        const double limit = kStartHarmonicFraction * max_relative_harmonic * mean;
        const double largest = std::max(std::abs(a[k] * delta(i, i)), std::abs(b[k] * delta(i, i)));
        if (largest > limit) scale = std::min(scale, limit / largest);
      }
      // The series must stay positive: its swing is at most `total`.
      if (total * scale > kStartHarmonicFraction * mean)
        scale = kStartHarmonicFraction * mean / total;
      for (int k = 0; k < harmonics; ++k) {
        out[m]->cos_coeff[k](i, i) = scale * a[k] * delta(i, i);
        out[m]->sin_coeff[k](i, i) = scale * b[k] * delta(i, i);
      }
    }
  }
  return s;
}

}  // namespace

FamilyScore ScoreOf(const std::string& name, bool certified, const Evaluation& v) {
  FamilyScore s;
  s.name = name;
  s.certified = certified;
  s.swing_rms_error_m = v.swing_rms_error_m;
  s.stance_tangential_rms_error_m = v.stance_tangential_rms_error_m;
  s.peak_contact_force_N = v.peak_contact_force_N;
  s.max_torque_Nm = v.max_torque_Nm;
  s.objective_m = v.runs.empty() ? std::numeric_limits<double>::infinity() : v.objective_m();
  return s;
}

StartGains DefaultStart(const DesignProblem& problem, const TrajectoryProfile& profile) {
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  for (int j = 0; j < profile.samples(); ++j) {
    lo = std::max(lo, profile.me_min_kg[j]);
    hi = std::min(hi, profile.me_max_kg[j]);
  }
  lo += problem.eps;
  hi -= problem.eps;
  auto clamp = [](double v, const PositiveRange& r) {
    return std::min(r.upper, std::max(r.lower, v));
  };
  StartGains s;
  s.H_kg = clamp(lo < hi ? std::sqrt(lo * hi) : 0.5 * (lo + hi), problem.bounds.H_kg);
  s.K_N_per_m = clamp(std::sqrt(problem.bounds.K_N_per_m.lower * problem.bounds.K_N_per_m.upper),
                      problem.bounds.K_N_per_m);
  s.D_N_s_per_m = clamp(2.0 * std::sqrt(s.K_N_per_m * s.H_kg), problem.bounds.D_N_s_per_m);
  s.alpha_per_s = clamp(s.D_N_s_per_m / (2.0 * s.H_kg), problem.bounds.alpha_per_s);
  return s;
}

bool PaperScheduleApplies(const LegModel& leg, const GaitParameters& gait) {
  constexpr double kRelative = 1e-9;
  auto near = [](double a, double b) {
    return std::abs(a - b) <= kRelative * std::max({std::abs(a), std::abs(b), 1e-300});
  };
  auto near_all = [&](const auto& a, const auto& b) {
    for (Eigen::Index k = 0; k < a.size(); ++k) {
      // Zero entries compare against the entry scale of the whole quantity.
      const double scale = std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
      if (std::abs(a(k) - b(k)) > kRelative * scale) return false;
    }
    return true;
  };
  const LegModel paper = PaperLeg();
  if (!leg.chain.paper || !near_all(leg.foot_m, paper.foot_m)) return false;
  for (int i = 0; i < 3; ++i) {
    const JointModel& j = leg.joint[i];
    const JointModel& p = paper.joint[i];
    const LinkInertia& l = leg.link[i];
    const LinkInertia& q = paper.link[i];
    if (!near_all(j.origin_xyz_m, p.origin_xyz_m) || !near_all(j.axis, p.axis) ||
        j.armature_kgm2 != p.armature_kgm2 || !near(l.mass_kg, q.mass_kg) ||
        !near_all(l.com_m, q.com_m) || !near_all(l.inertia_kgm2, q.inertia_kgm2)) {
      return false;
    }
  }
  const GaitParameters table1;
  return gait.stance == table1.stance && near(gait.period_s, table1.period_s) &&
         near(gait.swing_s, table1.swing_s) && near(gait.x_start_m, table1.x_start_m) &&
         near(gait.x_end_m, table1.x_end_m) && near(gait.z_stance_m, table1.z_stance_m) &&
         near(gait.height_m, table1.height_m) && near(gait.y_m, table1.y_m);
}

DesignResult Design(const DesignProblem& problem, const ProgressCallback& progress,
                    const WarmStarts& warm) {
  const Clock::time_point t0 = Clock::now();
  std::string why;
  if (!problem.IsValid(&why)) throw std::invalid_argument(why);
  DesignResult r;
  r.problem_name = problem.name;
  if (!ComputeTrajectoryProfile(problem.leg, CycloidGait(problem.gait), problem.trajectory_step_s,
                                &r.profile, &why)) {
    throw std::invalid_argument("gait: " + why + " (leg '" + problem.leg.name + "')");
  }
  for (std::size_t i = 0; i < problem.scenarios.size(); ++i) {
    try {
      (void)sim::InitialState<double>(problem.scenarios[i].scenario);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("scenarios[" + std::to_string(i) + "] ('" +
                                  problem.scenarios[i].scenario.name + "'): " + e.what());
    }
  }
  ThreadPool pool(problem.search.threads);
  const TrackingObjective validation(problem, 0.0, &pool);
  const StartGains start = problem.start ? *problem.start : DefaultStart(problem, r.profile);
  const double w = problem.omega_rad_per_s();
  std::vector<ImpedanceSchedule> starts = {
      ConstantSchedule(start.H_kg * Matrix3d::Identity(), start.D_N_s_per_m * Matrix3d::Identity(),
                       start.K_N_per_m * Matrix3d::Identity(), start.alpha_per_s, w)};
  if (problem.constant_baseline && problem.family.harmonics > 0) {
    ScheduleFamilyOptions constant = problem.family;
    constant.harmonics = 0;
    r.constant = DesignFamily(problem, constant, starts, r.profile, &pool, validation, progress,
                              "constant", warm.constant);
    if (r.constant->feasible) starts.push_back(r.constant->assessment.schedule);
  }
  if (problem.switched_baseline) {
    ScheduleFamilyOptions switched = problem.family;
    switched.harmonics = 0;
    switched.switched = true;
    // From the constant optimum (both phases) first, then the start.
    std::vector<ImpedanceSchedule> switched_starts(starts.rbegin(), starts.rend());
    r.switched = DesignFamily(problem, switched, switched_starts, r.profile, &pool, validation,
                              progress, "switched", warm.switched);
  }
  // The designed family starts from the constant optimum and from the
  // switched optimum smoothed into the family (which its gradient stage
  // moves inside the conditions).
  std::vector<ImpedanceSchedule> designed_starts(starts.rbegin(), starts.rend());
  if (r.switched && r.switched->feasible && problem.family.harmonics > 0) {
    designed_starts.push_back(
        SmoothedSwitch(r.switched->assessment.schedule, *r.switched->assessment.stance_schedule,
                       problem.family.harmonics, problem.gait.swing_s, problem.gait.period_s,
                       problem.bounds.max_relative_harmonic));
  }
  r.designed =
      DesignFamily(problem, problem.family, designed_starts, r.profile, &pool, validation, progress,
                   problem.family.harmonics > 0 ? "designed" : "constant", warm.designed);
  KeepTheConstantIfItValidatesBetter(problem, r.constant, &r.designed, &r.notes);
  if (PaperScheduleApplies(problem.leg, problem.gait)) {
    r.paper = Assess(problem, PaperSchedule(), r.profile, validation, "paper Table 1");
  }
  r.ratio_to_constant = Ratio(r.designed, r.constant, true);
  r.ratio_to_switched = Ratio(r.designed, r.switched, false);
  if (r.constant && r.constant->feasible && r.designed.feasible &&
      r.designed.design_objective_m > r.constant->design_objective_m) {
    r.notes.push_back(
        "the designed search ended above the constant one although it started from "
        "it: a later tightening round cost more than the harmonics gained");
  }
  for (const FamilyDesign* f :
       {&r.designed, r.constant ? &*r.constant : nullptr, r.switched ? &*r.switched : nullptr}) {
    if (f == nullptr) continue;
    r.simulations += f->simulations;
  }
  r.seconds = Seconds(t0);
  return r;
}

}  // namespace vic::design
