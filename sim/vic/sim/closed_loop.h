#pragma once
// The closed-loop system and its RK4 step, templated on the scalar so that
// the designer can differentiate a whole simulation with respect to the
// schedule's coefficients (ceres::Jet). Simulate() in simulator.h is the
// double-precision driver that records samples; RunClosedLoop() below is the
// shared loop. Header-only on purpose: the step must inline into the loop.
//
// State: joint angles theta (rad), rates thetad (rad/s) and, with continuous
// control and the observer, the observer state z (N); with the hip on a
// slider (environment.body_mass_kg), the hip's height zb above its nominal
// one (m, frame H's z) and its rate zbd (m/s).
//
// A fixed-rate controller (zero-order hold) changes its outputs only at a
// tick: ClosedLoop::ControlUpdate() draws the noise, evaluates the model at
// the measured state (MeasuredModel()) and makes the pure update
// UpdateFrom() to the new observer state, held torque and force estimate
// (HeldControl). Between ticks only theta and thetad move. The designer's
// adjoint (designer/objective_gradient.cc) relies on both: it makes the
// update itself from a tick hook, on scalars of its own (the update's
// members are templated on their scalar U apart from the loop's T).

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "vic/gait.h"
#include "vic/impedance_controller.h"
#include "vic/leg_dynamics.h"
// The definitions, so the loop runs on any scalar and the step inlines them.
#include "vic/leg_dynamics_impl.h"
#include "vic/numerics.h"
#include "vic/schedule.h"
#include "vic/sim/scenario.h"

namespace vic::sim {

template <typename T>
struct State {
  Vec3<T> theta, thetad, z;
  T zb = T(0.0), zbd = T(0.0);
};

/// Everything known at one stage evaluation: the plant's terms, the
/// controller's outputs and the forces. Positions in m, forces in N, frame H.
template <typename T>
struct StageOutputs {
  FactoredModel<T> plant;  ///< the plant's terms (plant.terms) and inverses
  GaitSample desired;
  Vec3<T> tau;        ///< applied joint torque, N m
  Vec3<T> force;      ///< true contact force, N
  Vec3<T> force_hat;  ///< the controller's estimate, N
  Vec3<T> thetadd;    ///< rad/s^2
  Vec3<T> zdot;       ///< observer rate (continuous control only), N/s
};

/// What a fixed-rate control update holds until the next tick (zero-order
/// hold); between ticks the observer does not move.
template <typename T>
struct HeldControl {
  Vec3<T> z;          ///< observer state after the update, N
  Vec3<T> tau;        ///< held joint torque, N m
  Vec3<T> force_hat;  ///< held contact force estimate, N, frame H
};

/// The gains of `a` at time t (s): its Fourier series evaluated by the
/// recurrence of FourierMatrixSeries::EvaluateTrig.
template <typename T>
ImpedanceGains<T> ScheduleGains(const ImpedanceScheduleT<T>& a, double t) {
  const double w = a.omega_rad_per_s;
  const double c = std::cos(w * t), s = std::sin(w * t);
  return {a.H.EvaluateTrig(w, c, s), a.D.EvaluateTrig(w, c, s), a.K.EvaluateTrig(w, c, s)};
}

/// What a stage needs that depends on time only: the desired foot motion
/// and the gains. RK4's two midpoint stages share one.
template <typename T>
struct StageInputs {
  double t = 0.0;        ///< stage time, s
  double t_phase = 0.0;  ///< the step's midpoint: selects gait phase and ground cycle
  bool swing = false;    ///< the gait phase of t_phase
  GaitSample desired;
  ImpedanceGains<T> gains;
  Mat3<T> H_inv;  ///< gains.H^-1, 1/kg
};

/// The ground of `s` (kGround) at time t: entry k of environment.ground
/// holds from the middle of cycle k's swing to the middle of the next swing
/// (the foot is in the air when the terrain changes), entry 0 from t = 0;
/// the list repeats.
inline const GroundCycle& GroundUnderFoot(const Scenario& s, double t) {
  const auto& list = s.environment.ground;
  const double period = s.gait.period_s;
  const long cycle =
      std::max(0L, static_cast<long>(std::floor((t - 0.5 * s.gait.swing_s) / period)));
  const long n = static_cast<long>(list.size());
  return list[static_cast<size_t>(((cycle % n) + n) % n)];
}

/// The closed loop of one scenario. Immutable during a run except for the
/// held controller state of a fixed-rate controller.
template <typename T>
class ClosedLoop {
 public:
  /// `stance_schedule`, when not null, replaces `schedule` in the stance
  /// phase of the desired gait: gains switched at lift-off and touch-down
  /// (the designer's switched baseline, docs/theory.md section 10). Both must outlive the loop.
  ClosedLoop(const Scenario& s, const ImpedanceScheduleT<T>& schedule,
             const ImpedanceScheduleT<T>* stance_schedule = nullptr)
      : s_(s),
        schedule_(schedule),
        stance_schedule_(stance_schedule),
        gait_(s.gait),
        observer_(s.controller.observer_gain_X),
        continuous_(s.controller.continuous()),
        noise_(s.controller.angle_noise_rad > 0.0 || s.controller.rate_noise_rad_per_s > 0.0),
        slider_(s.environment.slider()),
        slider_mass_kg_(s.environment.body_mass_kg + LegMass(s.plant)),
        rng_(s.controller.noise_seed) {
    held_tau_.setZero();
    held_force_hat_.setZero();
    noise_theta_.setZero();
    noise_thetad_.setZero();
  }

