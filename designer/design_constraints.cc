#include "vic/designer/design_constraints.h"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "vic/check.h"
#include "vic/designer/autodiff.h"

namespace vic::design {
namespace {

double Typical(const PositiveRange& r) { return std::sqrt(r.lower * r.upper); }

std::vector<int> Split(int n, int groups) {
  groups = std::max(1, std::min(groups, n));
  std::vector<int> begin(groups + 1);
  for (int g = 0; g <= groups; ++g)
    begin[g] = static_cast<int>((static_cast<long>(n) * g) / groups);
  return begin;
}

// The soft minimum of SPEC 10's smooth constraints: softmin over a run of
// margins m_i with sharpness beta, accumulated in one pass (LogSumExp
// shifted by the running minimum, so no exp overflows).
template <typename T>
class SoftMin {
 public:
  explicit SoftMin(double beta) : beta_(beta) {}
  void Add(const T& m) {
    using std::exp;
    if (count_ == 0) {
      min_ = m;
      sum_ = T(1.0);
    } else if (ScalarValue(m) < ScalarValue(min_)) {
      sum_ = sum_ * exp(T(beta_) * (m - min_)) + T(1.0);
      min_ = m;
    } else {
      sum_ += exp(T(-beta_) * (m - min_));
    }
    ++count_;
  }
  T value() const {
    using std::log;
    return min_ - log(sum_) / T(beta_);
  }

