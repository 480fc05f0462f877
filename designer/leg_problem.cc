#include "vic/designer/leg_problem.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "vic/designer/designer.h"
#include "vic/format_number.h"
#include "vic/leg_dynamics.h"
#include "vic/stability_conditions.h"

namespace vic::design {
namespace {

namespace ref = paper_reference;

// The paper leg's default problem (data/default_design.yaml), the numbers
// the rules scale. Lengths in m, times in s, forces in N, stiffnesses in N/m.
constexpr double kPeriod_s = 1.0;
constexpr double kSwingFraction = 0.25;  // swing_s / period_s
constexpr double kStep_m = 0.2;          // x_end - x_start
constexpr double kStanceDepth_m = 0.482;
constexpr double kSwingHeight_m = 0.15;
constexpr double kInitialError_m = 0.002;
constexpr double kForceLimit_N = 150.0;
constexpr double kStanceForce_N = 0.3;  // without a body
constexpr double kContactForceWeight_m2_per_N2 = 1e-8;
constexpr double kGroundDamping_N_s_per_m = 20.0;
struct ReferenceGround {
  double stiffness_N_per_m, offset_m;  // height above the stance path
};
constexpr ReferenceGround kGround[] = {
    {2000.0, -0.010}, {50000.0, 0.015}, {10000.0, 0.020}, {25000.0, 0.005}};
// The box around the scale of each gain.
constexpr double kStiffnessRange = 2000.0;  // K_max / K_min
constexpr double kHBelowBand = 0.4;         // H_min = 0.4 min lambda_min(M_e)
constexpr double kHAboveBand = 2.0;         // H_max = 2 max lambda_max(M_e)
constexpr double kDampingLow = 2.0;         // D_min = 2 sqrt(K_min H_min)
constexpr double kDampingHigh = 3.5;        // D_max = 3.5 sqrt(K_max H_max)
constexpr double kAlphaRange_per_s[2] = {0.1, 100.0};
// The start: K = K_max / 25 (the paper's 800 N/m), damping ratio 0.95,
// alpha 5 / s, all times scaled.
constexpr double kStartStiffnessFraction = 1.0 / 25.0;
constexpr double kStartDampingRatio = 0.95;
constexpr double kStartAlpha_per_s = 5.0;
// The body's sag the stance stiffness should hold the share within.
constexpr double kSagFraction = 0.02;
// Controller noise (encoder and its derivative), as the default problem.
constexpr double kAngleNoise_rad = 1e-4;
constexpr double kRateNoise_rad_per_s = 1e-2;
constexpr double kDesignStep_s = 1e-3;
constexpr double kValidationStep_s = 1e-4;

// 4 significant digits as a user writes them: 57150, not 5.715e+04 (plain
// decimal from 0.0001 to below 1e16, else "%.4g").
std::string Num(double v) {
  const double r = std::stod(FormatNumber(v, "%.4g"));
  if (r == 0.0 || !(std::abs(r) >= 1e-4 && std::abs(r) < 1e16)) return FormatNumber(v, "%.4g");
  const int decimals = std::max(0, 3 - static_cast<int>(std::floor(std::log10(std::abs(r)))));
  char format[16];
  std::snprintf(format, sizeof format, "%%.%df", decimals);
  std::string out = FormatNumber(r, format);
  if (out.find('.') != std::string::npos) {
    out.erase(out.find_last_not_of('0') + 1);
    if (out.back() == '.') out.pop_back();
  }
  return out;
}

// The largest step no longer than `most` that divides the control period.
double StepWithin(double tick_s, double most) { return tick_s / std::ceil(tick_s / most - 1e-9); }

sim::ControllerOptions Controller(const LegModel& leg, double rate_Hz, std::uint64_t seed) {
  sim::ControllerOptions c;
  c.rate_Hz = rate_Hz;
  c.force_feedback = sim::ForceFeedback::kObserver;
  c.torque_limits = std::any_of(leg.torque_limit_Nm.begin(), leg.torque_limit_Nm.end(),
                                [](double t) { return std::isfinite(t); });
  c.angle_noise_rad = kAngleNoise_rad;
  c.rate_noise_rad_per_s = kRateNoise_rad_per_s;
  c.noise_seed = seed;
  return c;
}

class Builder {
 public:
  Builder(const LegModel& leg, const LegProblemFacts& facts) : leg_(leg), facts_(facts) {}

