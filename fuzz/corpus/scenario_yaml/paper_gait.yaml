# The paper's desired foot trajectory [36], Table 1 (docs/theory.md section 3). Hip frame H:
# x forward, y left, z up; m and s.
period_s: 1.0      # T, the gait cycle
swing_s: 0.25      # Ts, swing at the start of each cycle
x_start_m: -0.1    # x_s, lift-off
x_end_m: 0.1       # x_f, touch-down
z_stance_m: -0.482 # z_s, foot height in stance
height_m: 0.15     # h, swing height above z_s
y_m: -0.15         # fixed lateral position (= -l1 at theta1 = 0)
stance: return     # return: x goes back x_f -> x_s in stance; hold: x stays at x_f
