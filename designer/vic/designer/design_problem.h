#pragma once
// The design problem of docs/theory.md section 10: which schedules may be chosen (the family
// and its bounds), which must be rejected (the stability conditions with
// margin eps, Assumption 3, the scenarios' limits), and what is minimised
// (the tracking error of closed-loop simulations of the design scenarios).
//
// Every field has a default; DesignProblem::IsValid() says which field is
// wrong and why. The YAML form is read in io/design_problem_yaml.h; the
// commented default problem is data/default_design.yaml.
//
// Units: H in kg, D in N s/m, K in N/m, alpha in 1/s, times in s, forces in
// N, torques in N m, tracking errors in m.
//
// Common mistakes:
//  - A problem whose scenarios have an exact controller model, exact force
//    feedback and no initial error has e = 0 for every schedule (docs/theory.md section 10):
//    the search then has nothing to minimise. IsValid() rejects it.
//  - eps has the unit of each condition's matrix (kg for H and Assumption 3,
//    N/m for K and C2, ...): one number means different things for different
//    conditions, exactly as in `vic verify --eps`.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "vic/certifier.h"
#include "vic/gait.h"
#include "vic/leg_model.h"
#include "vic/sim/scenario.h"
#include "vic/stability_conditions.h"

namespace vic::design {

/// Upper limits of the design problem's counts: DesignProblem::IsValid and
/// SearchOptions::IsValid check them, and the YAML reader reports them at
/// the field. Beyond them a design would run for days, not fail.
inline constexpr int kMaxFamilyHarmonics = 8;           ///< family.harmonics
inline constexpr int kMaxDesignSamples = 100000;        ///< design_samples per period
inline constexpr int kMaxTighteningRounds = 10;         ///< acceptance.max_tightening_rounds
inline constexpr int kMaxGradientEvaluations = 100000;  ///< search.gradient_evaluations
inline constexpr int kMaxRandomStarts = 1000;           ///< search.random_starts
inline constexpr int kMaxLocalEvaluations = 1000000;    ///< search.local_evaluations
inline constexpr int kMaxBestPointRestarts = 100;       ///< search.best_point_restarts
inline constexpr int kMaxScreeningEvaluations =
    kMaxGradientEvaluations;              ///< search.screening_evaluations
inline constexpr int kMaxThreads = 1024;  ///< search.threads

/// Shape of every coefficient matrix of H, D and K.
enum class MatrixStructure {
  kDiagonal,  ///< 3 entries per coefficient (the common case)
  kFull,      ///< symmetric: 6 entries per coefficient
};

/// "diagonal" or "full".
const char* StructureName(MatrixStructure s);

/// The schedules searched (docs/theory.md section 7, 10): H, D, K are Fourier series with
/// `harmonics` harmonics of w = 2 pi / T_gait, so they repeat every gait
/// cycle; alpha is constant.
struct ScheduleFamilyOptions {
  /// N. 0 = constant gains (the baseline the variable design must beat).
  int harmonics = 1;
  MatrixStructure structure = MatrixStructure::kDiagonal;
  /// Two schedules of this shape, the first applied in the swing phase of
  /// the desired gait and the second in its stance phase, switched at
  /// lift-off and touch-down (the switched baseline of docs/theory.md section 10, with
  /// harmonics = 0). Not certifiable: the jumps are outside docs/theory.md section 8.
  bool switched = false;
};

/// A closed interval [lower, upper] with 0 < lower <= upper.
struct PositiveRange {
  double lower = 0.0;
  double upper = 0.0;
};

/// The search box. The constant (mean) diagonal entries of H, D, K and alpha
/// are searched on a log scale within their ranges; every other coefficient
/// is bounded relative to the constant diagonal, which keeps the box
/// meaningful whatever the magnitudes.
struct DesignBounds {
  PositiveRange H_kg{0.05, 1.0};           ///< each diagonal entry of H0, kg
  PositiveRange D_N_s_per_m{1.0, 500.0};   ///< each diagonal entry of D0, N s/m
  PositiveRange K_N_per_m{10.0, 20000.0};  ///< each diagonal entry of K0, N/m
  PositiveRange alpha_per_s{0.1, 100.0};   ///< alpha, 1/s
  /// Each harmonic coefficient entry (i, j) of A = H, D, K is bounded by
  /// this fraction of sqrt(A0_ii A0_jj): 0.9 lets a gain swing to 10 % of
  /// its mean with one harmonic. In [0, 1).
  double max_relative_harmonic = 0.9;
  /// Full structure only: each off-diagonal entry of A0 is bounded by this
  /// fraction of sqrt(A0_ii A0_jj). In [0, 1).
  double max_relative_coupling = 0.5;
};

/// Checks the family and its bounds as DesignProblem::IsValid does (the
/// harmonics 0 to 8, every range 0 < lower <= upper, the relative bounds in
/// [0, 1)): on failure returns false and says which field and why.
bool IsValidFamily(const ScheduleFamilyOptions& family, const DesignBounds& bounds,
                   std::string* error);

/// Terms and weights of the objective. The objective is
///   J = sum_s w_s mean_k w_p(t_k) ( |P e(t_k)|^2 + w_f |f - f_hat|^2 + w_c |f|^2
///                                   + w_tau |tau|^2 )
/// over the samples t_k of scenario s, in m^2, with w_p = 1 in swing and
/// stance_weight in stance, and P e the error that counts as tracking (docs/theory.md
/// section 10; objective.h): all axes in swing off the ground, x and y in stance and
/// in contact. It is reported as sqrt(J) in m (a weighted RMS foot error
/// when the optional weights are 0), and each term on its own.
struct ObjectiveWeights {
  /// w_p in the stance phase (dimensionless, >= 0; swing counts 1). Below 1
  /// for a problem where the swing path must be tracked precisely (foot
  /// placement) while in stance the foot may yield to the ground: there the
  /// desired path runs into the terrain and following it is not the aim.
  double stance_weight = 1.0;
  /// w_f: weight of the force-estimate error, m^2/N^2 (0 = not counted).
  double force_error_m2_per_N2 = 0.0;
  /// w_c: weight of the contact force itself, m^2/N^2 (0 = not counted): a
  /// soft alternative or complement to limits.peak_contact_force_N.
  double contact_force_m2_per_N2 = 0.0;
  /// w_tau: weight of the joint torque (effort), m^2/(N m)^2 (0 = not counted).
  double effort_m2_per_N2m2 = 0.0;
  /// Sample spacing of scenarios with continuous control, s. A fixed-rate
  /// controller is sampled at its own ticks (always step boundaries).
  double continuous_sample_interval_s = 1e-3;
};

/// Limits every simulation of a candidate must respect (docs/theory.md section 10).
struct ScenarioLimits {
  /// Largest applied joint torque |tau_i|, N m (joints 1-3); infinity = none.
  /// The plant saturates at the leg's torque_limit_Nm whatever this is, so a
  /// limit below that keeps a torque reserve.
  std::array<double, 3> max_torque_Nm{std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::infinity()};
  /// Largest contact force |f| on the foot over a run, N; infinity = none.
  double peak_contact_force_N = std::numeric_limits<double>::infinity();