  bool continuous() const { return continuous_; }
  /// True when the hip rides on the slider (environment.body_mass_kg > 0).
  bool slider() const { return slider_; }
  const CycloidGait& gait() const { return gait_; }

  /// The torque a fixed-rate controller holds (N m), which the observer's
  /// next update also uses.
  const Vec3<T>& held_torque() const { return held_tau_; }
  /// The force estimate (N, frame H) held with it.
  const Vec3<T>& held_force_hat() const { return held_force_hat_; }

  /// Holds the torque and force estimate of an update made outside
  /// ControlUpdate() (the designer's adjoint, which reseeds them at a tick).
  void Hold(const HeldControl<T>& u) {
    held_tau_ = u.tau;
    held_force_hat_ = u.force_hat;
  }

  /// The gains at time t in the gait phase `swing` (which selects the
  /// stance schedule, if any).
  ImpedanceGains<T> GainsAt(double t, bool swing) const {
    return ScheduleGains(stance_schedule_ && !swing ? *stance_schedule_ : schedule_, t);
  }

  /// Contact force on the foot (N, frame H) at time t for the plant's foot;
  /// `t_phase` selects the gait phase and ground cycle (the step's midpoint).
  /// `zb`, `zbd`: the hip's height above its nominal one and its rate
  /// (the slider; 0 when the hip is held).
  template <typename U>
  Vec3<U> ContactForce(double t_phase, const DynamicsTerms<U>& plant, const U& zb = U(0.0),
                       const U& zbd = U(0.0)) const {
    return ContactForce(t_phase, gait_.InSwing(t_phase), plant, zb, zbd);
  }

