// The designer's costs: simulations per second of the default problem's
// objective, one Jacobian of its tracking residuals, one evaluation of the
// cheap constraints, a closed-loop run on Jets of several sizes (which sets
// kJacobianLanes), and the whole default design (search, certification,
// validation; the exports and plots of `vic design` come on top: measure
// those with /usr/bin/time -v build/vic design).
#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include "vic/designer/autodiff.h"
#include "vic/designer/design_constraints.h"
#include "vic/designer/designer.h"
#include "vic/designer/objective.h"
#include "vic/designer/schedule_family.h"
#include "vic/designer/thread_pool.h"
#include "vic/io/design_problem_yaml.h"
#include "vic/sim/closed_loop.h"

namespace {

using vic::design::DesignProblem;

const DesignProblem& Problem() {
  static const DesignProblem p = vic::io::DefaultDesignProblem();
  return p;
}

vic::ImpedanceSchedule Start(const DesignProblem& p) {
  const vic::design::StartGains& s = *p.start;
  return vic::ConstantSchedule(
      s.H_kg * vic::Matrix3d::Identity(), s.D_N_s_per_m * vic::Matrix3d::Identity(),
      s.K_N_per_m * vic::Matrix3d::Identity(), s.alpha_per_s, p.omega_rad_per_s());
}

double SimulatedSeconds(const DesignProblem& p) {
  double total = 0.0;
  for (const auto& d : p.scenarios) total += d.scenario.integration.duration_s;
  return total;
}

// One objective evaluation of the default problem at the design step: all
// its scenarios, in parallel on `threads` threads. Items are scenario runs.
void BM_DefaultObjective(benchmark::State& state) {
  const DesignProblem& p = Problem();
  vic::design::ThreadPool pool(static_cast<int>(state.range(0)));
  // range(1): the step in units of the problem's design step (1 or 2).
  const double dt = p.search.design_dt_s * static_cast<double>(state.range(1));
  const vic::design::TrackingObjective objective(p, dt, &pool);
  const vic::ImpedanceSchedule s = Start(p);
  for (auto _ : state) benchmark::DoNotOptimize(objective.Evaluate(s));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(p.scenarios.size()));
  state.counters["sim_s_per_s"] = benchmark::Counter(
      SimulatedSeconds(p) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel("dt " + std::to_string(dt) + " s, threads " + std::to_string(state.range(0)));
}
BENCHMARK(BM_DefaultObjective)
    ->ArgsProduct({{1, 2}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same at the scenarios' own step (validation, 1e-4 s).
void BM_DefaultValidationRun(benchmark::State& state) {
  const DesignProblem& p = Problem();
  vic::design::ThreadPool pool(2);
  const vic::design::TrackingObjective objective(p, 0.0, &pool);
  const vic::ImpedanceSchedule s = Start(p);
  for (auto _ : state) benchmark::DoNotOptimize(objective.Evaluate(s));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(p.scenarios.size()));
}
BENCHMARK(BM_DefaultValidationRun)->Unit(benchmark::kMillisecond)->UseRealTime();

// Residuals and their exact Jacobian (28 decision variables: 7 Jet chunks
// per scenario), 2 threads.
void BM_DefaultJacobian(benchmark::State& state) {
  const DesignProblem& p = Problem();
  vic::design::ThreadPool pool(2);
  const vic::design::TrackingObjective objective(p, p.search.design_dt_s, &pool);
  const vic::design::ScheduleFamily family(p.family, p.bounds, p.omega_rad_per_s());
  std::vector<double> x;
  family.Encode(Start(p), &x, nullptr);
  std::vector<double> r(objective.residual_count()),
      J(static_cast<std::size_t>(objective.residual_count()) * family.size());
  for (auto _ : state) {
    benchmark::DoNotOptimize(objective.Residuals(family, x.data(), r.data(), J.data(), nullptr));
  }
  state.SetLabel(std::to_string(family.size()) + " variables, " +
                 std::to_string(objective.residual_count()) + " residuals");
}
BENCHMARK(BM_DefaultJacobian)->Unit(benchmark::kMillisecond)->UseRealTime();

// The search's unit of work: J and its exact gradient dJ/dx for the default
// family (82 variables), no Jacobian formed, by each method: forward-mode
// Jets (kJacobianLanes variables a pass: 11 passes per scenario) and the
// adjoint of the control loop (2 passes per scenario, then the backward
// sweep), on 1 and 2 threads. Compare with BM_DefaultObjective (one plain
// evaluation) for a gradient's cost in evaluations.
void BM_DefaultObjectiveGradient(benchmark::State& state) {
  const DesignProblem& p = Problem();
  vic::design::ThreadPool pool(static_cast<int>(state.range(0)));
  vic::design::TrackingObjective objective(p, p.search.design_dt_s, &pool);
  const bool adjoint = state.range(1) != 0;
  objective.set_gradient_mode(adjoint ? vic::design::TrackingObjective::GradientMode::kAdjoint
                                      : vic::design::TrackingObjective::GradientMode::kForward);
  const vic::design::ScheduleFamily family(p.family, p.bounds, p.omega_rad_per_s());
  std::vector<double> x;
  family.Encode(Start(p), &x, nullptr);
  std::vector<double> grad(family.size());
  double J = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        objective.Gradient(family, x.data(), &J, grad.data(), nullptr, nullptr));
  }
  state.SetLabel(std::string(adjoint ? "adjoint" : "forward") + ", " +
                 std::to_string(family.size()) + " variables, threads " +
                 std::to_string(state.range(0)));
}
BENCHMARK(BM_DefaultObjectiveGradient)
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The default problem's cheap constraints at its start, for the two
// benchmarks below.
struct CheapConstraintsAtStart {
  CheapConstraintsAtStart()
      : family(Problem().family, Problem().bounds, Problem().omega_rad_per_s()),
        profile(Profile()),
        constraints(Problem(), family, profile, Problem().design_samples,
                    vic::design::ExtraMargins{}) {
    family.Encode(Start(Problem()), &x, nullptr);
  }
  static vic::TrajectoryProfile Profile() {
    const DesignProblem& p = Problem();
    vic::TrajectoryProfile profile;
    vic::ComputeTrajectoryProfile(p.leg, vic::CycloidGait(p.gait), p.trajectory_step_s, &profile,
                                  nullptr);
    return profile;
  }
  const vic::design::ScheduleFamily family;
  const vic::TrajectoryProfile profile;
  const vic::design::DesignConstraints constraints;
  std::vector<double> x;
};

