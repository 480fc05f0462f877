#pragma once
// The automatic-differentiation scalar of the designer's refinement.

namespace vic::design {

/// Decision variables differentiated per simulation pass (the size of the
/// ceres::Jet). 4 measured fastest per variable with the project's portable
/// compiler flags (no -march): on this project's closed loop a Jet<double, 8>
/// run cost about 4x a Jet<double, 4> run, a Jet<double, 28> run about 13x.
inline constexpr int kJacobianLanes = 4;

}  // namespace vic::design
