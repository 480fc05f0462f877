// TrackingObjective::Gradient(): dJ/dx by forward chunks or by the adjoint
// of the control loop, whichever costs fewer Jet passes.
//
// The adjoint. At a fixed controller rate the schedule enters a run only
// through the gains g_k the controller reads at tick k (9 diagonal or 18
// symmetric entries of H, D, K). Let S_k = (theta, thetad, z, tau_held) be
// the state at tick k before its update (12 numbers). Everything a run
// computes from tick k to tick k+1 (S_{k+1}, the squared residuals of the
// samples in between and any new maximum of |f| or |tau_i|) is a function
// of (S_k, g_k) alone. The forward pass therefore runs the scenario on Jets
// whose lanes are (S_k, g_k), reseeded at every tick, and keeps for each
// interval the local Jacobian [A_k B_k] = dS_{k+1}/d(S_k, g_k) and the local
// gradient (c_k^S, c_k^g) of its squared residuals. The backward sweep
//
//   lambda_K = 0,  (lambda_k, gbar_k) = (c_k^S, c_k^g) + [A_k B_k]^T lambda_{k+1}
//
// gives gbar_k = dJ/dg_k, and since g_k = C0 + sum_h (Cc_h cos(h w t_k) +
// Cs_h sin(h w t_k)) is linear in the schedule's coefficients, dJ/dx =
// (dC/dx)^T sum_k basis(t_k) gbar_k, with dC/dx from one forward-mode
// decode. The maxima are outputs of the same sweep, seeded at the interval
// where each occurred. The result equals the forward-mode gradient to
// round-off (tested): both differentiate the same discrete computation.

#include <ceres/jet.h>

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "objective_run.h"
#include "vic/designer/objective.h"
#include "vic/numerics.h"
#include "vic/sim/closed_loop.h"

