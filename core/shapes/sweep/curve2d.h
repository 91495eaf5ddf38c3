// Planar spline curves, the cross-sections of prism and text and the profiles of lathe: each
// piece a polynomial of degree <= 3 in its parameter s in [0, 1]. Internal to core/shapes.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace pss::sweep {

using Vec2 = Eigen::Vector2d;

// POV-Ray's spline kinds, shared by prism, lathe and sphere_sweep's readers.
enum class SplineType { Linear, Quadratic, Cubic, Bezier };

// One piece: (u, v)(s) = c[0] + c[1] s + c[2] s^2 + c[3] s^3, and its box over s in [0, 1].
struct CurveSegment {
  Vec2 c[4];
  Vec2 lo, hi;

  Vec2 at(double s) const { return c[0] + s * (c[1] + s * (c[2] + s * c[3])); }
  Vec2 tangent(double s) const { return c[1] + s * (2 * c[2] + s * 3 * c[3]); }
};

// A segment from its coefficients (ascending powers), with its exact box (the curve's
// extremes are at the ends or where a coordinate's derivative vanishes).
CurveSegment make_segment(const Vec2& c0, const Vec2& c1, const Vec2& c2, const Vec2& c3);

// The four standard pieces between control points.
CurveSegment line_segment(const Vec2& a, const Vec2& b);
CurveSegment bezier_segment(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3);
CurveSegment quadratic_bezier_segment(const Vec2& p0, const Vec2& p1, const Vec2& p2);

// Parameters s of one piece where sum e[i] s^i = 0, s in [0, 1) (half-open, so that a curve
// passing through the joint of two pieces is counted once); returns their count (<= 3).
int segment_roots(const double (&e)[4], double* s);

// A set of closed curves; a point is inside by the even-odd rule (inside an odd number of
// them), as POV-Ray's prism decides.
class ClosedCurves {
 public:
  ClosedCurves() = default;
  explicit ClosedCurves(std::vector<CurveSegment> segments);

  // Strict: a point on a curve may go either way.
  bool inside(double u, double v) const;
  const std::vector<CurveSegment>& segments() const { return segments_; }
  bool empty() const { return segments_.empty(); }
  Vec2 lo() const { return lo_; }
  Vec2 hi() const { return hi_; }

 private:
  std::vector<CurveSegment> segments_;
  Vec2 lo_ = Vec2::Zero(), hi_ = Vec2::Zero();
};

}  // namespace pss::sweep
