// TrackingObjective::Gradient(): dJ/dx by forward chunks or by the adjoint
// of the control loop, whichever costs fewer Jet passes.
//
// The adjoint. At a fixed controller rate the schedule enters a run only
// through the gains g_k the controller reads at tick k (9 diagonal or 18
// symmetric entries of H, D, K). Let S_k = (theta, thetad, z, tau_held) be
// the state at tick k before its update, with the slider's zb and zbd
// (the hip's height and rate, 0 when the hip is held). The update U_k maps
// (S_k, g_k) to
// the observer state, held torque and force estimate (z'_k, tau'_k,
// fhat'_k) (ClosedLoop::UpdateFrom()); theta, thetad, zb and zbd pass
// through. Over
// the interval to the next tick the held torque and estimate are constant
// and the observer does not move, so everything a run computes there
// (theta, thetad, zb and zbd at t_{k+1}, the squared residuals of the
// samples in between and any new maximum of |f| or |tau_i|) is a function
// V_k of the 14 numbers P_k = (theta, thetad, zb, zbd, tau'_k, fhat'_k)
// alone, and z_{k+1} = z'_k, tau_{k+1} = tau'_k. The forward passes run the
// scenario on Jets whose lanes are P_k, reseeded after every update: 14 /
// kJacobianLanes passes (2 of 8 lanes), whatever the family. They keep per interval the local
// Jacobian dV_k = d(theta, thetad)_{k+1}/dP_k and the gradient c_k of its
// squared residuals, and per tick the update's Jacobian
// dU_k = d(z', tau', fhat')/d(S_k, g_k), in Jet chunks spread over the
// passes: each pass evaluates the controller's model on Jets once a tick,
// for a chunk with its share of the theta, thetad lanes, and takes the update's
// values from there; its other chunks reuse that model's values. The
// backward sweep (lambda_k = dJ/dS_k, lambda_K = 0)
//
//   Pbar_k = c_k + dV_k^T lambda_{k+1}^(theta, thetad),
//   (z', tau', fhat')bar = (lambda_{k+1}^z, Pbar^tau' + lambda_{k+1}^tau, Pbar^fhat'),
//   (lambda_k, gbar_k) = dU_k^T (z', tau', fhat')bar + (Pbar^(theta, thetad), 0, 0, 0)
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
#include <cmath>
#include <string>
#include <vector>

#include "objective_run.h"
#include "vic/designer/objective.h"
#include "vic/numerics.h"
#include "vic/sim/closed_loop.h"