  /// The same with the gait phase of t_phase already known.
  template <typename U>
  Vec3<U> ContactForce(double t_phase, bool swing, const DynamicsTerms<U>& plant,
                       const U& zb = U(0.0), const U& zbd = U(0.0)) const {
    const EnvironmentOptions& env = s_.environment;
    Vec3<U> f = Vec3<U>::Zero();
    switch (env.kind) {
      case EnvironmentKind::kFree:
        break;
      case EnvironmentKind::kStanceForce:
        if (!swing) f = env.stance_force_N.template cast<U>();
        break;
      case EnvironmentKind::kGround: {
        const GroundCycle& g = GroundAt(t_phase);
        const U pen = g.height_m - (plant.foot_H[2] + zb);
        if (ScalarValue(pen) > 0.0) {
          // docs/theory.md section 4: k_g pen + c_g pen_rate along +z, clamped at >= 0.
          U normal = g.stiffness_N_per_m * pen -
                     env.ground_damping_N_s_per_m * (plant.foot_velocity_H[2] + zbd);
          if (ScalarValue(normal) < 0.0) normal = U(0.0);
          f[2] = normal;
          const double c_t = env.ground_tangential_damping_N_s_per_m;
          f[0] = -c_t * plant.foot_velocity_H[0];
          f[1] = -c_t * plant.foot_velocity_H[1];
        }
        break;
      }
    }
    return f;
  }

  /// Penetration z_g - (z + zb) of the foot into the ground (m); <= 0 off
  /// the ground. `zb`: the hip's height above its nominal one, m.
  double Penetration(double t_phase, const Vec3<T>& foot, double zb = 0.0) const {
    return GroundAt(t_phase).height_m - (ScalarValue(foot[2]) + zb);
  }

  /// The ground under the foot at time t: entry k holds from the middle of
  /// cycle k's swing to the middle of the next swing (the foot is in the air
  /// when the terrain changes), entry 0 from t = 0; the list repeats.
  const GroundCycle& GroundAt(double t_phase) const { return GroundUnderFoot(s_, t_phase); }

  /// Joint torque saturation at the plant's limits, when enabled.
  template <typename U>
  Vec3<U> Saturate(const Vec3<U>& tau) const {
    if (!s_.controller.torque_limits) return tau;
    Vec3<U> out = tau;
    for (int i = 0; i < 3; ++i) {
      const double lim = s_.plant.torque_limit_Nm[i];
      if (ScalarValue(out[i]) > lim) out[i] = U(lim);
      if (ScalarValue(out[i]) < -lim) out[i] = U(-lim);
    }
    return out;
  }

  /// The state derivative at stage time t of a step whose midpoint is
  /// t_phase. Continuous control evaluates the controller here; a
  /// fixed-rate controller applies its held torque.
  StageInputs<T> InputsAt(double t, double t_phase) const {
    StageInputs<T> in;
    in.t = t;
    in.t_phase = t_phase;
    in.desired = gait_.EvaluateInPhaseOf(t, t_phase);
    in.swing = in.desired.swing;
    if (continuous_) {
      in.gains = GainsAt(t, in.swing);
      in.H_inv = in.gains.H.inverse();
    }
    return in;
  }

  void Derivative(double t, double t_phase, const State<T>& x, State<T>* xdot,
                  StageOutputs<T>* out) const {
    Derivative(InputsAt(t, t_phase), x, xdot, out);
  }

