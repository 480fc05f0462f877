#pragma once
// TrackingObjective::RunScenario(), the run behind every evaluation: shared
// by objective.cc (values, the Jacobian) and objective_gradient.cc (forward
// chunks and the adjoint), which instantiate it on their scalars. Internal
// header.

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "vic/designer/autodiff.h"
#include "vic/designer/objective.h"
#include "vic/designer/schedule_family.h"
#include "vic/numerics.h"
#include "vic/sim/closed_loop.h"

namespace vic::design {

/// The schedules of forward pass `chunk` at x: x seeded by SeedJetChunk
/// (the variables of the chunk get one derivative lane each) and decoded;
/// `stance` also for a switched family (else left as it is).
template <typename Jet>
void DecodeJetChunk(const ScheduleFamily& family, const double* x, int chunk,
                    ImpedanceScheduleT<Jet>* s, ImpedanceScheduleT<Jet>* stance) {
  std::vector<Jet> xj(family.size());
  SeedJetChunk<kJacobianLanes>(x, family.size(), chunk, xj.data());
  *s = family.Decode<Jet>(xj.data());
  if (family.switched()) *stance = family.DecodeStance<Jet>(xj.data());
}

// A sample time closer than this to a step start (relative to dt) is that
// step start: the simulator's clock accumulates round-off over many steps.
inline constexpr double kSampleTimeTolerance = 1e-6;

template <typename T, typename Record, typename TickHook>
ScenarioRun TrackingObjective::RunScenario(int index, const ImpedanceScheduleT<T>& s,
                                           const ImpedanceScheduleT<T>* stance, Record&& record,
                                           Trace* trace, Maxima<T>* maxima, TickHook&& tick_hook,
                                           const EngineRun* engine) const {
  const sim::Scenario& sc = scenarios_[index];
  const double interval = sample_interval_s_[index];
  const int N = sample_count_[index];
  const double tol = kSampleTimeTolerance * sc.integration.dt_s;
  const double w_f = problem_.weights.force_error_m2_per_N2;
  const double w_tau = problem_.weights.effort_m2_per_N2m2;
  const double w_c = problem_.weights.contact_force_m2_per_N2;
  const double stance_weight = problem_.weights.stance_weight;
  const bool ground = sc.environment.kind == sim::EnvironmentKind::kGround;
  // A problem with a body: a stance-force scenario carries the body's share
  // and has no ground to press into, and on ground the hip rides on the
  // slider carrying it, so in either the normal-axis error in stance is the
  // leg giving way under the share (the body's sag, docs/theory.md section
  // 10): raised ground lifts the body instead of being pressed into.
  const bool carries_load =
      problem_.body &&
      (sc.environment.kind == sim::EnvironmentKind::kStanceForce || sc.environment.slider());
  const double sag_allowance = problem_.body ? problem_.body->max_sag_m : 0.0;
  // On the slider the ground carries the weight of the body's share and the
  // leg in stance; only the force beyond it is pressing (N, up).
  const double carried_weight_N =
      sc.environment.slider()
          ? (sc.environment.body_mass_kg + LegMass(sc.plant)) * kGravity_m_per_s2
          : 0.0;
  ScenarioRun run;
  double sum_f2 = 0.0, sum_total = 0.0;
  int k = 0;
  auto sink = [&](double t, const sim::State<T>& x, const sim::StageOutputs<T>& o, double) {
    double f_norm2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      f_norm2 += ScalarValue(o.force[i]) * ScalarValue(o.force[i]);
      const double tau = std::abs(ScalarValue(o.tau[i]));
      if (tau > run.max_torque_Nm[i]) {
        run.max_torque_Nm[i] = tau;
        if (maxima) {
          maxima->value[1 + i] = ScalarValue(o.tau[i]) < 0.0 ? T(-o.tau[i]) : T(o.tau[i]);
          maxima->at[1 + i] = maxima->interval;
        }
      }
    }
    const double f_norm = std::sqrt(f_norm2);
    if (f_norm > run.peak_contact_force_N) {
      run.peak_contact_force_N = f_norm;
      // |f| > 0 here, so its derivative is finite.
      using std::sqrt;
      if (maxima) {
        maxima->value[0] = sqrt(o.force.squaredNorm());
        maxima->at[0] = maxima->interval;
      }
    }
    while (k < N && t >= k * interval - tol) {
      // docs/theory.md section 10: the error that counts as tracking (objective.h).
      const bool swing = o.desired.swing;
      Vec3<T> e = o.plant.terms.foot_H - o.desired.position_H.template cast<T>();
      double e2_all = 0.0;
      for (int i = 0; i < 3; ++i) e2_all += ScalarValue(e[i]) * ScalarValue(e[i]);
      if (!swing) {
        if (!carries_load) {
          e[2] = T(0.0);
        } else if (ScalarValue(e[2]) > 0.0) {
          // The body's sag counts beyond the stated allowance only.
          e[2] = ScalarValue(e[2]) > sag_allowance ? e[2] - T(sag_allowance) : T(0.0);
        }
      } else if (ground) {
        // The ground in frame H: the body may be held off its nominal
        // height until mid-swing (the slider).
        const double z_g = sim::GroundUnderFoot(sc, k * interval).height_m - ScalarValue(x.zb);
        if (o.desired.position_H[2] < z_g) {
          // The desired path runs into the ground: only rising above the
          // ground counts.
          const T above = o.plant.terms.foot_H[2] - T(z_g);
          e[2] = ScalarValue(above) > 0.0 ? above : T(0.0);
        }
      }
      const Vec3<T> fe = o.force - o.force_hat;
      const double w_p = swing ? 1.0 : stance_weight;
      // w_c prices pressing into the ground; in stance, a stance-force
      // scenario's force is prescribed (the body's share) and the slider's
      // carries the body, which no gain can change.
      Vec3<T> priced = o.force;
      if (carries_load && !swing) {
        if (carried_weight_N > 0.0) {
          priced[2] -= carried_weight_N;
        } else {
          priced.setZero();
        }
      }
      record(k, w_p, e, fe, priced, o.tau);
      if constexpr (std::is_same_v<T, double>) {
        if (trace) {
          trace->push_back({k * interval, o.desired.position_H, o.plant.terms.foot_H, o.force,
                            o.force_hat, o.tau, o.desired.swing});
        }
      }
      double e2 = 0.0, f2 = 0.0, tau2 = 0.0;
      for (int i = 0; i < 3; ++i) {
        e2 += ScalarValue(e[i]) * ScalarValue(e[i]);
        f2 += ScalarValue(fe[i]) * ScalarValue(fe[i]);
        tau2 += ScalarValue(o.tau[i]) * ScalarValue(o.tau[i]);
      }
      if (swing) {
        run.swing_sum_square_m2 += e2;
        ++run.swing_samples;
      } else {
        const double counted_z = carries_load ? ScalarValue(e[2]) : 0.0;
        run.stance_sum_square_m2 += e2 - counted_z * counted_z;  // along the ground (x, y)
        ++run.stance_samples;
        if (carries_load) {
          const double sag = ScalarValue(o.plant.terms.foot_H[2]) - o.desired.position_H[2];
          run.max_body_sag_m = std::max(run.max_body_sag_m, sag);
        }
      }
      sum_f2 += f2;
      double priced2 = 0.0;
      for (int i = 0; i < 3; ++i) priced2 += ScalarValue(priced[i]) * ScalarValue(priced[i]);
      sum_total += w_p * (e2 + w_f * f2 + w_c * priced2 + w_tau * tau2);
      run.max_error_m = std::max(run.max_error_m, std::sqrt(e2_all));
      ++k;
    }
  };
  sim::RunFailure failure;
  if constexpr (std::is_same_v<T, double>) {
    failure = engine ? (*engine)(sc, s, stance, sink)
                     : sim::RunClosedLoop<T>(sc, s, sink, stance, tick_hook);
  } else {
    failure = sim::RunClosedLoop<T>(sc, s, sink, stance, tick_hook);
  }
  run.samples = k;
  run.ok = !failure.failed && k == N;
  if (failure.failed) {
    run.failure = failure.message;
  } else if (k != N) {
    run.failure =
        "the run ended after " + std::to_string(k) + " of " + std::to_string(N) + " samples";
  }
  if (k > 0) {
    run.mean_square = sum_total / N;
    run.rms_error_m = std::sqrt((run.swing_sum_square_m2 + run.stance_sum_square_m2) / k);
    run.rms_force_error_N = std::sqrt(sum_f2 / k);
  }
  if (run.swing_samples > 0)
    run.swing_rms_error_m = std::sqrt(run.swing_sum_square_m2 / run.swing_samples);
  if (run.stance_samples > 0)
    run.stance_tangential_rms_error_m = std::sqrt(run.stance_sum_square_m2 / run.stance_samples);
  return run;
}

template <typename V, typename Put>
void TrackingObjective::WriteResiduals(int i, int k, double w_p, const V& e, const V& fe,
                                       const V& f, const V& tau, Put&& put) const {
  const ObjectiveWeights& wt = problem_.weights;
  const double w = std::sqrt(w_p * problem_.scenarios[i].weight / sample_count_[i]);
  int row = residual_offset_[i] + k * per_sample_;
  for (int q = 0; q < 3; ++q) put(row++, w * e[q]);
  if (wt.force_error_m2_per_N2 > 0.0) {
    const double s = w * std::sqrt(wt.force_error_m2_per_N2);
    for (int q = 0; q < 3; ++q) put(row++, s * fe[q]);
  }
  if (wt.contact_force_m2_per_N2 > 0.0) {
    const double s = w * std::sqrt(wt.contact_force_m2_per_N2);
    for (int q = 0; q < 3; ++q) put(row++, s * f[q]);
  }
  if (wt.effort_m2_per_N2m2 > 0.0) {
    const double s = w * std::sqrt(wt.effort_m2_per_N2m2);
    for (int q = 0; q < 3; ++q) put(row++, s * tau[q]);
  }
}

}  // namespace vic::design
