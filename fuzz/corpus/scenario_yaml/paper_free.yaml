# The paper's first simulation (Figs. 4-7): no contact force, the Table 1
# leg, gait and schedule, an exact controller model, continuous control with
# the disturbance observer, 1 s. The same as vic::sim::PaperScenario(false);
# a test checks that they agree.
#
#   vic simulate data/paper_free.yaml --out out/paper_free
name: "paper: free (Figs. 4-7)"
leg: paper_leg.yaml        # paths are relative to this file
gait: paper_gait.yaml
schedule:                  # Table 1 (docs/theory.md section 7): H, D, K = a + b sin(pi t / 2)
  period_s: 4              # w = pi/2 rad/s
  alpha: 2                 # 1/s
  H: {constant: [0.00025, 0.00025, 0.00025], sin: [[0.0001, 0.0001, 0.0001]]}  # kg
  D: {constant: [0.05, 0.05, 0.05], sin: [[0.01, 0.01, 0.01]]}                 # N s/m
  K: {constant: [4, 4, 4], sin: [[0.01, 0.01, 0.01]]}                          # N/m
environment:
  kind: free
controller:
  rate_Hz: 0               # continuous
  force_feedback: observer
  observer_gain_X_s_per_kg: 0.01   # X = 0.01 I (docs/theory.md section 6)
integration:
  duration_s: 1.0
  dt_s: 1.0e-4
  record_interval_s: 0     # every step
