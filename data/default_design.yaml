# The default design problem: what `vic design` runs without arguments
# (docs/theory.md section 10). It is built into the program from
# this file; run a copy with
#
#   vic design data/default_design.yaml --out out/my_design
#
# A problem where the gains matter the way they do on a robot: the
# controller's model of the leg has mass errors, it runs at 500 Hz with the
# torque held between updates and the disturbance observer as its only force
# information, the actuators saturate, the joint measurements are noisy, the
# foot starts off its path, and in stance the leg carries its share of the
# robot's body: as a force up at the foot with the hip held in one
# scenario and, in the other, on terrain whose height and stiffness change
# from one gait cycle to the next, with the hip on a vertical slider that
# carries the share (docs/theory.md section 4), so that the foot touches
# down early on raised ground, the body drops onto lower ground, and raised
# ground lifts the body. With an exact model, exact force and zero initial
# error the closed loop would track perfectly whatever the gains, and there
# would be nothing to design.
#
# The trade-off this problem is about: stiff in swing for accuracy, stiff
# enough in stance to hold the body within its sag, and compliant and
# damped at touch-down, where the ground stands 10 mm below to 20 mm above
# the desired stance path and the contact force beyond the weight carried
# is priced and its peak limited. A constant
# schedule must pick one normal stiffness for both; a switched one (the
# baseline `vic design` also searches) jumps between two sets at the desired
# gait's touch-down and lift-off and cannot be certified; the designed
# schedule must change smoothly enough to be certified (the conditions limit
# how fast K may rise: C4, docs/theory.md section 8).
#
# Units: m, s, kg, N, N m; H in kg, D in N s/m, K in N/m, alpha in 1/s.
name: paper leg at 500 Hz with mass errors, noise and terrain of changing height and stiffness

# The paper's Table 1 leg (as data/paper_leg.yaml) with actuator limits:
# 15 N m per joint, where the plant's torque saturates. Written inline so
# that the built-in copy of this file needs no other file.
leg:
  name: paper Table 1 leg, 15 N m actuators
  links:
    hip:   {length_m: 0.15,  mass_kg: 0.1}   # slender rods (docs/theory.md)
    thigh: {length_m: 0.35,  mass_kg: 0.3}
    calf:  {length_m: 0.382, mass_kg: 0.4}
  torque_limit_Nm: [15, 15, 15]

# The paper's gait (Table 1, docs/theory.md section 3, as data/paper_gait.yaml): a 0.25 s
# swing then a 0.75 s stance. The schedule repeats every gait cycle:
# w = 2 pi / period_s.
gait:
  period_s: 1.0
  swing_s: 0.25
  x_start_m: -0.1
  x_end_m: 0.1
  z_stance_m: -0.482
  height_m: 0.15
  y_m: -0.15
  stance: return

# The schedules searched: H, D, K as Fourier series of the gait frequency
# with 4 harmonics, diagonal coefficients; alpha constant: 9 (2 N + 1) + 1 =
# 82 decision variables. One harmonic cannot tell a 0.25 s swing from the
# stance (its shortest feature is half a period); 4 resolve about 1/8 of the
# cycle. Options and their cost (the gradient is an adjoint of the control
# loop: 2 Jet passes per scenario for any family, diagonal or full,
# so more harmonics cost little more per evaluation; docs/design.md):
#   harmonics: N     9 (2N + 1) + 1 variables diagonal (N = 1: 28, 2: 46,
#                    4: 82, 8: 154); 0 = constant gains
#   structure: full  symmetric coefficients, 18 (2N + 1) + 1 variables
#                    (N = 4: 163): coupling between axes
family:
  harmonics: 4
  structure: diagonal

# The search box: the mean (constant) diagonal entries of H, D, K and alpha
# on a log scale within these ranges; each harmonic coefficient within 0.9
# of its entry's mean.
bounds:
  H_kg: [0.05, 1.0]
  D_N_s_per_m: [1, 500]
  K_N_per_m: [10, 20000]
  alpha_per_s: [0.1, 100]
  max_relative_harmonic: 0.9

# Every condition (A1, C1-C4 and Assumption 3) must hold with this margin, in
# its own unit (kg for H and Assumption 3, N/m for K, ...): as
# `vic verify --eps 0.001`.
eps: 1.0e-3
design_samples: 64        # per period, for A1 and C1-C4 during the search
trajectory_step_s: 1.0e-3 # Assumption 3 samples along the gait (as vic verify)

# Limits every simulation must respect. The actuators saturate at 15 N m
# (the plant's own limit, modelled), so no separate torque limit. The peak
# contact force is set by the early touch-down on the stiff ground: the foot
# arrives at about 1 m/s and the 50000 N/m ground stops it with about 120 N
# whatever the gains (measured: 119 N for the start below). The limit
# keeps the gains from making that impact worse; the pressing in stance is
# priced by the objective's contact-force term instead.
limits:
  max_torque_Nm: .inf
  peak_contact_force_N: 150

