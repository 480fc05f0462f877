// Hot path 1: one dynamics evaluation of the leg (docs/theory.md section 2).
#include <benchmark/benchmark.h>

#include "bench_legs.h"
#include "vic/leg_dynamics.h"

namespace {

// `Leg` is a LegModel or a PreparedLeg: EvaluateDynamics takes either.
template <typename Leg>
void DynamicsBenchmark(benchmark::State& state, const Leg& leg) {
  vic::Vector3d theta(0.1, 0.6, 1.2), thetad(0.5, -1.0, 2.0);
  vic::DynamicsTerms<double> terms;
  for (auto _ : state) {
    benchmark::DoNotOptimize(theta);
    vic::EvaluateDynamics(leg, theta, thetad, &terms);
    benchmark::DoNotOptimize(terms);
  }
}
void BM_EvaluateDynamics(benchmark::State& state) { DynamicsBenchmark(state, vic::PaperLeg()); }
BENCHMARK(BM_EvaluateDynamics);

// The general chain's implementation (bench_legs.h).
void BM_EvaluateDynamicsGeneralChain(benchmark::State& state) {
  DynamicsBenchmark(state, vic::bench::GeneralChainPaperLeg());
}
BENCHMARK(BM_EvaluateDynamicsGeneralChain);

// The same on a PreparedLeg, as one simulation step evaluates it.
void BM_EvaluateDynamicsGeneralChainPrepared(benchmark::State& state) {
  const vic::LegModel leg = vic::bench::GeneralChainPaperLeg();
  DynamicsBenchmark(state, vic::PreparedLeg(leg));
}
BENCHMARK(BM_EvaluateDynamicsGeneralChainPrepared);

// A chain whose turns are full matrices (bench_legs.h), prepared.
void BM_EvaluateDynamicsTiltedChainPrepared(benchmark::State& state) {
  const vic::LegModel leg = vic::bench::TiltedChainPaperLeg();
  DynamicsBenchmark(state, vic::PreparedLeg(leg));
}
BENCHMARK(BM_EvaluateDynamicsTiltedChainPrepared);

void BM_CoriolisMatrixChristoffel(benchmark::State& state) {
  const vic::LegModel leg = vic::PaperLeg();
  vic::Vector3d theta(0.1, 0.6, 1.2), thetad(0.5, -1.0, 2.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(theta);
    benchmark::DoNotOptimize(vic::CoriolisMatrix(leg, theta, thetad));
  }
}
BENCHMARK(BM_CoriolisMatrixChristoffel);

}  // namespace
