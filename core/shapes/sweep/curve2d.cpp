#include "core/shapes/sweep/curve2d.h"

#include <algorithm>
#include <cmath>

#include "core/shapes/polynomial.h"

namespace pss::sweep {

using shapes_detail::real_roots;

CurveSegment make_segment(const Vec2& c0, const Vec2& c1, const Vec2& c2, const Vec2& c3) {
  CurveSegment g;
  g.c[0] = c0, g.c[1] = c1, g.c[2] = c2, g.c[3] = c3;
  g.lo = g.hi = c0;
  auto include = [&](double s) {
    const Vec2 p = g.at(s);
    g.lo = g.lo.cwiseMin(p);
    g.hi = g.hi.cwiseMax(p);
  };
  include(1);
  for (int a = 0; a < 2; ++a) {  // where du/ds or dv/ds vanishes
    const double d[3] = {c1[a], 2 * c2[a], 3 * c3[a]};
    double r[2];
    const int n = real_roots(d, 2, 0, 1, r);
    for (int i = 0; i < n; ++i) include(r[i]);
  }
  return g;
}

CurveSegment line_segment(const Vec2& a, const Vec2& b) {
  return make_segment(a, b - a, Vec2::Zero(), Vec2::Zero());
}

CurveSegment bezier_segment(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3) {
  return make_segment(p0, 3 * (p1 - p0), 3 * (p0 - 2 * p1 + p2), -p0 + 3 * p1 - 3 * p2 + p3);
}

CurveSegment quadratic_bezier_segment(const Vec2& p0, const Vec2& p1, const Vec2& p2) {
  return make_segment(p0, 2 * (p1 - p0), p0 - 2 * p1 + p2, Vec2::Zero());
}

int segment_roots(const double (&e)[4], double* s) {
  // (-tiny, 1 - tiny): the start of a piece belongs to it, its end to the next piece.
  constexpr double kEdge = 1e-12;
  return real_roots(e, 3, -kEdge, 1 - kEdge, s);
}

ClosedCurves::ClosedCurves(std::vector<CurveSegment> segments) : segments_(std::move(segments)) {
  if (segments_.empty()) return;
  lo_ = segments_[0].lo, hi_ = segments_[0].hi;
  for (const CurveSegment& g : segments_) lo_ = lo_.cwiseMin(g.lo), hi_ = hi_.cwiseMax(g.hi);
}

// Even-odd: count the curves' crossings of the half-line from (u, v) towards +u.
bool ClosedCurves::inside(double u, double v) const {
  if (!(u > lo_[0] && u < hi_[0] && v > lo_[1] && v < hi_[1])) return false;
  bool in = false;
  for (const CurveSegment& g : segments_) {
    if (v < g.lo[1] || v > g.hi[1] || u > g.hi[0]) continue;
    const double e[4] = {g.c[0][1] - v, g.c[1][1], g.c[2][1], g.c[3][1]};
    double s[3];
    const int n = segment_roots(e, s);
    for (int i = 0; i < n; ++i)
      if (g.at(s[i])[0] > u) in = !in;
  }
  return in;
}

}  // namespace pss::sweep