  LegProblem Build() {
    CheckFacts();
    L_ = LegLength(leg_);
    if (!(L_ > 0.0)) throw std::invalid_argument("leg: its length (hip pitch to foot) is 0");
    length_scale_ = L_ / ref::kLegLength_m;
    time_scale_ = std::sqrt(length_scale_);
    Say("leg length L = " + Num(L_) + " m: |knee - hip pitch| + |foot - knee|; lengths scale by " +
        "L / " + Num(ref::kLegLength_m) + " m = " + Num(length_scale_) +
        " (the paper leg's), times by its square root " + Num(time_scale_) +
        " (equal Froude number)");
    Load();
    Gait();
    Box();
    Start();
    Scenarios();
    Rest();
    return std::move(out_);
  }

 private:
  void Say(const std::string& line) { out_.derivations.push_back(line); }

  void CheckFacts() const {
    if (facts_.legs < 1)
      throw std::invalid_argument("legs: expected at least 1, got " + std::to_string(facts_.legs));
    if (!(std::isfinite(facts_.body_mass_kg) && facts_.body_mass_kg >= 0.0))
      throw std::invalid_argument("body mass: expected a mass >= 0 in kg, got " +
                                  FormatNumber(facts_.body_mass_kg));
    if (!(std::isfinite(facts_.control_rate_Hz) && facts_.control_rate_Hz > 0.0))
      throw std::invalid_argument("control rate: expected a rate > 0 in Hz, got " +
                                  FormatNumber(facts_.control_rate_Hz));
  }

  // W and the force and stiffness scales.
  void Load() {
    tick_s_ = 1.0 / facts_.control_rate_Hz;
    const double m_leg = LegMass(leg_);
    const double duty = 1.0 - kSwingFraction;
    n_stance_ = std::max(1.0, facts_.legs * duty);
    share_kg_ = facts_.body_mass_kg / n_stance_;
    const double W = (m_leg + share_kg_) * kGravity_m_per_s2;
    force_scale_ = (m_leg + share_kg_) / ref::kStandingMass_kg;
    stiffness_scale_ = force_scale_ / length_scale_;
    // The ground against the leg's own weight: the foot's contact frequency
    // sqrt(k / m_foot) then scales as sqrt(g / L), as the gait's does.
    ground_scale_ = (m_leg / ref::kLegMass_kg) / length_scale_;
    Say("body m_b = " + Num(facts_.body_mass_kg) + " kg (" + facts_.body_source +
        ") over n = " + "max(1, " + std::to_string(facts_.legs) + " legs x duty " + Num(duty) +
        ") = " + Num(n_stance_) + " legs in stance");
    Say("standing load W = (m_leg " + Num(m_leg) + " kg + m_b / n " + Num(share_kg_) +
        " kg) g = " + Num(W) + " N; forces scale by W / (" + Num(ref::kStandingMass_kg) +
        " kg g, the paper leg's with its body's share) = " + Num(force_scale_) +
        ", stiffnesses by that over the length scale = " + Num(stiffness_scale_) +
        "; the ground's by the leg's own weight over the paper leg's, over the length scale = " +
        Num(ground_scale_));
  }

