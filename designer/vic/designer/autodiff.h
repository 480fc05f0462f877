#pragma once
// The automatic-differentiation scalar of the designer's refinement.

namespace vic::design {

/// Decision variables differentiated per simulation pass (the size of the
/// ceres::Jet). Measured on the default problem's ground scenario at the
/// design step (bench/designer_bench.cpp, BM_GroundScenarioOnJet, one run):
/// with the default -march=native build (VIC_NATIVE_ARCH) on an AVX-512
/// machine, double 3.97 ms, Jet<4> 8.20 ms (2.05 ms per lane), Jet<8> 9.39
/// ms (1.17 per lane), Jet<28> 70.7 ms (2.5 per lane); without it, Jet<4>
/// 22.2 ms (5.6 per lane), Jet<8> 36.3 ms (4.5 per lane). 8 is the
/// cheapest per lane in both, and it is a vector register of AVX-512.
inline constexpr int kJacobianLanes = 8;

}  // namespace vic::design