namespace vic::design {
namespace {

using Jet = ceres::Jet<double, kJacobianLanes>;

// S_k: theta (0-2), thetad (3-5), observer state z (6-8), held torque (9-11).
constexpr int kStateLanes = 12;
// J and the four maxima (peak |f|, max |tau_1..3|): the sweep's outputs.
constexpr int kOutputs = 5;

struct GainEntry {
  int m, i, j;  ///< matrix (0 H, 1 D, 2 K) and entry, i <= j
};

// The gain entries the family can vary: the diagonal, and for a full family
// the upper triangle (each lane stands for (i, j) and (j, i) together).
std::vector<GainEntry> GainEntries(MatrixStructure structure) {
  std::vector<GainEntry> out;
  for (int m = 0; m < 3; ++m) {
    for (int i = 0; i < 3; ++i) out.push_back({m, i, i});
    if (structure == MatrixStructure::kFull) {
      out.push_back({m, 0, 1});
      out.push_back({m, 0, 2});
      out.push_back({m, 1, 2});
    }
  }
  return out;
}

Mat3<Jet>& GainMatrix(ImpedanceGains<Jet>& g, int m) { return m == 0 ? g.H : m == 1 ? g.D : g.K; }

template <typename T>
const FourierMatrixSeries<T>& Series(const ImpedanceScheduleT<T>& s, int m) {
  return m == 0 ? s.H : m == 1 ? s.D : s.K;
}

int Chunks(int lanes) { return (lanes + kJacobianLanes - 1) / kJacobianLanes; }

}  // namespace

/// One forward pass of the adjoint: the lanes chunk * kJacobianLanes + l
/// of (S_k, g_k) at every tick.
struct TrackingObjective::AdjointPass {
  ScenarioRun run;
  /// Per interval k < K - 1: dS_{k+1}/d(lanes), kStateLanes x kJacobianLanes
  /// row-major.
  std::vector<double> jacobian;
  /// Per interval k < K: d(sum of its squared residuals)/d(lanes).
  std::vector<double> local;
  std::vector<double> tick_s;        ///< t_k
  std::vector<char> stance_gains;    ///< tick k read the stance schedule (switched)
  double maxima[4][kJacobianLanes];  ///< d(maximum q)/d(lanes of its interval)
  long at[4] = {0, 0, 0, 0};         ///< the interval of maximum q
};

int TrackingObjective::AdjointPasses(int i, const ScheduleFamily& family) const {
  if (gradient_mode_ == GradientMode::kForward) return 0;
  if (scenarios_[i].controller.rate_Hz <= 0.0) return 0;  // gains enter at every stage
  const int passes = Chunks(kStateLanes + static_cast<int>(GainEntries(family.structure()).size()));
  if (gradient_mode_ == GradientMode::kAdjoint) return passes;
  return passes < Chunks(family.size()) ? passes : 0;
}

void TrackingObjective::RunAdjointPass(int i, const ScheduleFamily& family, const double* x,
                                       int chunk, AdjointPass* out) const {
  const std::vector<GainEntry> entries = GainEntries(family.structure());
  // The schedules as constant Jets: only the tick gains carry lanes.
  const ImpedanceScheduleT<Jet> s = family.Decode<double>(x).cast<Jet>();
  ImpedanceScheduleT<Jet> stance;
  if (family.switched()) stance = family.DecodeStance<double>(x).cast<Jet>();
  auto seeded = [chunk](const Jet& value, int lane) {
    Jet j(value.a);
    if (lane / kJacobianLanes == chunk) j.v[lane % kJacobianLanes] = 1.0;
    return j;
  };
  Jet interval_sum(0.0);
  ImpedanceGains<Jet> tick_gains;
  Maxima<Jet> maxima;
  auto close_interval = [&] {
    for (int l = 0; l < kJacobianLanes; ++l) out->local.push_back(interval_sum.v[l]);
    interval_sum = Jet(0.0);
  };
  auto hook = [&](long tick, double t, sim::State<Jet>* state, sim::ClosedLoop<Jet>* loop) {
    Vec3<Jet> held = loop->held_torque();
    Vec3<Jet>* parts[4] = {&state->theta, &state->thetad, &state->z, &held};
    if (tick > 0) {
      close_interval();
      for (int p = 0; p < 4; ++p) {
        for (int r = 0; r < 3; ++r) {
          for (int l = 0; l < kJacobianLanes; ++l) out->jacobian.push_back((*parts[p])[r].v[l]);
        }
      }
    }
    for (int p = 0; p < 4; ++p) {
      for (int r = 0; r < 3; ++r) (*parts[p])[r] = seeded((*parts[p])[r], 3 * p + r);
    }
    loop->set_held_torque(held);
    // The phase ControlUpdate() reads its gains in (the same evaluation).
    const bool swing = loop->gait().Evaluate(t).swing;
    tick_gains = loop->GainsAt(t, swing);
    for (std::size_t q = 0; q < entries.size(); ++q) {
      Mat3<Jet>& M = GainMatrix(tick_gains, entries[q].m);
      const Jet v = seeded(M(entries[q].i, entries[q].j), kStateLanes + static_cast<int>(q));
      M(entries[q].i, entries[q].j) = v;
      M(entries[q].j, entries[q].i) = v;
    }
    loop->OverrideTickGains(&tick_gains);
    out->tick_s.push_back(t);
    out->stance_gains.push_back(family.switched() && !swing ? 1 : 0);
    maxima.interval = tick;
  };
  out->run = RunScenario<Jet>(
      i, s, family.switched() ? &stance : nullptr,
      [&](int k, double w_p, const Vec3<Jet>& e, const Vec3<Jet>& fe, const Vec3<Jet>& f,
          const Vec3<Jet>& tau) {
        WriteResiduals(i, k, w_p, e, fe, f, tau, [&](int, const Jet& v) { interval_sum += v * v; });
      },
      nullptr, &maxima, hook);
  if (!out->tick_s.empty()) close_interval();
  for (int q = 0; q < 4; ++q) {
    out->at[q] = maxima.at[q];
    for (int l = 0; l < kJacobianLanes; ++l) out->maxima[q][l] = maxima.value[q].v[l];
  }
}

void TrackingObjective::FinishAdjoint(int i, const ScheduleFamily& family, const double* x,
                                      const AdjointPass* passes, int count, double* gradient,
                                      double* limit_rows) const {
  (void)i;
  const std::vector<GainEntry> entries = GainEntries(family.structure());
  const int G = static_cast<int>(entries.size());
  const int L = kStateLanes + G;
  const int K = static_cast<int>(passes[0].tick_s.size());
  const int N = family.harmonics();
  const int n = family.size();
  const double w = family.omega_rad_per_s();
  using Matrix = Eigen::MatrixXd;
  // Coefficient adjoints: [schedule][basis b] (G x outputs), basis 0 the
  // constant, 2h - 1 and 2h the cosine and sine of harmonic h.
  const int schedules = family.switched() ? 2 : 1;
  std::vector<Matrix> cbar(static_cast<std::size_t>(schedules) * (2 * N + 1),
                           Matrix::Zero(G, kOutputs));
  Matrix lambda = Matrix::Zero(kStateLanes, kOutputs);
  Matrix total(L, kOutputs), step(kStateLanes, L);
  for (int k = K - 1; k >= 0; --k) {
    total.setZero();
    for (int c = 0; c < count; ++c) {
      const AdjointPass& p = passes[c];
      for (int l = 0; l < kJacobianLanes; ++l) {
        const int lane = c * kJacobianLanes + l;
        if (lane >= L) break;
        total(lane, 0) = p.local[static_cast<std::size_t>(k) * kJacobianLanes + l];
        for (int q = 0; q < 4; ++q) {
          if (p.at[q] == k) total(lane, 1 + q) = p.maxima[q][l];
        }
        if (k < K - 1) {
          const std::size_t base = static_cast<std::size_t>(k) * kStateLanes * kJacobianLanes;
          for (int r = 0; r < kStateLanes; ++r)
            step(r, lane) = p.jacobian[base + static_cast<std::size_t>(r) * kJacobianLanes + l];
        }
      }
    }
    if (k < K - 1) total.noalias() += step.transpose() * lambda;
    lambda = total.topRows(kStateLanes);
    // gbar_k onto the coefficients of the schedule that tick read.
    const int sched = passes[0].stance_gains[k] ? 1 : 0;
    Matrix* c = &cbar[static_cast<std::size_t>(sched) * (2 * N + 1)];
    const auto gbar = total.bottomRows(G);
    c[0] += gbar;
    const double t = passes[0].tick_s[k];
    const double c1 = std::cos(w * t), s1 = std::sin(w * t);
    double ch = 1.0, sh = 0.0;  // the recurrence of FourierMatrixSeries::EvaluateTrig
    for (int h = 1; h <= N; ++h) {
      const double cn = ch * c1 - sh * s1, sn = sh * c1 + ch * s1;
      ch = cn;
      sh = sn;
      c[2 * h - 1] += cn * gbar;
      c[2 * h] += sn * gbar;
    }
  }
  // dJ/dx = sum over coefficients of cbar * dC/dx, by forward chunks of x
  // through the decode (no simulation).
  std::vector<Jet> xj(n);
  for (int chunk = 0; chunk < Chunks(n); ++chunk) {
    SeedJetChunk<kJacobianLanes>(x, n, chunk, xj.data());
    for (int sched = 0; sched < schedules; ++sched) {
      const ImpedanceScheduleT<Jet> s =
          sched == 0 ? family.Decode<Jet>(xj.data()) : family.DecodeStance<Jet>(xj.data());
      const Matrix* c = &cbar[static_cast<std::size_t>(sched) * (2 * N + 1)];
      for (int o = 0; o < kOutputs; ++o) {
        if (o > 0 && limit_rows == nullptr) break;
        Jet phi(0.0);
        for (int q = 0; q < G; ++q) {
          const GainEntry& e = entries[q];
          const FourierMatrixSeries<Jet>& a = Series(s, e.m);
          phi += c[0](q, o) * a.constant(e.i, e.j);
          for (int h = 1; h <= N; ++h) {
            phi += c[2 * h - 1](q, o) * a.cos_coeff[h - 1](e.i, e.j);
            phi += c[2 * h](q, o) * a.sin_coeff[h - 1](e.i, e.j);
          }
        }
        for (int l = 0; l < kJacobianLanes; ++l) {
          const int col = chunk * kJacobianLanes + l;
          if (col >= n) break;
          if (o == 0)
            gradient[col] += phi.v[l];
          else
            limit_rows[static_cast<std::size_t>(o - 1) * n + col] += phi.v[l];
        }
      }
    }
  }
}

std::string TrackingObjective::DescribeGradient(const ScheduleFamily& family) const {
  int adjoint = 0;
  const int S = static_cast<int>(scenarios_.size());
  for (int i = 0; i < S; ++i) adjoint += AdjointPasses(i, family) > 0 ? 1 : 0;
  if (adjoint == S) return "adjoint of the control loop";
  if (adjoint == 0) return "forward-mode AD";
  return "adjoint of the control loop and forward-mode AD";
}

bool TrackingObjective::Gradient(const ScheduleFamily& family, const double* x, double* J_m2,
                                 double* gradient, Evaluation* evaluation,
                                 std::vector<double>* limit_gradient) const {
  const int S = static_cast<int>(scenarios_.size());
  const int n = family.size();
  const int forward_chunks = Chunks(n);
  // The tasks: (scenario, pass), the longest scenarios first so that the
  // pool's threads finish together; every task writes its own slot.
  struct Task {
    int scenario, pass;
    bool adjoint;
  };
  std::vector<int> order(S);
  for (int i = 0; i < S; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return scenarios_[a].integration.duration_s > scenarios_[b].integration.duration_s;
  });
  std::vector<Task> tasks;
  std::vector<int> first_task(S), passes(S);
  for (int i : order) {
    const int adjoint = AdjointPasses(i, family);
    passes[i] = adjoint > 0 ? adjoint : forward_chunks;
    first_task[i] = static_cast<int>(tasks.size());
    for (int c = 0; c < passes[i]; ++c) tasks.push_back({i, c, adjoint > 0});
  }
  const int T = static_cast<int>(tasks.size());
  std::vector<Jet> sums(T, Jet(0.0));
  std::vector<Maxima<Jet>> maxima(T);
  std::vector<AdjointPass> adjoint(T);
  std::vector<ScenarioRun> runs(S);
  pool_->ParallelFor(T, [&](int task) {
    const Task& tk = tasks[task];
    if (tk.adjoint) {
      RunAdjointPass(tk.scenario, family, x, tk.pass, &adjoint[task]);
      if (tk.pass == 0) runs[tk.scenario] = adjoint[task].run;
      return;
    }
    ImpedanceScheduleT<Jet> s, stance;
    DecodeJetChunk(family, x, tk.pass, &s, &stance);
    Jet sum(0.0);
    const int i = tk.scenario;
    ScenarioRun run = RunScenario<Jet>(
        i, s, family.switched() ? &stance : nullptr,
        [&](int k, double w_p, const Vec3<Jet>& e, const Vec3<Jet>& fe, const Vec3<Jet>& f,
            const Vec3<Jet>& tau) {
          WriteResiduals(i, k, w_p, e, fe, f, tau, [&](int, const Jet& v) { sum += v * v; });
        },
        nullptr, &maxima[task]);
    sums[task] = sum;
    if (tk.pass == 0) runs[i] = std::move(run);
  });
  simulations_ += T;
  std::fill(gradient, gradient + n, 0.0);
  if (limit_gradient) limit_gradient->assign(static_cast<std::size_t>(4 * S) * n, 0.0);
  for (int i = 0; i < S; ++i) {
    double* rows =
        limit_gradient ? limit_gradient->data() + static_cast<std::size_t>(4 * i) * n : nullptr;
    const int t0 = first_task[i];
    if (tasks[t0].adjoint) {
      if (runs[i].ok) FinishAdjoint(i, family, x, &adjoint[t0], passes[i], gradient, rows);
      continue;
    }
    for (int c = 0; c < passes[i]; ++c) {
      for (int l = 0; l < kJacobianLanes && c * kJacobianLanes + l < n; ++l) {
        const int col = c * kJacobianLanes + l;
        gradient[col] += sums[t0 + c].v[l];
        if (rows) {
          for (int q = 0; q < 4; ++q)
            rows[static_cast<std::size_t>(q) * n + col] = maxima[t0 + c].value[q].v[l];
        }
      }
    }
  }
  Evaluation e = Combine(std::move(runs));
  const bool ok = e.ok;
  *J_m2 = e.objective_m2;
  if (evaluation) *evaluation = std::move(e);
  return ok;
}

}  // namespace vic::design