  void Derivative(const StageInputs<T>& in, const State<T>& x, State<T>* xdot,
                  StageOutputs<T>* out) const {
    FactoredModel<T>& plant = out->plant;
    EvaluateDynamics(plant_leg_, x.theta, x.thetad, &plant.terms);
    plant.FactorM();
    out->desired = in.desired;
    out->force = ContactForce(in.t_phase, in.swing, plant.terms, x.zb, x.zbd);
    if (continuous_) {
      FactoredModel<T>* model = &plant;
      FactoredModel<T> own;
      if (!s_.controller.share_plant_model || noise_) {
        EvaluateDynamics(controller_leg_, Vec3<T>(x.theta + noise_theta_.template cast<T>()),
                         Vec3<T>(x.thetad + noise_thetad_.template cast<T>()), &own.terms);
        model = &own;
      }
      model->FactorJ();
      switch (s_.controller.force_feedback) {
        case ForceFeedback::kObserver:
          out->force_hat = observer_.Estimate(x.z, model->terms);
          break;
        case ForceFeedback::kExact:
          out->force_hat = out->force;
          break;
        case ForceFeedback::kNone:
          out->force_hat.setZero();
          break;
      }
      Vec3<T> v;
      const Vec3<T> tau =
          ImpedanceControlTorque(*model, in.desired, in.gains, out->force_hat,
                                 static_cast<TrackingError<T>*>(nullptr), &v, &in.H_inv);
      out->tau = Saturate(tau);
      if (s_.controller.force_feedback != ForceFeedback::kObserver) {
        out->zdot.setZero();
      } else if (out->tau == tau) {
        out->zdot = observer_.RateUnsaturated(v);
      } else {
        if (model != &plant) own.FactorM();
        out->zdot = observer_.Rate(x.z, *model, out->tau);
      }
    } else {
      out->tau = held_tau_;
      out->force_hat = held_force_hat_;
      out->zdot.setZero();
    }
    // Plant [4]: M thetadd = tau + J^T f_ext - C thetad - G.
    const DynamicsTerms<T>& p = plant.terms;
    out->thetadd = plant.M_inv * (out->tau + p.J.transpose() * out->force - p.coriolis - p.gravity);
    xdot->theta = x.thetad;
    xdot->z = out->zdot;
    if (slider_ && !in.swing) {
      // The hip on its slider (docs/theory.md section 4): with b = G / g,
      //   M thetadd + b zbdd = tau + J^T f - C thetad - G,
      //   b^T thetadd + m zbdd = f_z - m g - p_z,   m = m_leg + m_s,
      // solved through M^-1 (the Schur complement m - b^T M^-1 b > 0).
      const Vec3<T> b = p.gravity / kGravity_m_per_s2;
      const Vec3<T> w = plant.M_inv * b;
      const T zbdd = (out->force[2] - slider_mass_kg_ * kGravity_m_per_s2 -
                      p.vertical_momentum_rate - b.dot(out->thetadd)) /
                     (slider_mass_kg_ - b.dot(w));
      out->thetadd -= w * zbdd;
      xdot->zb = x.zbd;
      xdot->zbd = zbdd;
    } else {
      xdot->zb = T(0.0);
      xdot->zbd = T(0.0);
    }
    xdot->thetad = out->thetadd;
  }

  /// One classical RK4 step of length h from (t, x); k1 is the stage already
  /// evaluated at (t, x) (its outputs are the step's start sample).
  /// `end_inputs`, when not null, receives the inputs of the last stage,
  /// which the next step's k1 reuses while it stays in the same phase.
  void Step(double t, double h, const State<T>& x, const State<T>& k1, State<T>* x_next,
            StageInputs<T>* end_inputs = nullptr) const {
    const double t_phase = t + 0.5 * h;
    State<T> k2, k3, k4, tmp;
    StageOutputs<T> scratch;
    auto axpy = [&](const State<T>& a, double c, const State<T>& d, State<T>* r) {
      r->theta = a.theta + c * d.theta;
      r->thetad = a.thetad + c * d.thetad;
      r->z = a.z + c * d.z;
      if (slider_) {
        r->zb = a.zb + c * d.zb;
        r->zbd = a.zbd + c * d.zbd;
      }
    };
    const StageInputs<T> mid = InputsAt(t + 0.5 * h, t_phase);
    axpy(x, 0.5 * h, k1, &tmp);
    Derivative(mid, tmp, &k2, &scratch);
    axpy(x, 0.5 * h, k2, &tmp);
    Derivative(mid, tmp, &k3, &scratch);
    axpy(x, h, k3, &tmp);
    StageInputs<T> end_local;
    StageInputs<T>& end = end_inputs ? *end_inputs : end_local;
    end = InputsAt(t + h, t_phase);
    Derivative(end, tmp, &k4, &scratch);
    const double w = h / 6.0;
    x_next->theta = x.theta + w * (k1.theta + 2.0 * (k2.theta + k3.theta) + k4.theta);
    x_next->thetad = x.thetad + w * (k1.thetad + 2.0 * (k2.thetad + k3.thetad) + k4.thetad);
    x_next->z = x.z + w * (k1.z + 2.0 * (k2.z + k3.z) + k4.z);
    if (slider_) {
      x_next->zb = x.zb + w * (k1.zb + 2.0 * (k2.zb + k3.zb) + k4.zb);
      x_next->zbd = x.zbd + w * (k1.zbd + 2.0 * (k2.zbd + k3.zbd) + k4.zbd);
    } else {
      x_next->zb = x.zb;
      x_next->zbd = x.zbd;
    }
  }

