#include "vic/margin_enclosure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "vic/check.h"

namespace vic {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Piece {
  double a, b, fa, fb, bound;
  bool operator>(const Piece& o) const { return bound > o.bound; }
};

}  // namespace

double PieceLowerBound(double a, double b, double fa, double fb, double L, double L2,
                       double roundoff) {
  const double h = b - a;
  // Weyl: m lies above both lines fa - L (t - a) and fb - L (b - t).
  double best = 0.5 * (fa + fb) - 0.5 * L * h;
  if (std::isfinite(L2) && h > 0.0) {
    // Each v^T S(t) v with |second derivative| <= L2 lies above its chord
    // minus L2 (t - a)(b - t)/2, and its chord above m's (it is >= m at the
    // ends); the lowest point of that convex parabola, s = t - a in [0, h]:
    double s = 0.5 * h;
    if (L2 > 0.0) s = std::clamp(0.5 * h - (fb - fa) / (L2 * h), 0.0, h);
    const double chord = fa + (fb - fa) * (s / h) - 0.5 * L2 * s * (h - s);
    best = std::max(best, chord);
  }
  return std::min(best, std::min(fa, fb)) - roundoff;
}

MarginEnclosure EncloseMinimum(
    double t0, double t1, int grid, const std::function<double(double)>& margin,
    const std::function<double(double, double, double, double)>& piece_bound, double roundoff,
    const EnclosureOptions& o) {
  VIC_DEMAND(grid >= 1 && t1 >= t0,
             "enclosure over [" << t0 << ", " << t1 << "] with " << grid << " pieces");
  MarginEnclosure e;
  double best = kInf;
  auto eval = [&](double t) {
    const double m = margin(t);
    ++e.evaluations;
    if (m < best) {
      best = m;
      e.time_s = t;
    }
    return m;
  };
  std::vector<double> f(grid + 1);
  const double h0 = (t1 - t0) / grid;
  for (int i = 0; i <= grid; ++i) f[i] = eval(i == grid ? t1 : t0 + i * h0);
  const int budget = e.evaluations + o.max_evaluations;

  std::priority_queue<Piece, std::vector<Piece>, std::greater<Piece>> open;
  for (int i = 0; i < grid; ++i) {
    const double a = t0 + i * h0, b = i + 1 == grid ? t1 : t0 + (i + 1) * h0;
    open.push({a, b, f[i], f[i + 1], piece_bound(a, b, f[i], f[i + 1])});
  }
  // Relative to the ends' size; an unbounded piece (a bound of -infinity:
  // the caller could not bound it) sets no scale, it must be split.
  auto tolerance = [&](double upper, double lower) {
    const double scale = std::max(std::isfinite(upper) ? std::abs(upper) : 0.0,
                                  std::isfinite(lower) ? std::abs(lower) : 0.0);
    return std::max(o.relative_tolerance * scale, 4.0 * roundoff);
  };
  double lower = kInf;
  while (!open.empty()) {
    const Piece p = open.top();
    const double upper = best + roundoff;
    e.tolerance = tolerance(upper, p.bound);
    if (p.bound >= upper - e.tolerance) {  // every open piece is as high: done
      lower = p.bound;
      e.converged = true;
      break;
    }
    const double tm = 0.5 * (p.a + p.b);
    if (e.evaluations >= budget || !(tm > p.a && tm < p.b)) {
      lower = p.bound;  // the lowest open bound: the work limit (or t's resolution) is reached
      break;
    }
    open.pop();
    const double fm = eval(tm);
    open.push({p.a, tm, p.fa, fm, piece_bound(p.a, tm, p.fa, fm)});
    open.push({tm, p.b, fm, p.fb, piece_bound(tm, p.b, fm, p.fb)});
  }
  e.upper = best + roundoff;
  e.lower = std::min(lower, e.upper);
  return e;
}

}  // namespace vic
