# The paper's second simulation (Figs. 8-11): a constant 0.3 N along +z on
# the foot in stance, 0 in swing; the Table 1 leg, gait and schedule, an
# exact controller model, continuous control with the disturbance observer,
# 1 s. The same as vic::sim::PaperScenario(true);
# a test checks that they agree.
#
#   vic simulate data/paper_stance_force.yaml --out out/paper_stance_force
name: "paper: 0.3 N in stance (Figs. 8-11)"
leg: paper_leg.yaml        # paths are relative to this file
gait: paper_gait.yaml
schedule:                  # Table 1 (docs/theory.md section 7): H, D, K = a + b sin(pi t / 2)
  period_s: 4              # w = pi/2 rad/s
  alpha: 2                 # 1/s
  H: {constant: [0.00025, 0.00025, 0.00025], sin: [[0.0001, 0.0001, 0.0001]]}  # kg
  D: {constant: [0.05, 0.05, 0.05], sin: [[0.01, 0.01, 0.01]]}                 # N s/m
  K: {constant: [4, 4, 4], sin: [[0.01, 0.01, 0.01]]}                          # N/m
environment:
  kind: stance-force
  stance_force_N: [0, 0, 0.3]   # N, hip frame H, during stance only
controller:
  rate_Hz: 0               # continuous
  force_feedback: observer
  observer_gain_X_s_per_kg: 0.01   # X = 0.01 I (docs/theory.md section 6)
integration:
  duration_s: 1.0
  dt_s: 1.0e-4
  record_interval_s: 0     # every step
