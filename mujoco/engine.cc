#include "vic/mujoco/engine.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "vic/format_number.h"
#include "vic/mujoco/mujoco_leg.h"
#include "vic/numerics.h"
#include "vic/sim/closed_loop.h"
#include "vic/sim/run_recorder.h"

namespace vic::mujoco {
namespace {

using RowMatrix3d = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// What MuJoCo's control callback applies at every stage of a step: the
// held torque plus J^T f of the environment's force at the foot, with J at
// the stage's own state (as our plant's J^T f_ext at each RK4 stage).
struct StageLoad {
  int foot_site = -1;
  Vector3d tau = Vector3d::Zero();    // N m
  Vector3d force = Vector3d::Zero();  // N, frame H
};
// One per thread, so that runs on several threads do not share it.
thread_local const StageLoad* t_stage_load = nullptr;

void ApplyStageLoad(const mjModel* m, mjData* d) {
  const StageLoad* load = t_stage_load;
  if (!load) return;
  Vector3d q = load->tau;
  if (load->force.squaredNorm() > 0.0) {
    RowMatrix3d J;
    mj_jacSite(m, d, J.data(), nullptr, load->foot_site);
    q += J.transpose() * load->force;
  }
  for (int i = 0; i < 3; ++i) d->qfrc_applied[i] = q[i];
}

// Installs the callback and the thread's load for one run.
class StageLoadScope {
 public:
  explicit StageLoadScope(const StageLoad* load) {
    mjcb_control = ApplyStageLoad;
    t_stage_load = load;
  }
  ~StageLoadScope() { t_stage_load = nullptr; }
  StageLoadScope(const StageLoadScope&) = delete;
  StageLoadScope& operator=(const StageLoadScope&) = delete;
};

// The total contact force on the foot (N, frame H) at MuJoCo's current
// forward pass: each contact's force (mj_contactForce, contact frame) in
// the world frame, signed so that it acts on the foot geom.
Vector3d FootContactForce(const mjModel* m, const mjData* d, int foot_geom) {
  Vector3d total = Vector3d::Zero();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.geom1 != foot_geom && c.geom2 != foot_geom) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    // frame: rows normal, tangent 1, tangent 2; the normal points from
    // geom1 to geom2, and the force acts on geom2 along it.
    const Eigen::Map<const RowMatrix3d> frame(c.frame);
    const Vector3d world = frame.transpose() * Vector3d(f[0], f[1], f[2]);
    total += c.geom2 == foot_geom ? world : Vector3d(-world);
  }
  return total;
}

io::MjcfOptions BaseOptions(const sim::Scenario& s, const EngineOptions& o) {
  io::MjcfOptions mj;
  mj.model_name = s.plant.name;
  mj.timestep_s = s.integration.dt_s;
  mj.rk4 = o.rk4;
  mj.foot_radius_m = o.foot_radius_m;
  return mj;
}

// The contact's diagonal approximation weight (1/kg): MuJoCo's
// body_invweight0 of the translation of the body carrying the foot.
double ContactWeight(const mjModel* m, int foot_site) {
  return m->body_invweight0[2 * m->site_bodyid[foot_site]];
}

// Sets the ground plane's height and both geoms' solref for cycle `g`.
void SetGround(const sim::Scenario& s, const EngineOptions& o, const sim::GroundCycle& g,
               double weight, mjModel* m, int ground_geom, int foot_geom) {
  m->geom_pos[3 * ground_geom + 2] = g.height_m - o.foot_radius_m;
  double solref[2];
  ContactSolref(g.stiffness_N_per_m, s.environment.ground_damping_N_s_per_m, weight, solref);
  for (const int geom : {ground_geom, foot_geom}) {
    m->geom_solref[mjNREF * geom] = solref[0];
    m->geom_solref[mjNREF * geom + 1] = solref[1];
  }
}

}  // namespace

Vector3d FootContactForce(const MujocoLeg& leg) {
  return FootContactForce(leg.model(), leg.data(), mj_name2id(leg.model(), mjOBJ_GEOM, "foot"));
}

void ContactSolref(double stiffness_N_per_m, double damping_N_s_per_m, double contact_weight_per_kg,
                   double solref[2]) {
  solref[0] = -stiffness_N_per_m * contact_weight_per_kg;
  solref[1] = -damping_N_s_per_m * contact_weight_per_kg;
}

