// Benchmarks of stability verification (docs/theory.md section 8-9): one condition check (the
// designer's constraint and the certifier's inner step), certifying every
// condition of the paper's Table 1 schedule over a period (target: 1 ms or
// less, since the designer certifies every candidate it accepts), the
// trajectory checks, and the gain-table fit.

#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include <cmath>
#include <random>

#include "bench_schedules.h"
#include "vic/certifier.h"
#include "vic/gain_table.h"
#include "vic/gait.h"
#include "vic/leg_model.h"
#include "vic/schedule.h"
#include "vic/stability_conditions.h"

namespace vic {
namespace {

// The designed-looking schedule of 5 full harmonics (bench_schedules.h).
ImpedanceSchedule FullSchedule() { return bench::FullSchedule(5); }

// One margin lambda_min(S(t)) - eps of a prepared condition: the
// certifier's inner step. Paper: diagonal, one harmonic.
void BM_PreparedMarginPaperC2(benchmark::State& state) {
  const PreparedCondition c(PaperSchedule(), ConditionId::kC2);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.Margin(t, 0.0));
    t += 1e-3;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PreparedMarginPaperC2);

// The same for a full symmetric C4 of 5 harmonics (closed-form 3x3 eigenvalue).
void BM_PreparedMarginFullC4(benchmark::State& state) {
  const PreparedCondition c(FullSchedule(), ConditionId::kC4);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.Margin(t, 0.0));
    t += 1e-3;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PreparedMarginFullC4);

// All 8 schedule-condition margins at one time from the schedule itself
// (the designer's constraint evaluation), double coefficients.
template <typename T>
void BM_AllMarginsAtOneTime(benchmark::State& state) {
  const ImpedanceScheduleT<T> s = FullSchedule().cast<T>();
  ConditionMargins<T> m;
  double t = 0.0;
  for (auto _ : state) {
    EvaluateConditionMargins(s, t, 1e-3, &m);
    benchmark::DoNotOptimize(m);
    t += 1e-3;
  }
  state.SetItemsProcessed(state.iterations() * kNumScheduleConditions);
}
BENCHMARK_TEMPLATE(BM_AllMarginsAtOneTime, double);
// With derivatives with respect to 16 coefficients (ceres::Jet<double, 16>).
BENCHMARK_TEMPLATE(BM_AllMarginsAtOneTime, ceres::Jet<double, 16>);