  void Gait() {
    DesignProblem& p = out_.problem;
    if (facts_.gait) {
      p.gait = *facts_.gait;
      Say("gait: as given");
      return;
    }
    // The hip pitch axis (joint 2) at the reference posture, frame C.
    const Vector3d q = leg_.reference_posture_rad;
    const Matrix3d R1 = leg_.chain.fixed_rotation[0] *
                        Eigen::AngleAxisd(q[0], leg_.joint[0].axis).toRotationMatrix();
    const Vector3d hip = R1 * leg_.joint[1].origin_xyz_m;
    const Vector3d foot = ForwardKinematics<double>(leg_, q);
    // A whole number of control ticks, four to a period (the swing a quarter).
    const double period = kPeriod_s * time_scale_;
    const double quarters = std::max(1.0, std::round(period / (4.0 * tick_s_)));
    p.gait.period_s = 4.0 * quarters * tick_s_;
    p.gait.swing_s = quarters * tick_s_;
    const double half_step = 0.5 * kStep_m * length_scale_;
    p.gait.x_start_m = hip.x() - half_step;
    p.gait.x_end_m = hip.x() + half_step;
    p.gait.z_stance_m = hip.z() - kStanceDepth_m * length_scale_;
    p.gait.height_m = kSwingHeight_m * length_scale_;
    p.gait.y_m = foot.y();
    p.gait.stance = StanceMode::kReturn;
    Say("gait.period_s = " + Num(p.gait.period_s) + " s: " + Num(kPeriod_s) + " s x " +
        Num(time_scale_) + " = " + Num(period) + " s, rounded to " +
        std::to_string(4 * static_cast<int>(quarters)) + " control ticks of " + Num(tick_s_ * 1e3) +
        " ms; gait.swing_s = " + Num(p.gait.swing_s) + " s, a quarter");
    Say("gait: step " + Num(2.0 * half_step) + " m (" + Num(kStep_m) + " m x " +
        Num(length_scale_) + ") centred under the hip pitch axis at x = " + Num(hip.x()) +
        " m; stance height z_s = " + Num(p.gait.z_stance_m) + " m (" + Num(kStanceDepth_m) +
        " m x " + Num(length_scale_) + " below it); swing height " + Num(p.gait.height_m) + " m (" +
        Num(kSwingHeight_m) + " m x " + Num(length_scale_) + "); y = " + Num(p.gait.y_m) +
        " m, the foot's at the reference posture");
  }

  void Box() {
    DesignProblem& p = out_.problem;
    std::string why;
    if (!ComputeTrajectoryProfile(leg_, CycloidGait(p.gait), p.trajectory_step_s, &profile_, &why))
      throw std::invalid_argument("gait: " + why + " (leg '" + leg_.name + "')");
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (int j = 0; j < profile_.samples(); ++j) {
      lo = std::min(lo, profile_.me_min_kg[j]);
      hi = std::max(hi, profile_.me_max_kg[j]);
    }
    p.bounds.H_kg = {kHBelowBand * lo, kHAboveBand * hi};
    Say("bounds.H_kg = [" + Num(p.bounds.H_kg.lower) + ", " + Num(p.bounds.H_kg.upper) +
        "]: lambda(M_e) spans " + Num(lo) + "-" + Num(hi) + " kg along the gait; " +
        Num(kHBelowBand) + " x its least, " + Num(kHAboveBand) + " x its largest");
    const double tau = *std::min_element(leg_.torque_limit_Nm.begin(), leg_.torque_limit_Nm.end());
    double k_max = 0.0;
    if (std::isfinite(tau)) {
      k_max =
          ref::kMaxStiffness_N_per_m * (tau / ref::kTorque_Nm) / (length_scale_ * length_scale_);
      Say("bounds.K_N_per_m upper " + Num(k_max) + " N/m: the weakest joint's " + Num(tau) +
          " N m over L holds " + Num(tau / L_) + " N at the foot, at an error of L / " +
          Num(ref::kLegLength_m * ref::kMaxStiffness_N_per_m /
              (ref::kTorque_Nm / ref::kLegLength_m)) +
          " (the paper leg's 20000 N/m at 15 N m)");
    } else {
      k_max = ref::kMaxStiffness_N_per_m * stiffness_scale_;
      Say("bounds.K_N_per_m upper " + Num(k_max) +
          " N/m: the leg has no torque limit, so 20000 N/m x the stiffness scale");
    }
    p.bounds.K_N_per_m = {k_max / kStiffnessRange, k_max};
    Say("bounds.K_N_per_m lower " + Num(p.bounds.K_N_per_m.lower) + " N/m: the upper / " +
        Num(kStiffnessRange));
    p.bounds.D_N_s_per_m = {kDampingLow * std::sqrt(p.bounds.K_N_per_m.lower * p.bounds.H_kg.lower),
                            kDampingHigh * std::sqrt(k_max * p.bounds.H_kg.upper)};
    Say("bounds.D_N_s_per_m = [" + Num(p.bounds.D_N_s_per_m.lower) + ", " +
        Num(p.bounds.D_N_s_per_m.upper) + "]: " + Num(kDampingLow) + " sqrt(K_min H_min), " +
        Num(kDampingHigh) + " sqrt(K_max H_max)");
    p.bounds.alpha_per_s = {kAlphaRange_per_s[0] / time_scale_, kAlphaRange_per_s[1] / time_scale_};
    Say("bounds.alpha_per_s = [" + Num(p.bounds.alpha_per_s.lower) + ", " +
        Num(p.bounds.alpha_per_s.upper) + "]: [" + Num(kAlphaRange_per_s[0]) + ", " +
        Num(kAlphaRange_per_s[1]) + "] / s over the time scale");
  }