std::string ScenarioToMjcf(const sim::Scenario& s, const EngineOptions& o) {
  io::MjcfOptions mj = BaseOptions(s, o);
  if (s.environment.kind != sim::EnvironmentKind::kGround) return io::LegToMjcf(s.plant, mj);
  // The contact weight is MuJoCo's own, from the compiled leg.
  const MujocoLeg leg = MujocoLeg::FromXml(io::LegToMjcf(s.plant, mj), s.plant.name);
  const double weight = ContactWeight(leg.model(), leg.foot_site());
  const sim::GroundCycle& g = s.environment.ground.front();
  mj.with_ground = true;
  mj.ground.height_m = g.height_m;
  ContactSolref(g.stiffness_N_per_m, s.environment.ground_damping_N_s_per_m, weight,
                mj.ground.solref);
  mj.ground.solimp[0] = mj.ground.solimp[1] = o.contact_impedance;
  mj.comment = "scenario '" + s.name + "': the ground of the first gait cycle (k_g " +
               FormatNumber(g.stiffness_N_per_m) + " N/m, c_g " +
               FormatNumber(s.environment.ground_damping_N_s_per_m) +
               " N s/m); solref = (-k_g w, -c_g w), w = " + FormatNumber(weight) +
               " 1/kg (body_invweight0 of the calf)";
  return io::LegToMjcf(s.plant, mj);
}

void CheckMujocoScenario(const sim::Scenario& s) {
  if (s.controller.continuous()) {
    throw std::invalid_argument(
        "controller.rate_Hz = 0 (continuous control): the MuJoCo engine holds the torque "
        "between control ticks (zero-order hold), so it needs a fixed controller rate");
  }
  if (s.environment.kind == sim::EnvironmentKind::kGround &&
      s.environment.ground_tangential_damping_N_s_per_m > 0.0) {
    throw std::invalid_argument(
        "environment.ground_tangential_damping_N_s_per_m = " +
        FormatNumber(s.environment.ground_tangential_damping_N_s_per_m) +
        ": the MuJoCo engine's contact is frictionless (condim 1), like our ground's normal "
        "force; viscous tangential friction has no MuJoCo counterpart here (expected 0)");
  }
  if (s.environment.slider()) {
    throw std::invalid_argument(
        "environment.body_mass_kg = " + FormatNumber(s.environment.body_mass_kg) +
        ": the MuJoCo engine holds the hip fixed; the hip on a slider carrying the body runs in "
        "our engine only (expected 0 here)");
  }
}

