// Hot paths 2 and 3: one closed-loop RK4 step (plant, controller, observer)
// and one simulated second at dt = 1e-4 s.
#include <benchmark/benchmark.h>

#include "bench_legs.h"
#include "vic/sim/closed_loop.h"
#include "vic/sim/simulator.h"

namespace {

using vic::sim::ClosedLoop;
using vic::sim::Scenario;
using vic::sim::StageOutputs;
using vic::sim::State;

// One RK4 step from mid-swing as the simulation loop takes it: k1 plus the
// three further stage evaluations, each of which evaluates plant and
// controller (continuous control); k1's time inputs come from the previous
// step's last stage, as in the loop between phase switches.
// `leg`: the plant and the controller's model, if not the paper's leg (a
// general chain of bench_legs.h, against the paper chain's closed form).
void StepBenchmark(benchmark::State& state, bool share, const vic::LegModel* leg = nullptr) {
  Scenario s = vic::sim::PaperScenario(true);
  s.controller.share_plant_model = share;
  if (leg) {
    s.plant = *leg;
    s.controller_model = s.plant;
  }
  ClosedLoop<double> loop(s, s.schedule);
  State<double> x = vic::sim::InitialState<double>(s);
  const double t = 0.1, h = 1e-4;
  State<double> k1, next;
  StageOutputs<double> out;
  vic::sim::StageInputs<double> start = loop.InputsAt(t, t + 0.5 * h), end;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    loop.Derivative(start, x, &k1, &out);
    loop.Step(t, h, x, k1, &next, &end);
    benchmark::DoNotOptimize(next);
    benchmark::DoNotOptimize(end);
  }
}

void BM_ClosedLoopStepOwnModel(benchmark::State& state) { StepBenchmark(state, false); }
void BM_ClosedLoopStepSharedModel(benchmark::State& state) { StepBenchmark(state, true); }
void BM_ClosedLoopStepGeneralChain(benchmark::State& state) {
  const vic::LegModel leg = vic::bench::GeneralChainPaperLeg();
  StepBenchmark(state, false, &leg);
}
void BM_ClosedLoopStepTiltedChain(benchmark::State& state) {
  const vic::LegModel leg = vic::bench::TiltedChainPaperLeg();
  StepBenchmark(state, false, &leg);
}
BENCHMARK(BM_ClosedLoopStepOwnModel);
BENCHMARK(BM_ClosedLoopStepSharedModel);
BENCHMARK(BM_ClosedLoopStepGeneralChain);
BENCHMARK(BM_ClosedLoopStepTiltedChain);

void BM_SimulateOneSecond(benchmark::State& state) {
  Scenario s = vic::sim::PaperScenario(true);
  s.controller.share_plant_model = state.range(0) != 0;
  for (auto _ : state) {
    std::string failure;
    benchmark::DoNotOptimize(vic::sim::SimulateMetrics(s, &failure));
  }
  state.SetLabel(state.range(0) ? "shared model, metrics only" : "own model, metrics only");
}
BENCHMARK(BM_SimulateOneSecond)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
