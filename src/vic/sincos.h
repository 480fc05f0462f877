#pragma once
// The sines and cosines of three angles in one call. The leg's dynamics need
// all six at every stage of every integration step, and on a processor with
// AVX2 SLEEF's 4-lane sincos (Debian's libsleef-dev, at most 1.0 ULP of
// error) computes them in about a third of the time of three calls of the C
// library's sincos (10.2 ns against 29.9 ns, Google Benchmark, one run on the
// AVX-512 machine this project is developed on). Without SLEEF, or in a
// build without AVX2, std::sin and std::cos.

#include <cmath>

#if defined(VIC_HAVE_SLEEF) && defined(__AVX2__)
#include <immintrin.h>
#include <sleef.h>
#define VIC_SINCOS_VECTOR 1
#endif

namespace vic {

/// s[i] = sin(a[i]) and c[i] = cos(a[i]) for i = 0, 1, 2 (a in rad).
inline void SinCos3(const double a[3], double s[3], double c[3]) {
#ifdef VIC_SINCOS_VECTOR
  const Sleef___m256d_2 r = Sleef_sincosd4_u10avx2(_mm256_set_pd(0.0, a[2], a[1], a[0]));
  alignas(32) double sv[4], cv[4];
  _mm256_store_pd(sv, r.x);
  _mm256_store_pd(cv, r.y);
  for (int i = 0; i < 3; ++i) {
    s[i] = sv[i];
    c[i] = cv[i];
  }
#else
  for (int i = 0; i < 3; ++i) {
    s[i] = std::sin(a[i]);
    c[i] = std::cos(a[i]);
  }
#endif
}

}  // namespace vic
