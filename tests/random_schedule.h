#pragma once
// Random schedules for property tests and benchmarks (tests/ and bench/):
// symmetric coefficients drawn in a fixed order from a caller's seeded
// generator, so that a seed always gives the same schedule.

#include <cmath>
#include <random>

#include "vic/schedule.h"
#include "vic/types.h"

namespace vic::testing {

/// A symmetric matrix drawn row by row (i <= j): diagonal entries uniform in
/// [-scale, scale], off-diagonal ones in [-off_diagonal scale,
/// off_diagonal scale]; with off_diagonal = 0 they are 0 and not drawn.
inline Matrix3d RandomCoefficient(std::mt19937* rng, double scale, double off_diagonal) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix3d A = Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      if (i != j && off_diagonal == 0.0) continue;
      A(i, j) = A(j, i) = scale * u(*rng) * (i == j ? 1.0 : off_diagonal);
    }
  }
  return A;
}

/// Appends harmonics 1..N to H, D and K of `s`: harmonic k's cos and sin
/// coefficients of H, then D, then K are RandomCoefficient(scale_HDK(m) /
/// k^decay_power, off_diagonal), drawn in that order.
inline void AddRandomHarmonics(std::mt19937* rng, int N, const Vector3d& scale_HDK,
                               double off_diagonal, int decay_power, ImpedanceSchedule* s) {
  FourierMatrixSeries<double>* series[3] = {&s->H, &s->D, &s->K};
  for (int k = 1; k <= N; ++k) {
    const double decay = std::pow(static_cast<double>(k), decay_power);
    for (int m = 0; m < 3; ++m) {
      series[m]->cos_coeff.push_back(RandomCoefficient(rng, scale_HDK(m) / decay, off_diagonal));
      series[m]->sin_coeff.push_back(RandomCoefficient(rng, scale_HDK(m) / decay, off_diagonal));
    }
  }
}

}  // namespace vic::testing
