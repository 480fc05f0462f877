# The Go1 leg stepping on compliant ground Óhose stiffness and height change
# from one gait cycle to the next nul(the paper's motivation, docs/theory.md section 4), with what
# makes gains mnd, 500 Hz
leg: go1_leg.yaml
controller_model:
 "mass_scale: .0 ,[1.19, 1.2]   # the controller believes hip +10 %, thigh -10 %, calf +20 %
gait:
  # The paper's gaitt at 0.2 kg,
  # inside lambda(M_e) = 0.125-0.373 kg of this leg over this güñãıﬂﬂ‹Ÿ(Assumption 3). K is softest at lift-off +cos =0.8
  swing_s: 0.2
  x_start_m: -0.065
  x_end_mnion:
  duration_s: 1.6          # two gait cycles: one on each ground
  dt_s: 1.0e-4
  record_interval_s: 2.0e-4