  void Start() {
    DesignProblem& p = out_.problem;
    // H in the middle of Assumption 3's band, as the designer's own start.
    StartGains s = DefaultStart(p, profile_);
    auto clamp = [](double v, const PositiveRange& r) {
      return std::min(r.upper, std::max(r.lower, v));
    };
    s.K_N_per_m = clamp(kStartStiffnessFraction * p.bounds.K_N_per_m.upper, p.bounds.K_N_per_m);
    s.D_N_s_per_m =
        clamp(2.0 * kStartDampingRatio * std::sqrt(s.K_N_per_m * s.H_kg), p.bounds.D_N_s_per_m);
    // alpha well inside C3's D - alpha H > 0.
    s.alpha_per_s = clamp(std::min(kStartAlpha_per_s / time_scale_, 0.5 * s.D_N_s_per_m / s.H_kg),
                          p.bounds.alpha_per_s);
    p.start = s;
    Say("start: H " + Num(s.H_kg) + " kg (the middle of Assumption 3's band), K " +
        Num(s.K_N_per_m) + " N/m (K_max / 25), D " + Num(s.D_N_s_per_m) + " N s/m (damping ratio " +
        Num(kStartDampingRatio) + "), alpha " + Num(s.alpha_per_s) + " / s (" +
        Num(kStartAlpha_per_s) + " / s over the time scale, below D / 2H)");
  }

