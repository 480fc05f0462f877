#pragma once
// Schedules the benchmarks share (verify_bench.cpp, exact_bench.cpp).

#include <cmath>
#include <random>

#include "random_schedule.h"  // tests/
#include "vic/schedule.h"
#include "vic/types.h"

namespace vic::bench {

/// A designed-looking schedule: symmetric coefficients (full, or diagonal
/// only), N harmonics decaying as 1/k, the same draws (seed 1) every call.
inline ImpedanceSchedule FullSchedule(int N, bool diagonal = false) {
  std::mt19937 rng(1);
  const Matrix3d I = Matrix3d::Identity();
  ImpedanceSchedule s = ConstantSchedule(0.3 * I, 40.0 * I, 400.0 * I, 2.0, 2.0 * M_PI);
  testing::AddRandomHarmonics(&rng, N, Vector3d(0.02, 2.0, 20.0), diagonal ? 0.0 : 0.2, 1, &s);
  return s;
}

}  // namespace vic::bench
