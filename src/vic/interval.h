#pragma once
// Interval arithmetic for the certificates of Assumption 3 and Theorem 1
// (docs/theory.md section 9, "Trajectory-dependent checks for all t"):
//
//  - Interval: a closed interval [lo, hi] of reals; every operation rounds
//    its ends outward by one ulp beyond the round-to-nearest result (each
//    IEEE operation is within half an ulp; the C library's sin and cos
//    within one, so those get two), so the true result of the operation on
//    any reals of the operands is inside;
//  - TangentInterval: an interval value with an interval tangent (forward
//    differentiation in one direction), so that one pass through the leg's
//    templated kinematics (leg_dynamics_impl.h) encloses both M(theta) and
//    Mdot = dM/dtheta [thetad] for every theta, thetad of a box.
//
// Example:
//
//   vic::Interval x(0.1, 0.2);
//   const vic::Interval y = sin(x) * x + 1.0;   // encloses sin(t) t + 1 on [0.1, 0.2]
//
// Common mistakes:
//  - An interval result is an enclosure, not the range: x - x is not 0
//    (the dependency effect); the wider the box, the looser the enclosure.
//  - Division by an interval that contains 0 gives the whole line.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace vic {

struct Interval {
  double lo = 0.0, hi = 0.0;
  Interval() = default;
  Interval(double x) : lo(x), hi(x) {}  // NOLINT: doubles enter formulas as points
  Interval(double a, double b) : lo(a), hi(b) {}
  double mid() const { return 0.5 * (lo + hi); }
  double rad() const { return 0.5 * (hi - lo); }
  double mag() const { return std::max(std::abs(lo), std::abs(hi)); }
  bool Contains(double x) const { return lo <= x && x <= hi; }
  Interval& operator+=(const Interval& o);
  Interval& operator-=(const Interval& o);
  Interval& operator*=(const Interval& o);
};

namespace interval_detail {
constexpr double kInf = std::numeric_limits<double>::infinity();
// One ulp of |x| is at most 2^-52 |x| for a normal x; moving x by
// 2.3e-16 |x| + 1e-300 (above that, and above the spacing of subnormals)
// passes at least one representable neighbour, and the rounding of that
// subtraction cannot come back past x's half-ulp neighbourhood. Branch-free,
// unlike std::nextafter. Infinite and NaN ends stay so.
inline double Down(double x, int ulps = 1) {
  for (int i = 0; i < ulps; ++i) x -= std::abs(x) * 2.3e-16 + 1e-300;
  return x;
}
inline double Up(double x, int ulps = 1) {
  for (int i = 0; i < ulps; ++i) x += std::abs(x) * 2.3e-16 + 1e-300;
  return x;
}
}  // namespace interval_detail