  void Scenarios() {
    DesignProblem& p = out_.problem;
    const double e0 = kInitialError_m * length_scale_;
    Say("initial error (" + Num(e0) + ", 0, " + Num(-e0) + ") m: " + Num(kInitialError_m) +
        " m x the length scale; noise " + Num(kAngleNoise_rad) + " rad and " +
        Num(kRateNoise_rad_per_s) + " rad/s (encoders: not scaled); control at " +
        Num(facts_.control_rate_Hz) + " Hz with the observer and the torque limits");
    auto base = [&](const std::string& name, std::uint64_t seed, double cycles) {
      DesignScenario d;
      sim::Scenario& s = d.scenario;
      s.name = name;
      s.plant = leg_;
      s.gait = p.gait;
      s.controller = Controller(leg_, facts_.control_rate_Hz, seed);
      s.integration.duration_s = cycles * p.gait.period_s;
      s.integration.dt_s = StepWithin(tick_s_, kValidationStep_s);
      s.integration.initial_position_error_m = Vector3d(e0, 0.0, -e0);
      return d;
    };
    DesignScenario load = base(facts_.body_mass_kg > 0.0 ? "body load" : "stance force", 1, 1.0);
    load.scenario.controller_model = ScaleMasses(leg_, {1.2, 0.8, 1.2});
    load.scenario.environment.kind = sim::EnvironmentKind::kStanceForce;
    if (facts_.body_mass_kg > 0.0) {
      BodyLoad b;
      b.body_mass_kg = facts_.body_mass_kg;
      b.legs_in_stance = n_stance_;
      b.max_sag_m = kSagFraction * L_;
      p.body = b;
      Say("body load: " + Num(b.share_N()) + " N up at the foot in stance (m_b g / n); max sag " +
          Num(b.max_sag_m) + " m (" + Num(kSagFraction) + " L)");
    } else {
      const double f = kStanceForce_N * force_scale_;
      load.scenario.environment.stance_force_N = Vector3d(0.0, 0.0, f);
      Say("stance force " + Num(f) + " N: " + Num(kStanceForce_N) +
          " N x the force scale (no body)");
    }
    DesignScenario terrain = base("changing terrain", 2, 4.0);
    terrain.scenario.controller_model = ScaleMasses(leg_, {0.8, 1.2, 0.85});
    sim::EnvironmentOptions& env = terrain.scenario.environment;
    env.kind = sim::EnvironmentKind::kGround;
    env.ground.clear();
    std::string heights, stiffnesses;
    for (const ReferenceGround& g : kGround) {
      env.ground.push_back(
          {g.stiffness_N_per_m * ground_scale_, p.gait.z_stance_m + g.offset_m * length_scale_});
      heights += (heights.empty() ? "" : ", ") + Num(g.offset_m * length_scale_ * 1e3);
      stiffnesses += (stiffnesses.empty() ? "" : ", ") + Num(env.ground.back().stiffness_N_per_m);
    }
    env.ground_damping_N_s_per_m = kGroundDamping_N_s_per_m * ground_scale_ * time_scale_;
    Say("terrain: " + heights + " mm above z_s (-10, 15, 20, 5 mm x the length scale), " +
        stiffnesses + " N/m (2000, 50000, 10000, 25000 N/m x the ground's scale), damping " +
        Num(env.ground_damping_N_s_per_m) + " N s/m (20 N s/m x the ground's and time scales)");
    p.scenarios = {load, terrain};
    if (p.body) ApplyBodyLoad(&p);
    p.limits.peak_contact_force_N = kForceLimit_N * force_scale_;
    const double unit_m = 1e-3 * length_scale_, unit_N = 10.0 * force_scale_;
    p.weights.contact_force_m2_per_N2 = kContactForceWeight_m2_per_N2 *
                                        (length_scale_ / force_scale_) *
                                        (length_scale_ / force_scale_);
    Say("limits.peak_contact_force_N = " + Num(p.limits.peak_contact_force_N) +
        " N: " + Num(kForceLimit_N) + " N x the force scale; the contact force weight prices " +
        Num(unit_N) + " N as " + Num(unit_m * 1e3) + " mm (10 N as 1 mm, scaled)");
  }

  void Rest() {
    DesignProblem& p = out_.problem;
    p.name = leg_.name + ": the default problem scaled to this leg";
    p.leg = leg_;
    p.family.harmonics = 4;
    p.family.structure = MatrixStructure::kDiagonal;
    p.search.design_dt_s = StepWithin(tick_s_, kDesignStep_s * std::min(1.0, time_scale_));
    p.export_rate_Hz = facts_.control_rate_Hz;
    Say("family, eps, samples, search and acceptance: the default problem's; search step " +
        Num(p.search.design_dt_s) +
        " s (1 ms x the time scale, at most 1 ms, dividing the control period); gain table at "
        "the control rate");
  }

  const LegModel& leg_;
  const LegProblemFacts& facts_;
  LegProblem out_;
  TrajectoryProfile profile_;
  double L_ = 0.0, length_scale_ = 1.0, time_scale_ = 1.0, tick_s_ = 2e-3;
  double n_stance_ = 1.0, share_kg_ = 0.0, force_scale_ = 1.0, stiffness_scale_ = 1.0;
  double ground_scale_ = 1.0;
};

}  // namespace

double LegLength(const LegModel& leg) {
  const ChainShape shape = ComputeChainShape(leg);
  return shape.segment_length_m[1] + shape.segment_length_m[2];
}

LegProblem ScaledDesignProblem(const LegModel& leg, const LegProblemFacts& facts) {
  return Builder(leg, facts).Build();
}

}  // namespace vic::design