  bool any() const;
};

/// One closed-loop simulation the objective is made of.
struct DesignScenario {
  /// Plant, controller model, environment, controller and integration. Its
  /// `schedule` is replaced by each candidate; its gait and plant must be the
  /// problem's.
  sim::Scenario scenario;
  /// w_s >= 0, dimensionless.
  double weight = 1.0;
};

/// A constant diagonal schedule to start from (each gain = value * I).
struct StartGains {
  double H_kg = 0.3;
  double D_N_s_per_m = 30.0;
  double K_N_per_m = 600.0;
  double alpha_per_s = 5.0;
};

/// NLopt's gradient-based method of the search's gradient stages. All three
/// take the exact gradients of the objective, the conditions and the limits;
/// docs/design.md compares them on the default problem.
enum class GradientMethod {
  kCcsaq,  ///< NLopt LD_CCSAQ: conservative convex separable quadratic approximations (the default)
  kSlsqp,  ///< NLopt LD_SLSQP: sequential quadratic programming, quasi-Newton
  kMma,    ///< NLopt LD_MMA: the method of moving asymptotes
};

/// Every gradient method, the default first.
inline constexpr GradientMethod kGradientMethods[] = {GradientMethod::kCcsaq,
                                                      GradientMethod::kSlsqp, GradientMethod::kMma};
/// "ccsaq", "slsqp", "mma": the names of search.gradient_method.
const char* GradientMethodName(GradientMethod m);
/// The method of a name GradientMethodName gives; false for any other.
bool ParseGradientMethod(const std::string& name, GradientMethod* out);
/// The NLopt algorithm, as a report names it ("NLopt LD_CCSAQ").
const char* GradientMethodAlgorithm(GradientMethod m);

/// How the search runs (designer.h, search.h).
struct SearchOptions {
  /// Seed of every random choice (the random starts); a seed gives one
  /// result, whatever the thread count.
  std::uint64_t seed = 1;
  /// The method of the gradient stages.
  GradientMethod gradient_method = GradientMethod::kCcsaq;
  /// Gradient evaluations of a gradient stage (each one the objective's
  /// gradient over every scenario: an adjoint or a forward-mode pass,
  /// docs/design.md gives the costs). 0 skips the stage.
  int gradient_evaluations = 25;
  /// Gradient stages from the best point once every start has had its own,
  /// each with gradient_evaluations and a fresh local model; they end at the
  /// first that does not improve the best point by 0.1 %.
  int best_point_restarts = 2;
  /// Screening: with several starts, each one's gradient stage first gets
  /// only this many evaluations; the best point they reach then gets the
  /// whole gradient_evaluations (before the best-point restarts). 0, or a
  /// value not below gradient_evaluations, gives every start the whole
  /// budget. The budget then goes to one path instead of being spread over
  /// the starts, at fewer simulations than without a screen for a result
  /// as good (docs/design.md, "What each choice gives", compares them over seeds).
  int screening_evaluations = 5;
  /// Seeded starts added around the first start of each family's search.
  int random_starts = 2;
  /// Derivative-free polish (NLopt LN_COBYLA) after the gradient stage:
  /// simulations at most. 0 (the default) skips it; on the default problem
  /// it did not improve on the gradient stage (docs/design.md).
  int local_evaluations = 0;
  /// Worker threads, the caller included; 0 = all cores. Results do not
  /// depend on it.
  int threads = 0;
  /// Integration step of the search's simulations, s; 0 = each scenario's
  /// own dt_s. Validation always uses the scenario's own dt_s.
  double design_dt_s = 1e-3;
  /// Stop the search's stages once this much wall time has passed, s
  /// (0 = no limit). A time limit makes results depend on the machine, so it
  /// is off by default.
  double max_seconds = 0.0;

