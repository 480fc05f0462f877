# The paper's leg (Fan, Pei, Tang, Table 1), as vic::PaperLeg() in
# src/vic/leg_model.cc builds it; a test checks that the two agree.
#
# SPEC gives the paper leg's gait and lambda(M_e) range (0.13-0.64 kg) but
# the link lengths and masses here are a reconstruction: l1 = 0.15 m from
# the paper's y = -0.15 m at theta1 = 0 (SPEC 1), and l2, l3 and the masses
# chosen so that lambda(M_e) spans 0.130-0.628 kg over the Table 1 gait.
# The paper gives masses only, so every link is a uniform slender rod
# (SPEC 2): com_m and inertia_kgm2 are left to their defaults, the centre at
# mid-length and m l^2/12 about the two axes across the rod.
name: paper Table 1 leg
links:
  hip:   {length_m: 0.15, mass_kg: 1.0}   # along -y of its frame
  thigh: {length_m: 0.32, mass_kg: 0.4}   # along -z
  calf:  {length_m: 0.32, mass_kg: 0.4}   # along -z
# No torque_limit_Nm: the paper's joints are unlimited.