# The objective (docs/theory.md section 10): the foot error in swing (all
# axes; where the ground stands above the desired path only the height
# above the ground counts) and in stance along the ground (x, y), plus the
# body's sag beyond body.max_sag_m, as a weighted RMS at the control ticks.
# The contact-force term prices pressing: 10 N of contact force beyond the
# weight the ground carries costs as much as 1 mm of error (w_c = (1 mm /
# 10 N)^2), so a touch-down that overshoots the weight by 30 N costs about
# 3 mm while it lasts.
objective:
  stance_weight: 1
  contact_force_weight_m2_per_N2: 1.0e-8

# The feasible start: a constant schedule inside Assumption 3's band
# (lambda(M_e) = 0.13-0.53 kg along this gait), moderately stiff and damped.
start: {H_kg: 0.2, D_N_s_per_m: 24, K_N_per_m: 800, alpha_per_s: 5}

# The body the legs carry (docs/theory.md section 10, "The body's load in
# stance"): the paper gives no body mass, so the body is a quadruped's
# whose four legs are this one, with Go1's body-to-leg mass ratio (5.561 kg
# over 1.885 kg, 2.95): 2.95 x 0.8 kg = 2.36 kg, over 4 x 0.75 = 3 legs in
# stance: a share of 0.787 kg, 7.72 N. It sets the stance force of the
# stance-force scenario and the slider's mass of the ground scenario; the
# leg should hold the share within a sag of 0.02 L = 14.64 mm.
body: {mass_kg: 2.36, legs_in_stance: 3, max_sag_m: 0.01464}

scenarios:
  # The paper's Figs. 8-11 scenario made real: the hip held, the body's
  # share up at the foot in stance.
  - name: body load
    weight: 1
    controller_model:
      mass_scale: [1.2, 0.8, 1.2]   # the controller's masses: hip +20 %, thigh -20 %, calf +20 %
    environment:
      kind: stance-force           # the body's share, set by the body section
    controller:
      rate_Hz: 500                  # zero-order hold between updates
      force_feedback: observer      # the observer of docs/theory.md section 6: no force sensor
      torque_limits: true           # saturate at the leg's 15 N m
      noise:                        # seeded Gaussian, drawn at every control update
        angle_rad: 1.0e-4           # encoder noise (about 0.07 mm at the foot)
        rate_rad_per_s: 1.0e-2      # differentiated-encoder noise
    integration:
      duration_s: 1.0               # one gait cycle
      dt_s: 1.0e-4                  # validation step (the search uses search.design_dt_s)
      initial_position_error_m: [0.002, 0, -0.002]
  # Four cycles of terrain that changes under the foot: each entry holds
  # from the middle of one swing to the middle of the next (entry 0 from
  # t = 0, where the foot stands at the stance height: so it is the one
  # below). Heights relative to the desired stance height z_stance = -0.482 m.
  - name: changing terrain
    weight: 1
    controller_model:
      mass_scale: [0.8, 1.2, 0.85]  # the other way round: the design must not fit one error
    environment:
      kind: ground
      ground:
        - {stiffness_N_per_m: 2000,  height_m: -0.492}   # soft, 10 mm below: the body drops onto it
        - {stiffness_N_per_m: 50000, height_m: -0.467}   # stiff, 15 mm above: early touch-down
        - {stiffness_N_per_m: 10000, height_m: -0.462}   # 20 mm above
        - {stiffness_N_per_m: 25000, height_m: -0.477}   # 5 mm above
      damping_N_s_per_m: 20
    controller:
      rate_Hz: 500
      force_feedback: observer
      torque_limits: true
      noise: {angle_rad: 1.0e-4, rate_rad_per_s: 1.0e-2}
      seed: 2                       # its own noise sequence
    integration:
      duration_s: 4.0               # one cycle on each ground
      dt_s: 1.0e-4
      initial_position_error_m: [0.002, 0, -0.002]

search:
  seed: 1
  gradient_method: ccsaq    # NLopt LD_CCSAQ (or slsqp, mma: docs/design.md compares them)
  gradient_evaluations: 25  # per gradient stage, exact gradients
  screening_evaluations: 5  # each start gets 5 first, then the best point reached 25
  best_point_restarts: 2    # then from the best point twice more, each with a fresh local model
  random_starts: 2          # seeded starts besides the default and the baselines
  local_evaluations: 0      # NLopt LN_COBYLA polish afterwards (0 = none)
  design_dt_s: 1.0e-3       # the search's step (validation uses each scenario's dt_s)

acceptance:
  certifier_intervals: 64   # the certifier's own grid (then adaptive splitting)
  max_tightening_rounds: 3

constant_baseline: true     # also design the best constant schedule, for comparison
switched_baseline: true     # and the best switched one (not certifiable)
export_rate_Hz: 500         # gain table rows: one per control tick