  /// Fixed-rate controller update at a control tick t (zero-order hold):
  /// measure (with noise), step the observer over the last control period
  /// by implicit Euler with the torque that was held, then compute and hold
  /// the new torque. `z` is the observer state, updated in place.
  /// `force_true` (N, frame H) is read by kExact feedback only.
  void ControlUpdate(double t, double period, const State<T>& x, const Vec3<T>& force_true,
                     Vec3<T>* z, bool first) {
    DrawNoise();
    const FactoredModel<T> model = MeasuredModel(x.theta, x.thetad);
    const GaitSample desired = gait_.Evaluate(t);
    const HeldControl<T> u = UpdateFrom(period, model, desired, *z, held_tau_,
                                        GainsAt(t, desired.swing), force_true, first);
    *z = u.z;
    Hold(u);
  }

  /// The controller's model at the measured state: its dynamics at
  /// (theta, thetad) (rad, rad/s) plus the noise of the last DrawNoise(),
  /// with both inverses (the observer's implicit step needs them).
  template <typename U>
  FactoredModel<U> MeasuredModel(const Vec3<U>& theta, const Vec3<U>& thetad) const {
    FactoredModel<U> model;
    EvaluateDynamics(controller_leg_, Vec3<U>(theta + noise_theta_.template cast<U>()),
                     Vec3<U>(thetad + noise_thetad_.template cast<U>()), &model.terms);
    model.Factor();
    return model;
  }

  /// The true contact force (N, frame H) that kExact feedback reads at the
  /// tick t from the plant at (theta, thetad); zero (and no dynamics
  /// evaluated) for the other feedback modes, which do not read it.
  template <typename U>
  Vec3<U> FeedbackForce(double t, const Vec3<U>& theta, const Vec3<U>& thetad, const U& zb = U(0.0),
                        const U& zbd = U(0.0)) const {
    if (s_.controller.force_feedback != ForceFeedback::kExact) return Vec3<U>::Zero();
    DynamicsTerms<U> plant;
    EvaluateDynamics(plant_leg_, theta, thetad, &plant);
    return ContactForce(t + 0.5 * s_.integration.dt_s, plant, zb, zbd);
  }

  /// The control update itself, pure: from the measured `model`
  /// (MeasuredModel()), the desired motion at the tick, the observer state
  /// `z` (N) and torque `tau_old` (N m) held over the last `period` (s),
  /// the tick's `gains` and `force_true` (FeedbackForce()), the new observer
  /// state, held torque and force estimate. `first`: the first tick, which
  /// starts the observer at f_hat = 0.
  template <typename U>
  HeldControl<U> UpdateFrom(double period, const FactoredModel<U>& model, const GaitSample& desired,
                            const Vec3<U>& z, const Vec3<U>& tau_old,
                            const ImpedanceGains<U>& gains, const Vec3<U>& force_true,
                            bool first) const {
    HeldControl<U> u;
    u.z = z;
    switch (s_.controller.force_feedback) {
      case ForceFeedback::kObserver: {
        const DisturbanceObserver<U> observer(s_.controller.observer_gain_X);
        if (first) {
          u.z = observer.InitialState(model.terms);
        } else {
          // (I + Tc L) z+ = z + Tc L (w - p): unconditionally stable for the
          // observer's fast rates (eigenvalues of L up to ~1e3 1/s).
          const Mat3<U> L = observer.Gain(model);
          const Vec3<U> rhs = observer.Drive(model, tau_old) - observer.Momentum(model.terms);
          const Mat3<U> A = Mat3<U>::Identity() + period * L;
          u.z = A.partialPivLu().solve(Vec3<U>(z + period * (L * rhs)));
        }
        u.force_hat = observer.Estimate(u.z, model.terms);
        break;
      }
      case ForceFeedback::kExact:
        u.force_hat = force_true;
        break;
      case ForceFeedback::kNone:
        u.force_hat.setZero();
        break;
    }
    u.tau = Saturate(ImpedanceControlTorque(model, desired, gains, u.force_hat));
    return u;
  }