namespace vic::design {
namespace {

using Jet = ceres::Jet<double, kJacobianLanes>;

// P_k, the lanes of the forward passes: theta (0-2, rad), thetad (3-5,
// rad/s), the slider's zb (6, m) and zbd (7, m/s), held torque tau' (8-10,
// N m), held force estimate fhat' (11-13, N).
constexpr int kPostLanes = 14;
// The rows of dV_k: theta, thetad, zb and zbd at the next tick.
constexpr int kMovingRows = 8;
constexpr int kTauLane = 8, kForceHatLane = 11;
// The inputs of U_k, in lanes: theta (0-2), thetad (3-5), zb (6), zbd (7),
// observer state z (8-10), held torque tau_old (11-13), then the gain
// entries (GainEntries()). The first kMovingRows are the ones the plant
// moves (the controller's model reads theta and thetad; kExact feedback
// the slider's height too).
constexpr int kStateLanes = 14;
constexpr int kZLane = 8, kTauOldLane = 11;
// The outputs of U_k, in rows: z' (0-2), tau' (3-5), fhat' (6-8).
constexpr int kUpdateRows = 9;
// J and the four maxima (peak |f|, max |tau_1..3|): the sweep's outputs.
constexpr int kOutputs = 5;

constexpr int Chunks(int lanes) { return (lanes + kJacobianLanes - 1) / kJacobianLanes; }

// Forward passes per fixed-rate scenario, whatever the family.
constexpr int kPasses = Chunks(kPostLanes);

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

template <typename T>
Mat3<T>& GainMatrix(ImpedanceGains<T>& g, int m) {
  return m == 0 ? g.H : m == 1 ? g.D : g.K;
}

template <typename T>
const FourierMatrixSeries<T>& Series(const ImpedanceScheduleT<T>& s, int m) {
  return m == 0 ? s.H : m == 1 ? s.D : s.K;
}

Vector3d Values(const Vec3<Jet>& v) { return {v[0].a, v[1].a, v[2].a}; }

// The first kPasses update chunks split the kMovingRows lanes (theta,
// thetad) and the held-state lanes (z, tau_old) evenly, so that every pass
// evaluates the controller's model on Jets exactly once a tick (and takes
// the update's values from there); the gain lanes follow in full chunks.
constexpr int kMovingPerPass = kMovingRows / kPasses;
constexpr int kHeldPerPass = (kStateLanes - kMovingRows) / kPasses;
static_assert(kMovingPerPass * kPasses == kMovingRows &&
                  kHeldPerPass * kPasses == kStateLanes - kMovingRows &&
                  kMovingPerPass + kHeldPerPass <= kJacobianLanes,
              "the first chunks hold an equal share of the moving and held-state lanes");

// The update's Jet chunks for `gains` gain entries: the kPasses state
// chunks, then the gains'.
constexpr int UpdateChunks(int gains) { return kPasses + Chunks(gains); }

// The update's input lane in slot l of its Jet chunk c (-1: unused).
int UpdateLane(int chunk, int l, int update_lanes) {
  if (chunk < kPasses) {
    if (l < kMovingPerPass) return kMovingPerPass * chunk + l;
    if (l < kMovingPerPass + kHeldPerPass)
      return kMovingRows + kHeldPerPass * chunk + (l - kMovingPerPass);
    return -1;
  }
  const int lane = kStateLanes + (chunk - kPasses) * kJacobianLanes + l;
  return lane < update_lanes ? lane : -1;
}

// The update chunks pass `pass` computes: c = pass, pass + kPasses, ...
// (its model chunk first). Their count:
int UpdateChunksOfPass(int pass, int update_chunks) {
  return (update_chunks - pass + kPasses - 1) / kPasses;
}

// The double values the control update of one tick reads.
struct TickInputs {
  double period_s = 0.0;  ///< control period
  double t_s = 0.0;       ///< the tick
  bool first = false;
  GaitSample desired;
  Vector3d theta, thetad, z, tau_old;  ///< rad, rad/s, N, N m
  double zb = 0.0, zbd = 0.0;          ///< the slider's height and rate, m, m/s
  ImpedanceGains<double> gains;
};

// The values of `m` as constant Jets.
FactoredModel<Jet> Constant(const FactoredModel<Jet>& m) {
  auto c = [](const auto& v) { return v.unaryExpr([](const Jet& j) { return Jet(j.a); }).eval(); };
  FactoredModel<Jet> out;
  out.terms.M = c(m.terms.M);
  out.terms.coriolis = c(m.terms.coriolis);
  out.terms.gravity = c(m.terms.gravity);
  out.terms.foot_H = c(m.terms.foot_H);
  out.terms.foot_velocity_H = c(m.terms.foot_velocity_H);
  out.terms.J = c(m.terms.J);
  out.terms.Jdot_thetadot = c(m.terms.Jdot_thetadot);
  out.J_inv = c(m.J_inv);
  out.M_inv = c(m.M_inv);
  return out;
}

// The controller's model at the measured state and the contact force
// kExact feedback reads (N, frame H), evaluated on Jets by a pass's model
// chunk; the other chunks use their values (no derivatives) instead of
// evaluating the dynamics again.
struct MeasuredAtTick {
  FactoredModel<Jet> model, model_value;
  Vec3<Jet> force_true, force_value;
};

// The update at the tick `in` on Jets seeded for update chunk `chunk`;
// appends dU/d(its lanes), kUpdateRows x kJacobianLanes row-major, to
// `out`. A model chunk (chunk < kPasses) evaluates the measured model and
// stores it in *measured; the other chunks read it from there.
sim::HeldControl<Jet> UpdateChunk(const sim::ClosedLoop<Jet>& loop, const TickInputs& in,
                                  const std::vector<GainEntry>& entries, int chunk,
                                  MeasuredAtTick* measured, std::vector<double>* out) {
  const int update_lanes = kStateLanes + static_cast<int>(entries.size());
  Vec3<Jet> theta, thetad, z, tau_old;
  Jet zb(in.zb), zbd(in.zbd);
  ImpedanceGains<Jet> gains{in.gains.H.cast<Jet>(), in.gains.D.cast<Jet>(), in.gains.K.cast<Jet>()};
  for (int r = 0; r < 3; ++r) {
    theta[r] = Jet(in.theta[r]);
    thetad[r] = Jet(in.thetad[r]);
    z[r] = Jet(in.z[r]);
    tau_old[r] = Jet(in.tau_old[r]);
  }
  // The state lane's scalar (the layout of kStateLanes).
  auto state_lane = [&](int lane) -> Jet& {
    if (lane < 3) return theta[lane];
    if (lane < 6) return thetad[lane - 3];
    if (lane == 6) return zb;
    if (lane == 7) return zbd;
    if (lane < kTauOldLane) return z[lane - kZLane];
    return tau_old[lane - kTauOldLane];
  };
  for (int l = 0; l < kJacobianLanes; ++l) {
    const int lane = UpdateLane(chunk, l, update_lanes);
    if (lane < 0) continue;
    if (lane < kStateLanes) {
      state_lane(lane).v[l] = 1.0;
    } else {
      const GainEntry& e = entries[static_cast<std::size_t>(lane - kStateLanes)];
      Mat3<Jet>& M = GainMatrix(gains, e.m);
      M(e.i, e.j).v[l] = 1.0;
      M(e.j, e.i) = M(e.i, e.j);
    }
  }
  const bool model_chunk = chunk < kPasses;
  if (model_chunk) {
    measured->model = loop.MeasuredModel(theta, thetad);
    measured->force_true = loop.FeedbackForce(in.t_s, theta, thetad, zb, zbd);
    measured->model_value = Constant(measured->model);
    measured->force_value = Values(measured->force_true).cast<Jet>();
  }
  const sim::HeldControl<Jet> u = loop.UpdateFrom(
      in.period_s, model_chunk ? measured->model : measured->model_value, in.desired, z, tau_old,
      gains, model_chunk ? measured->force_true : measured->force_value, in.first);
  for (const Vec3<Jet>* v : {&u.z, &u.tau, &u.force_hat}) {
    for (int r = 0; r < 3; ++r) {
      for (int l = 0; l < kJacobianLanes; ++l) out->push_back((*v)[r].v[l]);
    }
  }
  return u;
}

}  // namespace

/// One forward pass of the adjoint: the lanes chunk * kJacobianLanes + l
/// of P_k after every tick's update, and its share of the updates'
/// Jacobians.
struct TrackingObjective::AdjointPass {
  ScenarioRun run;
  /// Per interval k < K - 1: d(theta, thetad)_{k+1}/d(lanes of P_k),
  /// kMovingRows x kJacobianLanes row-major.
  std::vector<double> jacobian;
  /// Per interval k < K: d(sum of its squared residuals)/d(lanes of P_k).
  std::vector<double> local;
  /// Per tick k: dU_k/d(lanes of update chunk c) for the chunks c of this
  /// pass (UpdateChunksOfPass()), in increasing c, each kUpdateRows x
  /// kJacobianLanes row-major.
  std::vector<double> update;
  std::vector<double> tick_s;        ///< t_k
  std::vector<char> stance_gains;    ///< tick k read the stance schedule (switched)
  double maxima[4][kJacobianLanes];  ///< d(maximum q)/d(lanes of P at its interval)
  long at[4] = {0, 0, 0, 0};         ///< the interval of maximum q
};

int TrackingObjective::AdjointPasses(int i, const ScheduleFamily& family) const {
  if (gradient_mode_ == GradientMode::kForward) return 0;
  if (scenarios_[i].controller.continuous()) return 0;  // gains enter at every stage
  if (gradient_mode_ == GradientMode::kAdjoint) return kPasses;
  // A tie goes to forward mode: the adjoint also computes the updates'
  // Jacobians and sweeps back.
  return kPasses < Chunks(family.size()) ? kPasses : 0;
}

void TrackingObjective::RunAdjointPass(int i, const ScheduleFamily& family, const double* x,
                                       int chunk, AdjointPass* out) const {
  const std::vector<GainEntry> entries = GainEntries(family.structure());
  const int update_chunks = UpdateChunks(static_cast<int>(entries.size()));
  const ImpedanceScheduleT<double> s_d = family.Decode<double>(x);
  ImpedanceScheduleT<double> stance_d;
  if (family.switched()) stance_d = family.DecodeStance<double>(x);
  // The schedules as constant Jets: the loop never reads them (the hook
  // makes every update), only its type needs them.
  const ImpedanceScheduleT<Jet> s = s_d.cast<Jet>();
  ImpedanceScheduleT<Jet> stance;
  if (family.switched()) stance = stance_d.cast<Jet>();
  const double period_s = scenarios_[i].controller.period_s();
  // Room for every tick (and one to spare for round-off), so that the
  // records never move while they grow.
  const std::size_t ticks =
      static_cast<std::size_t>(std::ceil(scenarios_[i].integration.duration_s / period_s)) + 2;
  // `out` may hold a previous call's records (Gradient() keeps them for
  // their capacity): start empty.
  out->jacobian.clear();
  out->local.clear();
  out->update.clear();
  out->tick_s.clear();
  out->stance_gains.clear();
  out->jacobian.reserve(ticks * kMovingRows * kJacobianLanes);
  out->local.reserve(ticks * kJacobianLanes);
  out->update.reserve(ticks * UpdateChunksOfPass(chunk, update_chunks) * kUpdateRows *
                      kJacobianLanes);
  out->tick_s.reserve(ticks);
  out->stance_gains.reserve(ticks);
  Jet interval_sum(0.0);
  Maxima<Jet> maxima;
  auto close_interval = [&] {
    for (int l = 0; l < kJacobianLanes; ++l) out->local.push_back(interval_sum.v[l]);
    interval_sum = Jet(0.0);
  };
  auto hook = [&](long tick, double t, sim::State<Jet>* state, sim::ClosedLoop<Jet>* loop) {
    if (tick > 0) {
      close_interval();
      for (const Vec3<Jet>* v : {&state->theta, &state->thetad}) {
        for (int r = 0; r < 3; ++r) {
          for (int l = 0; l < kJacobianLanes; ++l) out->jacobian.push_back((*v)[r].v[l]);
        }
      }
      for (const Jet* v : {&state->zb, &state->zbd}) {
        for (int l = 0; l < kJacobianLanes; ++l) out->jacobian.push_back(v->v[l]);
      }
    }
    // What the update reads, as in ControlUpdate() (the same noise draw).
    TickInputs in;
    in.period_s = period_s;
    in.t_s = t;
    in.first = tick == 0;
    in.desired = loop->gait().Evaluate(t);
    in.theta = Values(state->theta);
    in.thetad = Values(state->thetad);
    in.z = Values(state->z);
    in.zb = state->zb.a;
    in.zbd = state->zbd.a;
    in.tau_old = Values(loop->held_torque());
    const bool stance_gains = family.switched() && !in.desired.swing;
    in.gains = sim::ScheduleGains(stance_gains ? stance_d : s_d, t);
    loop->DrawNoise();
    // The pass's model chunk first: the update's values are its Jets'
    // (computed as forward mode computes them, so both runs are the same).
    MeasuredAtTick measured;
    const sim::HeldControl<Jet> u = UpdateChunk(*loop, in, entries, chunk, &measured, &out->update);
    for (int c = chunk + kPasses; c < update_chunks; c += kPasses)
      UpdateChunk(*loop, in, entries, c, &measured, &out->update);
    // P_k seeded; z' passes through (no lanes).
    sim::HeldControl<Jet> held;
    for (int r = 0; r < 3; ++r) {
      state->theta[r] = SeededJet<kJacobianLanes, Jet>(in.theta[r], r, chunk);
      state->thetad[r] = SeededJet<kJacobianLanes, Jet>(in.thetad[r], 3 + r, chunk);
      state->z[r] = Jet(u.z[r].a);
      held.tau[r] = SeededJet<kJacobianLanes, Jet>(u.tau[r].a, kTauLane + r, chunk);
      held.force_hat[r] =
          SeededJet<kJacobianLanes, Jet>(u.force_hat[r].a, kForceHatLane + r, chunk);
    }
    state->zb = SeededJet<kJacobianLanes, Jet>(in.zb, 6, chunk);
    state->zbd = SeededJet<kJacobianLanes, Jet>(in.zbd, 7, chunk);
    loop->Hold(held);
    out->tick_s.push_back(t);
    out->stance_gains.push_back(stance_gains ? 1 : 0);
    maxima.interval = tick;
    return true;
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
  const int UL = kStateLanes + G;  // the update's input lanes
  const int update_chunks = UpdateChunks(G);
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
  // lambda = dJ/dS_{k+1} in the update's state lanes (theta, thetad, zb,
  // zbd, z, tau).
  Matrix lambda = Matrix::Zero(kStateLanes, kOutputs);
  Matrix pbar(kPostLanes, kOutputs), dV(kMovingRows, kPostLanes);
  Matrix post(kUpdateRows, kOutputs), dU(kUpdateRows, UL), inbar(UL, kOutputs);
  for (int k = K - 1; k >= 0; --k) {
    pbar.setZero();
    for (int c = 0; c < count; ++c) {
      const AdjointPass& p = passes[c];
      for (int l = 0; l < kJacobianLanes; ++l) {
        const int lane = c * kJacobianLanes + l;
        if (lane >= kPostLanes) break;
        pbar(lane, 0) = p.local[static_cast<std::size_t>(k) * kJacobianLanes + l];
        for (int q = 0; q < 4; ++q) {
          if (p.at[q] == k) pbar(lane, 1 + q) = p.maxima[q][l];
        }
        if (k < K - 1) {
          const std::size_t base = static_cast<std::size_t>(k) * kMovingRows * kJacobianLanes;
          for (int r = 0; r < kMovingRows; ++r)
            dV(r, lane) = p.jacobian[base + static_cast<std::size_t>(r) * kJacobianLanes + l];
        }
      }
    }
    if (k < K - 1) pbar.noalias() += dV.transpose() * lambda.topRows(kMovingRows);
    // The bars of the update's outputs: z' and tau' also pass through to
    // the next tick's state.
    post.middleRows(0, 3) = lambda.middleRows(kZLane, 3);
    post.middleRows(3, 3) = pbar.middleRows(kTauLane, 3) + lambda.middleRows(kTauOldLane, 3);
    post.middleRows(6, 3) = pbar.middleRows(kForceHatLane, 3);
    for (int c = 0; c < update_chunks; ++c) {
      const AdjointPass& p = passes[c % kPasses];
      const std::size_t block =
          static_cast<std::size_t>(k) * UpdateChunksOfPass(c % kPasses, update_chunks) +
          c / kPasses;
      const double* d = p.update.data() + block * kUpdateRows * kJacobianLanes;
      for (int l = 0; l < kJacobianLanes; ++l) {
        const int lane = UpdateLane(c, l, UL);
        if (lane < 0) continue;
        for (int r = 0; r < kUpdateRows; ++r) dU(r, lane) = d[r * kJacobianLanes + l];
      }
    }
    inbar.noalias() = dU.transpose() * post;
    lambda = inbar.topRows(kStateLanes);
    lambda.topRows(kMovingRows) += pbar.topRows(kMovingRows);
    // gbar_k onto the coefficients of the schedule that tick read.
    const int sched = passes[0].stance_gains[k] ? 1 : 0;
    Matrix* c = &cbar[static_cast<std::size_t>(sched) * (2 * N + 1)];
    const auto gbar = inbar.bottomRows(G);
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
  // The passes' records (megabytes) are kept from one call to the next on
  // this thread: fresh ones cost a page fault per 4 KB on every call (about
  // a tenth of a design's time in perf). RunAdjointPass() empties them.
  // (A reference, for the pool's lambda: a thread_local named there would
  // be each worker's own.)
  thread_local std::vector<AdjointPass> kept;
  if (kept.size() < static_cast<std::size_t>(T)) kept.resize(T);
  std::vector<AdjointPass>& adjoint = kept;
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
