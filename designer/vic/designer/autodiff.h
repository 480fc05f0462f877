#pragma once
// The automatic-differentiation scalar of the designer's refinement.

namespace vic::design {

/// Decision variables differentiated per simulation pass (the size of the
/// ceres::Jet). Measured on the default problem's 2 s ground scenario at the
/// design step (bench/designer_bench.cpp, BM_GroundScenarioOnJet, the
/// project's portable flags, no -march): double 1.57 ms; Jet<double, 1>
/// 4.07 ms; Jet<4> 14.0 ms (3.5 ms per lane); Jet<8> 59.9 ms (7.5 per lane);
/// Jet<28> 163 ms (5.8 per lane). 4 is the cheapest per lane.
inline constexpr int kJacobianLanes = 4;

}  // namespace vic::design