  /// True when two times fall in the same gait phase of the same cycle, so
  /// that the desired motion at a time has one formula for both.
  bool SamePhase(double a, double b) const {
    const double period = s_.gait.period_s;
    return std::floor(a / period) == std::floor(b / period) && gait_.InSwing(a) == gait_.InSwing(b);
  }

  /// Redraws the measurement noise (held until the next draw).
  void DrawNoise() {
    if (!noise_) return;
    std::normal_distribution<double> n(0.0, 1.0);
    for (int i = 0; i < 3; ++i) {
      noise_theta_[i] = s_.controller.angle_noise_rad * n(rng_);
      noise_thetad_[i] = s_.controller.rate_noise_rad_per_s * n(rng_);
    }
  }

 private:
  const Scenario& s_;
  const ImpedanceScheduleT<T>& schedule_;
  const ImpedanceScheduleT<T>* stance_schedule_;
  CycloidGait gait_;
  PreparedLeg plant_leg_{s_.plant}, controller_leg_{s_.controller_model};  // (s_ comes first)
  DisturbanceObserver<T> observer_;
  bool continuous_;
  bool noise_;
  bool slider_;
  double slider_mass_kg_;  ///< what the slider moves: m_s + the leg's mass, kg
  std::mt19937_64 rng_;
  Vec3<T> held_tau_, held_force_hat_;
  Vector3d noise_theta_, noise_thetad_;
};

/// The default tick hook of RunClosedLoop(): nothing (the loop makes the
/// control update).
struct NoTickHook {
  template <typename... Args>
  bool operator()(Args&&...) const {
    return false;
  }
};

/// Why a run stopped early.
struct RunFailure {
  bool failed = false;
  double t_s = 0.0;
  std::string message;
};

/// Initial joint state for the scenario: IK of the desired foot plus the
/// initial error. Throws std::invalid_argument naming the target if the
/// start is out of reach or singular.
template <typename T>
State<T> InitialState(const Scenario& s) {
  const CycloidGait gait(s.gait);
  const GaitSample d0 = gait.Evaluate(0.0);
  const Vector3d target = d0.position_H + s.integration.initial_position_error_m;
  Vector3d theta;
  std::string why;
  if (!InverseKinematics(s.plant, target, &theta, &why)) {
    throw std::invalid_argument("initial state (desired foot at t = 0 plus initial error): " + why);
  }
  const Vector3d qd = d0.velocity_H + s.integration.initial_velocity_error_m_per_s;
  State<T> x;
  x.theta = theta.template cast<T>();
  x.thetad = FootJacobian(s.plant, theta).partialPivLu().solve(qd).template cast<T>();
  x.z.setZero();
  return x;
}

/// The simulation loop shared by Simulate() (double, recording) and the
/// designer (any scalar, metrics only). `sink(t, x, outputs, h)` is called
/// at the start of every step (h = the step about to be taken) and once at
/// the end (h = 0). Returns the failure, if any (divergence is not an
/// exception: the run just stops there). `stance_schedule`: see ClosedLoop.
/// A fixed-rate controller calls `tick_hook(tick, t, &x, &loop)` at every
/// control tick before the update, with the state it is about to measure;
/// when it returns true it has made the update itself (DrawNoise(), then
/// x.z and Hold() from UpdateFrom()): the designer's adjoint reads the
/// state's derivatives there and reseeds the update's outputs.
template <typename T, typename Sink, typename TickHook = NoTickHook>
RunFailure RunClosedLoop(const Scenario& s, const ImpedanceScheduleT<T>& schedule, Sink&& sink,
                         const ImpedanceScheduleT<T>* stance_schedule = nullptr,
                         TickHook&& tick_hook = TickHook{}) {
  ClosedLoop<T> loop(s, schedule, stance_schedule);
  const CycloidGait& gait = loop.gait();
  State<T> x = InitialState<T>(s);
  const double dt = s.integration.dt_s, t_end = s.integration.duration_s;
  const bool continuous = loop.continuous();
  const bool observer = s.controller.force_feedback == ForceFeedback::kObserver;
  const double Tc = s.controller.period_s();
  // Times closer than this to an event are on it (round-off of t += h).
  const double time_tol = 1e-9 * dt;
  // A contact crossing closer than this to a step's end is left there.
  const double min_event_step = 1e-6 * dt;
  RunFailure failure;
  long tick = 0;
  double next_tick = 0.0;
  if (continuous && observer) {
    DynamicsTerms<T> m;
    EvaluateDynamics(s.controller_model, x.theta, x.thetad, &m);
    x.z = DisturbanceObserver<T>(s.controller.observer_gain_X).InitialState(m);
  }
  double t = 0.0;
  double next_switch = gait.NextPhaseSwitch(0.0);
  // The slider's resets: mid-swing of every cycle (swing opens each cycle).
  const bool slider = loop.slider();
  double next_reset = 0.5 * s.gait.swing_s;
  State<T> k1, x_next;
  StageOutputs<T> out;
  // The last stage's inputs of a step are the next step's first, unless a
  // phase switch lies between (then its formula differs).
  StageInputs<T> inputs;
  bool inputs_valid = false;
  for (;;) {
    if (t >= t_end - time_tol) break;
    while (next_switch <= t + time_tol) next_switch = gait.NextPhaseSwitch(next_switch);
    if (!continuous && t >= next_tick - time_tol) {
      // The tick's exact time: the round-off t accumulates over many steps
      // must not move a tick that falls on a gait phase switch (touch-down
      // at 0.25 s = tick 125 at 500 Hz) to the other phase's law.
      t = next_tick;
      if (!tick_hook(tick, t, &x, &loop)) {
        loop.ControlUpdate(t, Tc, x, loop.FeedbackForce(t, x.theta, x.thetad, x.zb, x.zbd), &x.z,
                           tick == 0);
      }
      ++tick;
      next_tick = static_cast<double>(tick) * Tc;
    } else if (continuous) {
      loop.DrawNoise();
    }
    // The step ends on the first event within dt; t_next is then that
    // event's time exactly, so round-off of t += h never accumulates across
    // events (and never produces a sliver step just before one).
    double t_next = t + dt;
    if (t_end < t_next) t_next = t_end;
    if (next_switch < t_next) t_next = next_switch;
    if (slider) {
      while (next_reset <= t + time_tol) next_reset += s.gait.period_s;
      if (next_reset < t_next) t_next = next_reset;
    }
    if (!continuous && next_tick < t_next) t_next = next_tick;
    double h = t_next - t;
    const double t_phase = t + 0.5 * h;
    if (inputs_valid && inputs.t == t && loop.SamePhase(inputs.t_phase, t_phase)) {
      inputs.t_phase = t_phase;
    } else {
      inputs = loop.InputsAt(t, t_phase);
    }
    loop.Derivative(inputs, x, &k1, &out);
    if (IsFootJacobianSingular(ScalarValue(out.plant.terms.J.determinant()), s.plant)) {
      std::ostringstream m;
      m << "singular pose at t = " << t
        << " s: det J = " << ScalarValue(out.plant.terms.J.determinant())
        << " (knee straight or folded, or foot level with the hip axis)";
      failure = {true, t, m.str()};
      break;
    }
    sink(t, x, out, h);
    loop.Step(t, h, x, k1, &x_next, &inputs);
    if (s.environment.kind == EnvironmentKind::kGround) {
      // Contact event: if the foot crosses the ground inside the step, end
      // the step at the crossing (cubic Hermite of the foot height).
      const double p0 = loop.Penetration(t_phase, out.plant.terms.foot_H, ScalarValue(x.zb));
      const Vector3d th1 =
          Vec3<T>(x_next.theta).unaryExpr([](const T& v) { return ScalarValue(v); });
      const Vector3d thd1 =
          Vec3<T>(x_next.thetad).unaryExpr([](const T& v) { return ScalarValue(v); });
      const double p1 = loop.Penetration(
          t_phase, ForwardKinematics(s.plant, th1).template cast<T>(), ScalarValue(x_next.zb));
      if ((p0 > 0.0) != (p1 > 0.0)) {
        const double v0 =
            -(ScalarValue(out.plant.terms.foot_velocity_H[2]) + ScalarValue(x.zbd)) * h;
        const double v1 = -((FootJacobian(s.plant, th1) * thd1)[2] + ScalarValue(x_next.zbd)) * h;
        auto hermite = [&](double u) {
          const double u2 = u * u, u3 = u2 * u;
          return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * v0 + (-2 * u3 + 3 * u2) * p1 +
                 (u3 - u2) * v1;
        };
        double lo = 0.0, hi = 1.0;
        for (int it = 0; it < 50; ++it) {
          const double mid = 0.5 * (lo + hi);
          if ((hermite(mid) > 0.0) == (p0 > 0.0))
            lo = mid;
          else
            hi = mid;
        }
        const double h_event = hi * h;
        if (h_event > min_event_step && h - h_event > min_event_step) {
          h = h_event;
          t_next = t + h;
          loop.Step(t, h, x, k1, &x_next, &inputs);
        }
      }
    }
    t = t_next;
    x = x_next;
    if (slider) {
      // In swing the other legs hold the body: locked from lift-off, back at
      // its nominal height from mid-swing (docs/theory.md section 4).
      if (gait.InSwing(t + time_tol) && !gait.InSwing(t - time_tol)) x.zbd = T(0.0);
      if (std::abs(t - next_reset) <= time_tol) {
        x.zb = T(0.0);
        x.zbd = T(0.0);
      }
    }
    bool finite = std::isfinite(ScalarValue(x.zb)) && std::isfinite(ScalarValue(x.zbd));
    double worst_speed = 0.0;
    for (int i = 0; i < 3; ++i) {
      finite = finite && std::isfinite(ScalarValue(x.theta[i])) &&
               std::isfinite(ScalarValue(x.thetad[i])) && std::isfinite(ScalarValue(x.z[i]));
      worst_speed = std::max(worst_speed, std::abs(ScalarValue(x.thetad[i])));
    }
    if (!finite) {
      std::ostringstream m;
      m << "the state became non-finite (NaN or Inf) at t = " << t << " s";
      failure = {true, t, m.str()};
      break;
    }
    if (worst_speed > s.integration.max_joint_speed_rad_per_s) {
      std::ostringstream m;
      m << "diverged at t = " << t << " s: a joint speed reached " << worst_speed
        << " rad/s, above max_joint_speed_rad_per_s = " << s.integration.max_joint_speed_rad_per_s;
      failure = {true, t, m.str()};
      break;
    }
  }
  if (!failure.failed) {
    loop.Derivative(t, t, x, &k1, &out);
    sink(t, x, out, 0.0);
  }
  return failure;
}

}  // namespace vic::sim
