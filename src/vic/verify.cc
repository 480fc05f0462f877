#include "vic/verify.h"

#include <sstream>
#include <utility>

#include "vic/check.h"
#include "vic/format_number.h"
#include "vic/limits.h"
#include "vic/trajectory_certifier.h"

namespace vic {

namespace {

void RequireValid(const ImpedanceSchedule& s, const VerifyOptions& options) {
  std::string why;
  VIC_THROW_UNLESS(IsValidSchedule(s, &why), why);
  VIC_THROW_UNLESS(options.IsValid(&why), why);
}

// "the common period of the schedule (4 s) and the gait (1 s)" or "--horizon".
std::string HorizonSource(const ImpedanceSchedule& s, double gait_period_s,
                          const CertifierOptions& o, bool theorem1) {
  if (o.horizon_s > 0.0) {
    const double period = theorem1 ? gait_period_s : CommonPeriod(s.period_s(), gait_period_s);
    return PeriodicSpan(o.horizon_s, period) < o.horizon_s
               ? "one period of the margin, which repeats over the horizon asked for"
               : "the horizon asked for";
  }
  if (theorem1) return "one gait period";
  return CommonPeriod(s.period_s(), gait_period_s) > 0.0
             ? "the common period of the schedule (" + FormatNumber(s.period_s()) +
                   " s) and the gait (" + FormatNumber(gait_period_s) + " s)"
             : "the longer of the schedule's and the gait's periods";
}

}  // namespace

bool CheckVerifyWork(const ImpedanceSchedule& s, const GaitParameters& gait,
                     const VerifyOptions& options, std::string* error) {
  const CertifierOptions& o = options.certifier;
  const double T = gait.period_s;
  const double profile_samples = TrajectoryProfileSamples(T, o.trajectory_step_s);
  if (!limits::CheckCount(profile_samples, static_cast<double>(limits::kMaxTrajectorySamples),
                          "the trajectory profile (gait period " + FormatNumber(T) +
                              " s sampled every " + FormatNumber(o.trajectory_step_s) + " s)",
                          "samples", "each holds M_e and Mdot_e of one pose", error)) {
    return false;
  }
  if (!(profile_samples >= 1.0)) return true;  // IsValid's and the gait's to report
  const double step = T / profile_samples;
  const struct {
    const char* name;
    double horizon_s;
    bool theorem1;
  } checks[] = {{"Assumption 3", Assumption3Horizon(s.period_s(), T, o), false},
                {"Theorem 1", Theorem1Horizon(T, o), true}};
  for (const auto& c : checks) {
    const double n = SampledCheckSamples(c.horizon_s, step);
    if (!limits::CheckCount(
            n, static_cast<double>(limits::kMaxSampledCheckSamples),
            std::string(c.name) +
                (o.certify_trajectory ? " checked over [0, " : " sampled over [0, ") +
                FormatNumber(c.horizon_s) + "] s (" + HorizonSource(s, T, o, c.theorem1) +
                ") every " + FormatNumber(step * 1e3) + " ms",
            "samples", "a check must evaluate every sample it reports", error)) {
      return false;
    }
  }
  return true;
}

VerifyResult VerifySchedule(const ImpedanceSchedule& s, const TrajectoryProfile& profile,
                            const std::vector<Matrix3d>& observer_gains_X,
                            const VerifyOptions& options) {
  RequireValid(s, options);
  const CertifierOptions& o = options.certifier;
  VerifyResult r;
  r.profile = profile;
  auto add = [&](ConditionResult c) {
    // A verdict over a window shorter than a (common) period says nothing of
    // later times: a passing one is only inconclusive for all t.
    if (!c.covers_period &&
        (c.verdict == Verdict::kCertified || c.verdict == Verdict::kSampledOk)) {
      c.method_note = std::string(VerdictName(c.verdict)) + " on [0, " + FormatNumber(c.horizon_s) +
                      "] s only, which does not cover a period" +
                      (c.id == ConditionId::kA3Lower || c.id == ConditionId::kA3Upper
                           ? " common to the schedule and the gait"
                           : "") +
                      ": inconclusive for all t" +
                      (c.method_note.empty() ? "" : "; " + c.method_note);
      c.verdict = Verdict::kInconclusive;
    }
    r.results.push_back(std::move(c));
    if (options.on_result) options.on_result(r.results.back());
  };
  for (ConditionId id : ScheduleConditions(options.conditions)) {
    add(DecideCondition(s, id, o, options.exact));
  }
  if (o.certify_trajectory) {
    // One set of the tube's enclosures for every trajectory check.
    TubeEnclosures pieces(profile, Tube{o.tube_radius_m, o.tube_velocity_mps});
    add(CertifyAssumption3(s, profile, false, o, &pieces));
    add(CertifyAssumption3(s, profile, true, o, &pieces));
    for (const Matrix3d& X : observer_gains_X) add(CertifyTheorem1(X, profile, o, &pieces));
  } else {
    add(CheckAssumption3(s, profile, false, o));
    add(CheckAssumption3(s, profile, true, o));
    for (const Matrix3d& X : observer_gains_X) add(CheckTheorem1(X, profile, o));
  }
  r.overall = OverallVerdict(r.results);

  if (options.conditions != ConditionSet::kRederived) r.notes.push_back(C4pTotalDerivativeNote());
  if (o.horizon_s == 0.0 && CommonPeriod(s.period_s(), profile.gait_period_s) == 0.0) {
    r.notes.push_back(
        "the schedule and gait periods have no common multiple within 1000 "
        "periods: Assumption 3 was sampled over the longer period only, which does not cover "
        "every relative phase of the two, so it is inconclusive");
  }
  for (const ConditionResult& c : r.results) {
    if (!c.covers_period) {
      std::ostringstream note;
      note << ConditionName(c.id) << " was checked on [0, " << c.horizon_s
           << "] s, less than a period: its verdict says nothing of later times (at best "
              "inconclusive)";
      r.notes.push_back(note.str());
    }
  }
  return r;
}

bool VerifySchedule(const ImpedanceSchedule& s, const LegModel& leg, const CycloidGait& gait,
                    const std::vector<Matrix3d>& observer_gains_X, const VerifyOptions& options,
                    VerifyResult* result, std::string* error) {
  RequireValid(s, options);
  std::string why;
  VIC_THROW_UNLESS(CheckVerifyWork(s, gait.parameters(), options, &why), why);
  TrajectoryProfile profile;
  if (!ComputeTrajectoryProfile(leg, gait, options.certifier.trajectory_step_s, &profile, error)) {
    return false;
  }
  *result = VerifySchedule(s, profile, observer_gains_X, options);
  return true;
}

}  // namespace vic