  bool IsValid(std::string* error) const;
};

/// How a result is accepted (docs/theory.md section 10: certified, then a validation run).
struct AcceptanceOptions {
  /// The independent certifier's options (eps is the problem's). Its
  /// initial_intervals is its own grid, finer than the design samples; its
  /// tube (acceptance.tube_m, tube_velocity_mps; default 0, 0: the desired
  /// motion, which any leg's design can be certified on) is the set of
  /// motions Assumption 3 and Theorem 1 are certified for, all t.
  CertifierOptions certifier;
  /// Certification failures (violations between the design samples) are
  /// answered by doubling the design samples and raising the design margin,
  /// then searching again from the last design: at most this many times.
  int max_tightening_rounds = 3;
};

/// The body's share the leg carries in stance (docs/theory.md section 10,
/// "The body's load in stance"): in every stance-force scenario the
/// environment pushes the foot up with share_N() in the stance phase; in
/// every ground scenario the hip rides on a vertical slider carrying
/// share_kg() in the stance phase (environment.body_mass_kg). In both the
/// foot's rise beyond max_sag_m (the body's sag) counts in the objective.
struct BodyLoad {
  double body_mass_kg = 0.0;    ///< the mass the legs in stance carry, kg
  double legs_in_stance = 0.0;  ///< how many legs share it (e.g. 4 x the duty factor)
  double max_sag_m = 0.0;       ///< the sag the stance stiffness should hold the share within, m
  /// m_b / n, kg.
  double share_kg() const;
  /// m_b g / n, N.
  double share_N() const;
};

/// The engines of a design's validation runs (`validation.engines`,
/// docs/design.md): ours always, since acceptance rests on its runs alone;
/// MuJoCo besides when listed, run by `vic design` (the designer does not
/// know MuJoCo).
struct ValidationOptions {
  /// Also run every validation scenario of the designed, constant and
  /// switched schedules in MuJoCo, for the report's side-by-side table.
  bool mujoco = false;
  /// MuJoCo's solimp impedance d of the foot's contact, 0.0001 to 0.9999
  /// (the MuJoCo engine's EngineOptions, docs/mujoco.md): at the default
  /// 0.0001 its normal force is our spring-damper's; MuJoCo's usual 0.9
  /// makes the ground stiffer under a sustained load.
  double mujoco_contact_impedance = 0.0001;
};

struct DesignProblem {
  std::string name = "design";
  LegModel leg;         ///< the plant of every scenario
  GaitParameters gait;  ///< the desired gait; w = 2 pi / gait.period_s
  ScheduleFamilyOptions family;
  DesignBounds bounds;
  /// Margin of every condition: lambda_min(S) >= eps at the design samples
  /// and, for acceptance, for all t (certified). In each condition's unit.
  double eps = 1e-3;
  /// The condition set designed for: only kRederived is possible (C4p fails
  /// for every periodic schedule, docs/theory.md section 8).
  ConditionSet conditions = ConditionSet::kRederived;
  /// Samples per schedule period at which the schedule conditions are
  /// constrained during the search (>= 8). Acceptance certifies between them.
  int design_samples = 64;
  /// Step of the samples along the gait for Assumption 3 (and Theorem 1 at
  /// acceptance), s. The certifier samples Assumption 3 at the same times.
  double trajectory_step_s = 1e-3;
  ObjectiveWeights weights;
  ScenarioLimits limits;
  std::vector<DesignScenario> scenarios;
  /// The body's share in stance; none = no body load (each stance-force
  /// scenario's own stance_force_N).
  std::optional<BodyLoad> body;
  /// The search's feasible start; none = derived from the bounds and
  /// Assumption 3 (designer.cc). Checked, not trusted: a start outside the
  /// conditions is moved inside by the gradient stage that starts from it.
  std::optional<StartGains> start;
  SearchOptions search;
  AcceptanceOptions acceptance;
  ValidationOptions validation;
  /// Also search the best constant-gain schedule (harmonics = 0) with the
  /// same stages, report it and start the variable search from it too.
  bool constant_baseline = true;
  /// Also search the best switched schedule (one constant set in swing,
  /// another in stance, docs/theory.md section 10) with the same stages, scenarios, limits and
  /// budget; simulated and compared, reported as not certifiable.
  bool switched_baseline = true;
  /// Rate of the exported gain table, Hz (rows = rate * gait period).
  double export_rate_Hz = 500.0;

  /// Base angular frequency of the family, rad/s: 2 pi / gait period.
  double omega_rad_per_s() const;

  /// Checks every field and that the scenarios share the problem's leg and
  /// gait and carry something that makes gains matter (docs/theory.md section 10). On failure
  /// returns false and says which field and why (when `error` is not null).
  bool IsValid(std::string* error) const;
};

/// Sets the stance force of every stance-force scenario of `p` to the body's
/// share, (0, 0, p->body->share_N()) in frame H, and the slider's mass of
/// every ground scenario to share_kg(); nothing without a body.
void ApplyBodyLoad(DesignProblem* p);

}  // namespace vic::design