void BM_CheapConstraints(benchmark::State& state) {
  const CheapConstraintsAtStart f;
  const vic::design::DesignConstraints& c = f.constraints;
  std::vector<double> g(c.size());
  std::vector<double> jac(static_cast<std::size_t>(c.size()) * f.family.size());
  const bool with_jacobian = state.range(0) != 0;
  for (auto _ : state) {
    c.Evaluate(f.x.data(), g.data(), with_jacobian ? jac.data() : nullptr);
    benchmark::DoNotOptimize(g);
  }
  state.SetLabel(std::to_string(c.size()) + " constraints, " +
                 std::to_string(Problem().design_samples) + " design samples, " +
                 std::to_string(f.profile.samples()) + " gait samples" +
                 (with_jacobian ? ", with Jacobian" : ""));
}
BENCHMARK(BM_CheapConstraints)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// What the chain-rule Jacobian above replaced: forward-mode Jets through the
// whole sample pass, kJacobianLanes variables at a time (the tests' reference).
void BM_CheapConstraintsForwardModeJacobian(benchmark::State& state) {
  const CheapConstraintsAtStart f;
  const int n = f.family.size();
  using Jet = ceres::Jet<double, vic::design::kJacobianLanes>;
  std::vector<Jet> xj(n), gj(f.constraints.size());
  for (auto _ : state) {
    for (int chunk = 0; chunk * vic::design::kJacobianLanes < n; ++chunk) {
      vic::SeedJetChunk<vic::design::kJacobianLanes>(f.x.data(), n, chunk, xj.data());
      f.constraints.Evaluate<Jet>(f.family.Decode<Jet>(xj.data()), gj.data());
    }
    benchmark::DoNotOptimize(gj);
  }
}
BENCHMARK(BM_CheapConstraintsForwardModeJacobian)->Unit(benchmark::kMicrosecond);

// The default problem's ground scenario (2 s at the design step) on
// ceres::Jet<double, N>: the cost per derivative lane sets kJacobianLanes.
template <int N>
void BM_GroundScenarioOnJet(benchmark::State& state) {
  const DesignProblem& p = Problem();
  vic::sim::Scenario s = p.scenarios[1].scenario;
  s.integration.dt_s = p.search.design_dt_s;
  using Jet = ceres::Jet<double, N>;
  vic::ImpedanceScheduleT<Jet> schedule = Start(p).template cast<Jet>();
  for (int i = 0; i < N; ++i) schedule.K.constant(i % 3, i % 3).v[i] = 1.0;
  for (auto _ : state) {
    Jet sum(0.0);
    vic::sim::RunClosedLoop<Jet>(
        s, schedule,
        [&](double, const vic::sim::State<Jet>&, const vic::sim::StageOutputs<Jet>& o, double h) {
          sum +=
              (o.plant.terms.foot_H - o.desired.position_H.template cast<Jet>()).squaredNorm() * h;
        });
    benchmark::DoNotOptimize(sum);
  }
  state.SetLabel(std::to_string(N) + " lanes");
}
void BM_GroundScenarioOnDouble(benchmark::State& state) {
  const DesignProblem& p = Problem();
  vic::sim::Scenario s = p.scenarios[1].scenario;
  s.integration.dt_s = p.search.design_dt_s;
  const vic::ImpedanceSchedule schedule = Start(p);
  for (auto _ : state) {
    double sum = 0.0;
    vic::sim::RunClosedLoop<double>(
        s, schedule,
        [&](double, const vic::sim::State<double>&, const vic::sim::StageOutputs<double>& o,
            double h) { sum += (o.plant.terms.foot_H - o.desired.position_H).squaredNorm() * h; });
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_GroundScenarioOnDouble)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_GroundScenarioOnJet, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_GroundScenarioOnJet, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_GroundScenarioOnJet, 8)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_GroundScenarioOnJet, 28)->Unit(benchmark::kMillisecond);

// The whole default design: constant, switched and variable searches, certification,
// validation and the paper's Table 1 assessment (no files).
void BM_DefaultDesign(benchmark::State& state) {
  const DesignProblem& p = Problem();
  for (auto _ : state) {
    const vic::design::DesignResult r = vic::design::Design(p, nullptr);
    benchmark::DoNotOptimize(r.ratio_to_constant);
    state.counters["ratio"] = r.ratio_to_constant;
    state.counters["ratio_switched"] = r.ratio_to_switched;
    state.counters["simulations"] = static_cast<double>(r.simulations);
  }
}
BENCHMARK(BM_DefaultDesign)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
