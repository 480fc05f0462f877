# The gain schedule of the paper's Table 1 (docs/theory.md section 7), in the schedule format
# that `vic verify` reads and the designer writes (io/vic/io/schedule_io.h):
#
#   A(t) = A0 + sum_k ( Ac_k cos(k w t) + As_k sin(k w t) ),  A = H, D, K,
#
# here with one harmonic, w = pi/2 rad/s (period 4 s):
#   H = diag(0.00025 + 0.0001 sin(pi t/2)) kg
#   D = diag(0.05 + 0.01 sin(pi t/2))      N s/m
#   K = diag(4 + 0.01 sin(pi t/2))         N/m
# A coefficient is a list of 3 numbers (the diagonal) or a 3x3 list of rows
# (a full symmetric matrix); `cos` and `sin` list harmonics k = 1, 2, ...
# Check it with:  vic verify data/paper_schedule.yaml
period_s: 4          # s; or omega_rad_per_s: 1.5707963267948966 (give one of the two)
alpha: 2             # 1/s, the constant of the Lyapunov function (docs/theory.md section 8)
H:                   # target inertia, kg
  constant: [0.00025, 0.00025, 0.00025]
  sin:
    - [0.0001, 0.0001, 0.0001]   # k = 1
D:                   # target damping, N s/m
  constant: [0.05, 0.05, 0.05]
  sin:
    - [0.01, 0.01, 0.01]
K:                   # target stiffness, N/m
  constant: [4, 4, 4]
  sin:
    - [0.01, 0.01, 0.01]