sim::RunFailure RunInMujoco(const sim::Scenario& s, const ImpedanceSchedule& schedule,
                            const ImpedanceSchedule* stance_schedule, const EngineOptions& o,
                            const StepSink& sink) {
  CheckMujocoScenario(s);
  MujocoLeg leg = MujocoLeg::FromXml(ScenarioToMjcf(s, o), s.name + " (MJCF)");
  mjModel* m = leg.model();
  mjData* d = leg.data();
  const bool ground = s.environment.kind == sim::EnvironmentKind::kGround;
  const int foot_geom = mj_name2id(m, mjOBJ_GEOM, "foot");
  const double weight = ContactWeight(m, leg.foot_site());

  sim::ClosedLoop<double> loop(s, schedule, stance_schedule);
  const CycloidGait& gait = loop.gait();
  sim::State<double> x = sim::InitialState<double>(s);
  leg.SetState(x.theta, x.thetad);
  StageLoad load;
  load.foot_site = leg.foot_site();
  const StageLoadScope scope(&load);

  const double dt = s.integration.dt_s, t_end = s.integration.duration_s;
  const double Tc = s.controller.period_s();
  const double time_tol = 1e-9 * dt;  // as the simulator's loop
  sim::RunFailure failure;
  long tick = 0;
  double next_tick = 0.0, t = 0.0;
  double next_switch = gait.NextPhaseSwitch(0.0);
  sim::StageOutputs<double> out;
  // The forward pass at the current state with the step's load: the foot,
  // its Jacobian and the contact force for the sample (and kExact feedback).
  auto forward = [&](double t_phase, bool swing) {
    load.force = s.environment.kind == sim::EnvironmentKind::kStanceForce && !swing
                     ? s.environment.stance_force_N
                     : Vector3d::Zero();
    if (ground)
      SetGround(s, o, sim::GroundUnderFoot(s, t_phase), weight, m, leg.ground_geom(), foot_geom);
    mj_forward(m, d);
    DynamicsTerms<double>& p = out.plant.terms;
    RowMatrix3d J;
    mj_jacSite(m, d, J.data(), nullptr, leg.foot_site());
    p.J = J;
    p.foot_H = Eigen::Map<const Vector3d>(d->site_xpos + 3 * leg.foot_site());
    p.foot_velocity_H = p.J * leg.thetad();
    out.force = ground ? FootContactForce(m, d, foot_geom) : load.force;
  };
  auto record = [&](double h, const sim::StageInputs<double>& in) {
    out.desired = in.desired;
    out.tau = loop.held_torque();
    out.force_hat = loop.held_force_hat();
    sink(t, x, out, h);
  };
  for (;;) {
    if (t >= t_end - time_tol) break;
    while (next_switch <= t + time_tol) next_switch = gait.NextPhaseSwitch(next_switch);
    const bool at_tick = t >= next_tick - time_tol;
    if (at_tick) t = next_tick;
    double t_next = t + dt;
    if (t_end < t_next) t_next = t_end;
    if (next_switch < t_next) t_next = next_switch;
    const double tick_after = at_tick ? static_cast<double>(tick + 1) * Tc : next_tick;
    if (tick_after < t_next) t_next = tick_after;
    const double h = t_next - t;
    const sim::StageInputs<double> in = loop.InputsAt(t, t + 0.5 * h);
    x.theta = leg.theta();
    x.thetad = leg.thetad();
    forward(in.t_phase, in.swing);
    if (at_tick) {
      // The controller's tick: it reads the joint angles and rates only
      // (and, with kExact feedback, MuJoCo's contact force).
      const Vector3d force_true =
          s.controller.force_feedback == sim::ForceFeedback::kExact ? out.force : Vector3d::Zero();
      loop.ControlUpdate(t, Tc, x, force_true, &x.z, tick == 0);
      ++tick;
      next_tick = static_cast<double>(tick) * Tc;
    }
    load.tau = loop.held_torque();
    if (IsFootJacobianSingular(out.plant.terms.J.determinant(), s.plant)) {
      std::ostringstream msg;
      msg << "singular pose at t = " << t << " s: det J = " << out.plant.terms.J.determinant()
          << " (knee straight or folded, or foot level with the hip axis)";
      failure = {true, t, msg.str()};
      break;
    }
    // The sample's contact force is the one of the new torque.
    if (at_tick && ground) forward(in.t_phase, in.swing);
    record(h, in);
    m->opt.timestep = h;
    mj_step(m, d);
    t = t_next;
    const Vector3d theta = leg.theta(), thetad = leg.thetad();
    if (!theta.allFinite() || !thetad.allFinite()) {
      std::ostringstream msg;
      msg << "the state became non-finite (NaN or Inf) at t = " << t << " s";
      failure = {true, t, msg.str()};
      break;
    }
    const double speed = thetad.cwiseAbs().maxCoeff();
    if (speed > s.integration.max_joint_speed_rad_per_s) {
      std::ostringstream msg;
      msg << "diverged at t = " << t << " s: a joint speed reached " << speed
          << " rad/s, above max_joint_speed_rad_per_s = "
          << s.integration.max_joint_speed_rad_per_s;
      failure = {true, t, msg.str()};
      break;
    }
  }
  if (!failure.failed) {
    x.theta = leg.theta();
    x.thetad = leg.thetad();
    const sim::StageInputs<double> in = loop.InputsAt(t, t);
    forward(in.t_phase, in.swing);
    record(0.0, in);
  }
  return failure;
}

sim::SimulationResult SimulateInMujoco(const sim::Scenario& s, const EngineOptions& o,
                                       const sim::SimulationProgress& progress) {
  sim::PrepareRecordedRun(s);
  CheckMujocoScenario(s);
  sim::RunRecorder recorder(s, progress);
  return recorder.Finish(
      RunInMujoco(s, s.schedule, nullptr, o,
                  [&](double t, const sim::State<double>& x, const sim::StageOutputs<double>& out,
                      double h) { recorder.Record(t, x, out, h); }));
}

}  // namespace vic::mujoco