 private:
  double beta_;
  int count_ = 0;
  T min_ = T(0.0), sum_ = T(0.0);
};

}  // namespace

int ExtraMarginIndex(ConditionId id) {
  VIC_DEMAND(id != ConditionId::kT1, "Theorem 1 has no design margin");
  // A1.H .. C4p are 0 .. kNumScheduleConditions - 1, A3.lower and A3.upper
  // the two after them (stability_conditions.h).
  static_assert(static_cast<int>(ConditionId::kA3Lower) == kNumScheduleConditions &&
                static_cast<int>(ConditionId::kA3Upper) == kNumScheduleConditions + 1);
  return static_cast<int>(id);
}

double ConditionScale(const DesignProblem& problem, ConditionId id) {
  const double H = Typical(problem.bounds.H_kg), D = Typical(problem.bounds.D_N_s_per_m),
               K = Typical(problem.bounds.K_N_per_m), a = Typical(problem.bounds.alpha_per_s);
  switch (id) {
    case ConditionId::kA1H:
    case ConditionId::kA3Lower:
    case ConditionId::kA3Upper:
      return H;
    case ConditionId::kA1D:
    case ConditionId::kC3:
      return D;
    case ConditionId::kA1K:
    case ConditionId::kC2:
      return K;
    case ConditionId::kC1:
      return a;
    default:
      return a * K;  // C4, C4p: alpha K - ...
  }
}

DesignConstraints::DesignConstraints(const DesignProblem& problem, const ScheduleFamily& family,
                                     const TrajectoryProfile& profile, int samples,
                                     const ExtraMargins& extra, int groups)
    : family_(family), profile_(profile), eps_(problem.eps), extra_(extra), samples_(samples) {
  std::string why;
  VIC_THROW_UNLESS(problem.IsValid(&why), why);
  VIC_THROW_UNLESS(family.omega_rad_per_s() == problem.omega_rad_per_s(),
                   "the family's omega (" << family.omega_rad_per_s()
                                          << " rad/s) is not the problem's gait's ("
                                          << problem.omega_rad_per_s() << " rad/s)");
  VIC_THROW_UNLESS(profile.gait_period_s == problem.gait.period_s && profile.samples() > 0 &&
                       profile.me_max_kg.size() == profile.me_min_kg.size() &&
                       profile.me_rate.size() == profile.me_min_kg.size() &&
                       std::abs(profile.step_s * profile.samples() - profile.gait_period_s) <=
                           1e-9 * profile.gait_period_s,
                   "the profile (" << profile.samples() << " samples of " << profile.step_s
                                   << " s over a gait period of " << profile.gait_period_s
                                   << " s) is not one of the problem's gait (period "
                                   << problem.gait.period_s << " s)");
  VIC_THROW_UNLESS(samples >= 1 && groups >= 1,
                   "samples = " << samples << ", groups = " << groups << ", expected >= 1");
  auto scale_of = [&](ConditionId id) { return ConditionScale(problem, id); };
  const double period = 2.0 * M_PI / family.omega_rad_per_s();
  for (int j = 0; j < samples; ++j) times_.push_back(period * j / samples);
  group_begin_ = Split(samples, groups);
  profile_group_begin_ = Split(profile.samples(), groups);
  for (ConditionId id : ScheduleConditions(problem.conditions)) {
    if (id == ConditionId::kC1) continue;
    conditions_.push_back(id);
    for (std::size_t g = 0; g + 1 < group_begin_.size(); ++g) {
      const double end = group_begin_[g + 1] < samples ? times_[group_begin_[g + 1]] : period;
      info_.push_back({id, times_[group_begin_[g]], end, scale_of(id)});
    }
  }
  info_.push_back({ConditionId::kC1, 0.0, period, scale_of(ConditionId::kC1)});
  std::vector<double> profile_times(profile.samples());
  for (int j = 0; j < profile.samples(); ++j) profile_times[j] = profile.step_s * j;
  design_table_ = MakeTable(times_, family.omega_rad_per_s(), family.harmonics());
  profile_table_ = MakeTable(profile_times, family.omega_rad_per_s(), family.harmonics());
  for (ConditionId id : {ConditionId::kA3Lower, ConditionId::kA3Upper}) {
    for (std::size_t g = 0; g + 1 < profile_group_begin_.size(); ++g) {
      info_.push_back({id, profile.step_s * profile_group_begin_[g],
                       profile.step_s * profile_group_begin_[g + 1], scale_of(id)});
    }
  }
  per_schedule_ = static_cast<int>(info_.size());
  if (family.switched()) {
    for (int i = 0; i < per_schedule_; ++i) info_.push_back(info_[i]);
  }
}

DesignConstraints::TrigTable DesignConstraints::MakeTable(const std::vector<double>& times,
                                                          double omega, int harmonics) {
  TrigTable t;
  t.harmonics = harmonics;
  for (double time : times) {
    for (int k = 1; k <= harmonics; ++k) {
      t.c.push_back(std::cos(k * omega * time));
      t.s.push_back(std::sin(k * omega * time));
    }
  }
  return t;
}

void DesignConstraints::Evaluate(const double* x, double* g) const { Evaluate(x, g, nullptr); }

void DesignConstraints::Evaluate(const double* x, double* g, double* jacobian) const {
  const int halves = family_.switched() ? 2 : 1;
  const int n = family_.size(), m = family_.schedule_size();
  for (int h = 0; h < halves; ++h) {
    Evaluate<double>(family_.Decode<double>(x + h * m), g + h * per_schedule_);
  }
  if (jacobian == nullptr) return;
  std::fill(jacobian, jacobian + static_cast<std::size_t>(size()) * n, 0.0);
  using Jet = ceres::Jet<double, kJacobianLanes>;
  std::vector<Jet> xj(m), gj(per_schedule_);
  for (int h = 0; h < halves; ++h) {
    for (int c = 0; c * kJacobianLanes < m; ++c) {
      SeedJetChunk<kJacobianLanes>(x + h * m, m, c, xj.data());
      Evaluate<Jet>(family_.Decode<Jet>(xj.data()), gj.data());
      for (int i = 0; i < per_schedule_; ++i) {
        double* row = jacobian + static_cast<std::size_t>(h * per_schedule_ + i) * n + h * m;
        for (int l = 0; l < kJacobianLanes && c * kJacobianLanes + l < m; ++l)
          row[c * kJacobianLanes + l] = gj[i].v[l];
      }
    }
  }
}

template <typename T>
void DesignConstraints::Evaluate(const ImpedanceScheduleT<T>& s, T* g) const {
  const int n_groups = static_cast<int>(group_begin_.size()) - 1;
  const int n_cond = static_cast<int>(conditions_.size());
  const int N = design_table_.harmonics;
  ScheduleState<T> x;
  for (int gi = 0; gi < n_groups; ++gi) {
    std::vector<SoftMin<T>> soft;
    for (int ci = 0; ci < n_cond; ++ci)
      soft.emplace_back(kSoftMinSharpness / info_[ci * n_groups + gi].scale);
    for (int j = group_begin_[gi]; j < group_begin_[gi + 1]; ++j) {
      // EvaluateScheduleState() with the table's cos and sin (SPEC 7).
      ResetScheduleState(s, &x);
      for (int k = 0; k < N; ++k) {
        AddScheduleHarmonic(s, k + 1, design_table_.c[j * N + k], design_table_.s[j * N + k], &x);
      }
      for (int ci = 0; ci < n_cond; ++ci) {
        const ConditionId id = conditions_[ci];
        soft[ci].Add(ConditionMargin(id, x, s.alpha, eps_ + extra_[ExtraMarginIndex(id)]));
      }
    }
    for (int ci = 0; ci < n_cond; ++ci) {
      const int k = ci * n_groups + gi;
      g[k] = -soft[ci].value() / info_[k].scale;
    }
  }
  int k = n_cond * n_groups;
  g[k] = -(s.alpha - T(eps_ + extra_[ExtraMarginIndex(ConditionId::kC1)])) / info_[k].scale;
  ++k;
  // Assumption 3 at the profile's times t_j = j T / n (the schedule repeats
  // every gait period, so one gait period covers the common period).
  const int n_pg = static_cast<int>(profile_group_begin_.size()) - 1;
  const double lower_eps = eps_ + extra_[ExtraMarginIndex(ConditionId::kA3Lower)];
  const double upper_eps = eps_ + extra_[ExtraMarginIndex(ConditionId::kA3Upper)];
  for (int gi = 0; gi < n_pg; ++gi) {
    const int lower_k = k + gi, upper_k = k + n_pg + gi;
    SoftMin<T> lower_soft(kSoftMinSharpness / info_[lower_k].scale),
        upper_soft(kSoftMinSharpness / info_[upper_k].scale);
    for (int j = profile_group_begin_[gi]; j < profile_group_begin_[gi + 1]; ++j) {
      Mat3<T> H = s.H.constant;
      for (int q = 0; q < std::min(N, s.H.harmonics()); ++q) {
        H += profile_table_.c[j * N + q] * s.H.cos_coeff[q] +
             profile_table_.s[j * N + q] * s.H.sin_coeff[q];
      }
      T lower, upper;
      Assumption3Margins(H, profile_.me_min_kg[j], profile_.me_max_kg[j], 0.0, &lower, &upper);
      lower_soft.Add(lower - T(lower_eps));
      upper_soft.Add(upper - T(upper_eps));
    }
    g[lower_k] = -lower_soft.value() / info_[lower_k].scale;
    g[upper_k] = -upper_soft.value() / info_[upper_k].scale;
  }
}

template void DesignConstraints::Evaluate<double>(const ImpedanceSchedule&, double*) const;
template void DesignConstraints::Evaluate<ceres::Jet<double, kJacobianLanes>>(
    const ImpedanceScheduleT<ceres::Jet<double, kJacobianLanes>>&,
    ceres::Jet<double, kJacobianLanes>*) const;

double DesignConstraints::MaxViolation(const double* x) const {
  std::vector<double> g(size());
  Evaluate(x, g.data());
  return *std::max_element(g.begin(), g.end());
}

std::vector<std::string> DesignConstraints::Describe(const double* g, double tolerance) const {
  struct Summary {
    ConditionId id;
    double worst = 0.0;  // in the condition's unit
    double worst_normalised = 0.0;
    int violated = 0, runs = 0;
    double begin_s = 0.0, end_s = 0.0;
  };
  std::vector<Summary> by_condition;
  for (int i = 0; i < size(); ++i) {
    const ConstraintInfo& c = info_[i];
    auto it = std::find_if(by_condition.begin(), by_condition.end(),
                           [&](const Summary& s) { return s.id == c.id; });
    if (it == by_condition.end()) {
      by_condition.push_back({c.id});
      it = by_condition.end() - 1;
    }
    ++it->runs;
    if (!(g[i] > tolerance)) continue;
    if (it->violated == 0) it->begin_s = c.begin_s;
    ++it->violated;
    it->end_s = c.end_s;
    it->worst = std::max(it->worst, g[i] * c.scale);
    it->worst_normalised = std::max(it->worst_normalised, g[i]);
  }
  std::vector<Summary> violated;
  for (const Summary& s : by_condition) {  // (a switched family's two sets merge here)
    if (s.violated > 0) violated.push_back(s);
  }
  // The most widely violated first: they are the binding ones; then the
  // larger deficit relative to the condition's scale.
  std::stable_sort(violated.begin(), violated.end(), [&](const Summary& a, const Summary& b) {
    if (a.violated != b.violated) return a.violated > b.violated;
    return a.worst_normalised > b.worst_normalised;
  });
  std::vector<std::string> out;
  for (const Summary& s : violated) {
    std::ostringstream m;
    m.precision(4);
    m << ConditionName(s.id) << " (" << ConditionFormula(s.id) << ") falls short of eps";
    const double extra = extra_[ExtraMarginIndex(s.id)];
    if (extra > 0.0) m << " + " << extra;
    m << " by up to " << s.worst << " " << ConditionUnit(s.id) << " (" << s.violated << " of "
      << s.runs << (s.runs == 1 ? " check" : " runs of samples") << ", t in [" << s.begin_s << ", "
      << s.end_s << ") s)";
    out.push_back(m.str());
  }
  return out;
}

}  // namespace vic::design