inline Interval Hull(const Interval& a, const Interval& b) {
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}
inline bool IsZero(const Interval& a) { return a.lo == 0.0 && a.hi == 0.0; }
inline Interval operator+(const Interval& a, const Interval& b) {
  if (IsZero(b)) return a;  // exact
  if (IsZero(a)) return b;
  return {interval_detail::Down(a.lo + b.lo), interval_detail::Up(a.hi + b.hi)};
}
inline Interval operator-(const Interval& a, const Interval& b) {
  if (IsZero(b)) return a;
  return {interval_detail::Down(a.lo - b.hi), interval_detail::Up(a.hi - b.lo)};
}
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval operator*(const Interval& a, const Interval& b) {
  // A point 0 times any interval is exactly 0 (the kinematics' structural
  // zeros, which would otherwise grow by the outward rounding).
  if (IsZero(a) || IsZero(b)) return Interval(0.0);
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {interval_detail::Down(*std::min_element(p, p + 4)),
          interval_detail::Up(*std::max_element(p, p + 4))};
}
inline Interval operator/(const Interval& a, const Interval& b) {
  if (b.lo <= 0.0 && b.hi >= 0.0) return {-interval_detail::kInf, interval_detail::kInf};
  const double q[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  return {interval_detail::Down(*std::min_element(q, q + 4)),
          interval_detail::Up(*std::max_element(q, q + 4))};
}
inline Interval& Interval::operator+=(const Interval& o) { return *this = *this + o; }
inline Interval& Interval::operator-=(const Interval& o) { return *this = *this - o; }
inline Interval& Interval::operator*=(const Interval& o) { return *this = *this * o; }

/// sin over an interval: the ends, and +-1 where a peak of sin lies inside.
inline Interval sin(const Interval& x) {
  using interval_detail::Down;
  using interval_detail::Up;
  if (!(x.hi - x.lo < 2.0 * M_PI)) return {-1.0, 1.0};
  const double a = std::sin(x.lo), b = std::sin(x.hi);
  double lo = std::min(a, b), hi = std::max(a, b);
  // Peaks at pi/2 + 2 pi k (max) and -pi/2 + 2 pi k (min) inside [lo, hi]
  // (the test's own arithmetic is rounded: widened by 1e-12 rad, which can
  // only widen the result).
  const double k_max = std::ceil((x.lo - 1e-12 - M_PI / 2) / (2.0 * M_PI));
  if (M_PI / 2 + 2.0 * M_PI * k_max <= x.hi + 1e-12) hi = 1.0;
  const double k_min = std::ceil((x.lo - 1e-12 + M_PI / 2) / (2.0 * M_PI));
  if (-M_PI / 2 + 2.0 * M_PI * k_min <= x.hi + 1e-12) lo = -1.0;
  return {std::max(-1.0, Down(lo, 2)), std::min(1.0, Up(hi, 2))};
}
/// cos x = sin(x + pi/2), pi/2 enclosed (M_PI / 2 is within an ulp of it).
inline Interval cos(const Interval& x) {
  return sin(x + Interval(interval_detail::Down(M_PI / 2), interval_detail::Up(M_PI / 2)));
}

/// An interval value and its tangent along one direction.
struct TangentInterval {
  Interval v, d;
  TangentInterval() = default;
  TangentInterval(double x) : v(x), d(0.0) {}  // NOLINT: constants
  TangentInterval(const Interval& value, const Interval& tangent) : v(value), d(tangent) {}
  TangentInterval& operator+=(const TangentInterval& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  TangentInterval& operator-=(const TangentInterval& o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
  TangentInterval& operator*=(const TangentInterval& o);
};
inline TangentInterval operator+(const TangentInterval& a, const TangentInterval& b) {
  return {a.v + b.v, a.d + b.d};
}
inline TangentInterval operator-(const TangentInterval& a, const TangentInterval& b) {
  return {a.v - b.v, a.d - b.d};
}
inline TangentInterval operator-(const TangentInterval& a) { return {-a.v, -a.d}; }
inline TangentInterval operator*(const TangentInterval& a, const TangentInterval& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d};
}
inline TangentInterval operator/(const TangentInterval& a, const TangentInterval& b) {
  const Interval q = a.v / b.v;
  return {q, (a.d - q * b.d) / b.v};
}
inline TangentInterval& TangentInterval::operator*=(const TangentInterval& o) {
  return *this = *this * o;
}
inline TangentInterval sin(const TangentInterval& x) { return {sin(x.v), cos(x.v) * x.d}; }
inline TangentInterval cos(const TangentInterval& x) { return {cos(x.v), -sin(x.v) * x.d}; }

namespace detail {

// An interval scalar for Eigen: signed, not complex, with the cost of a
// read, an addition and a multiplication in those of a double.
template <typename T, int kReadCost, int kAddCost, int kMulCost>
struct IntervalNumTraits : Eigen::GenericNumTraits<double> {
  typedef T Real;
  typedef T NonInteger;
  typedef T Nested;
  typedef T Literal;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = kReadCost,
    AddCost = kAddCost,
    MulCost = kMulCost
  };
};

}  // namespace detail
}  // namespace vic

namespace Eigen {

template <>
struct NumTraits<vic::Interval> : vic::detail::IntervalNumTraits<vic::Interval, 2, 6, 12> {};
template <>
struct NumTraits<vic::TangentInterval>
    : vic::detail::IntervalNumTraits<vic::TangentInterval, 4, 12, 40> {};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<vic::TangentInterval, double, BinaryOp> {
  typedef vic::TangentInterval ReturnType;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, vic::TangentInterval, BinaryOp> {
  typedef vic::TangentInterval ReturnType;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<vic::Interval, double, BinaryOp> {
  typedef vic::Interval ReturnType;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, vic::Interval, BinaryOp> {
  typedef vic::Interval ReturnType;
};

}  // namespace Eigen