// Every condition of the rederived set (A1 x 3, C1-C4) of the paper's
// schedule over one period, from scratch (series built, bounds, grid, proof).
void BM_CertifyPaperRederived(benchmark::State& state) {
  const ImpedanceSchedule s = PaperSchedule();
  const CertifierOptions o;
  for (auto _ : state) {
    const auto r = CertifySchedule(s, ConditionSet::kRederived, o);
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_CertifyPaperRederived)->Unit(benchmark::kMicrosecond);

// Both sets (adds C4p, violated on [0.98, 2.98] s: crossings located to
// the interval tolerance).
void BM_CertifyPaperBoth(benchmark::State& state) {
  const ImpedanceSchedule s = PaperSchedule();
  const CertifierOptions o;
  for (auto _ : state) {
    const auto r = CertifySchedule(s, ConditionSet::kBoth, o);
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_CertifyPaperBoth)->Unit(benchmark::kMicrosecond);

// The rederived set of the 5-harmonic full schedule.
void BM_CertifyFullRederived(benchmark::State& state) {
  const ImpedanceSchedule s = FullSchedule();
  const CertifierOptions o;
  for (auto _ : state) {
    const auto r = CertifySchedule(s, ConditionSet::kRederived, o);
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_CertifyFullRederived)->Unit(benchmark::kMicrosecond);

// M_e and Mdot_e along the paper's gait at 1 ms (IK + dynamics per sample);
// computed once per leg and gait.
void BM_TrajectoryProfilePaper(benchmark::State& state) {
  const LegModel leg = PaperLeg();
  const CycloidGait gait{GaitParameters{}};
  TrajectoryProfile p;
  for (auto _ : state) {
    ComputeTrajectoryProfile(leg, gait, 1e-3, &p, nullptr);
    benchmark::DoNotOptimize(p.me_min_kg.data());
  }
}
BENCHMARK(BM_TrajectoryProfilePaper)->Unit(benchmark::kMicrosecond);

// Assumption 3 (both sides, 4001 samples) and Theorem 1 (1001 samples) on a
// precomputed profile in the sampled fast mode: the per-schedule cost of
// the sampled trajectory checks.
void BM_TrajectoryChecksPaper(benchmark::State& state) {
  const ImpedanceSchedule s = PaperSchedule();
  TrajectoryProfile p;
  ComputeTrajectoryProfile(PaperLeg(), CycloidGait(GaitParameters{}), 1e-3, &p, nullptr);
  CertifierOptions o;
  o.certify_trajectory = false;
  const Matrix3d X = 0.01 * Matrix3d::Identity();
  for (auto _ : state) {
    const ConditionResult a = CheckAssumption3(s, p, false, o);
    const ConditionResult b = CheckAssumption3(s, p, true, o);
    const ConditionResult c = CheckTheorem1(X, p, o);
    benchmark::DoNotOptimize(a.lowest_sample_margin + b.lowest_sample_margin +
                             c.lowest_sample_margin);
  }
}
BENCHMARK(BM_TrajectoryChecksPaper)->Unit(benchmark::kMicrosecond);

// The worst margin's enclosure of C2 (margin_enclosure.h) on a full
// schedule of N harmonics: one Weyl check, its enclosure refined to 1e-9
// relative included. Argument: N.
void BM_CertifyC2WithEnclosure(benchmark::State& state) {
  const ImpedanceSchedule s = bench::FullSchedule(static_cast<int>(state.range(0)));
  const CertifierOptions o;
  int evaluations = 0;
  for (auto _ : state) {
    const ConditionResult r = CertifyCondition(s, ConditionId::kC2, o);
    evaluations = r.enclosure_evaluations;
    benchmark::DoNotOptimize(r.worst_margin);
  }
  state.counters["enclosure_evaluations"] = evaluations;
}
BENCHMARK(BM_CertifyC2WithEnclosure)
    ->ArgName("N")
    ->Arg(5)
    ->Arg(64)
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);

// Assumption 3 (lower side) and Theorem 1 certified for all t on the
// desired motion (trajectory_certifier.h, tube 0): the interval enclosures
// of M_e over the pieces of the paper's gait, and their splits.
void BM_CertifyTrajectoryPaper(benchmark::State& state) {
  const ImpedanceSchedule s =
      ConstantSchedule(0.2 * Matrix3d::Identity(), 20.0 * Matrix3d::Identity(),
                       400.0 * Matrix3d::Identity(), 2.0, 2.0 * M_PI);
  TrajectoryProfile p;
  ComputeTrajectoryProfile(PaperLeg(), CycloidGait(GaitParameters{}), 1e-3, &p, nullptr);
  CertifierOptions o;
  o.certify_trajectory = true;
  for (auto _ : state) {
    const ConditionResult a = CheckAssumption3(s, p, false, o);
    const ConditionResult c = CheckTheorem1(0.01 * Matrix3d::Identity(), p, o);
    benchmark::DoNotOptimize(a.worst_margin + c.worst_margin);
  }
}
BENCHMARK(BM_CertifyTrajectoryPaper)->Unit(benchmark::kMillisecond);

// The least-squares fit of a 4000-row table (the paper's at 1 kHz), with
// the automatic harmonic choice up to the default cap of 32.
void BM_FitPaperTable(benchmark::State& state) {
  const ImpedanceSchedule s = PaperSchedule();
  GainTable table;
  table.period_s = s.period_s();
  table.alpha = s.alpha;
  for (int i = 0; i < 4000; ++i) {
    const double t = i * table.period_s / 4000;
    table.time_s.push_back(t);
    table.H.push_back(s.H.Evaluate(s.omega_rad_per_s, t));
    table.D.push_back(s.D.Evaluate(s.omega_rad_per_s, t));
    table.K.push_back(s.K.Evaluate(s.omega_rad_per_s, t));
  }
  GainTableFit fit;
  for (auto _ : state) {
    FitGainTable(table, GainTableFitOptions{}, &fit, nullptr);
    benchmark::DoNotOptimize(fit.harmonics);
  }
}
BENCHMARK(BM_FitPaperTable)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vic
