#include "core/shapes/sweep/spline_points.h"

#include <cmath>

#include "core/shapes/shape_util.h"

namespace pss::sweep {

using shapes_detail::fail;
using shapes_detail::num;

SplineType spline_type(const ShapeArgs& args) {
  // POV-Ray reads the type words in any order and keeps the last; flags keep no order, so a
  // body with two of them is taken as the later kind in this list (rare, and POV-Ray warns).
  SplineType t = SplineType::Linear;
  if (args.flag("quadratic_spline")) t = SplineType::Quadratic;
  if (args.flag("cubic_spline")) t = SplineType::Cubic;
  if (args.flag("bezier_spline")) t = SplineType::Bezier;
  return t;
}

const char* spline_name(SplineType t) {
  switch (t) {
    case SplineType::Linear: return "linear";
    case SplineType::Quadratic: return "quadratic";
    case SplineType::Cubic: return "cubic";
    case SplineType::Bezier: return "Bezier";
  }
  return "";
}

int read_count(const ShapeArgs& args, int index, const char* shape, int limit) {
  const std::vector<double> v = args.components(index);
  if (v.size() != 1) fail(shape, "the number of points must be a number, found a vector");
  if (!(v[0] >= 0) || v[0] > limit)
    fail(shape, "the number of points must be in [0, " + std::to_string(limit) + "], got " + num(v[0]));
  return static_cast<int>(v[0]);
}

std::vector<Vec2> read_points(const ShapeArgs& args, int first, int n, const char* shape) {
  const int given = args.count() - first;
  if (given != n)
    fail(shape, std::to_string(n) + " points declared, " + std::to_string(given) + " given");
  std::vector<Vec2> points;
  points.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const std::vector<double> v = args.components(first + i);
    if (v.size() > 2)
      fail(shape, "point " + std::to_string(i + 1) + " must be a 2-d vector <u, v>, found " +
                      std::to_string(v.size()) + " components");
    points.emplace_back(v[0], v.size() == 2 ? v[1] : v[0]);
  }
  return points;
}

namespace {

constexpr double kSamePoint = 1e-10;  // POV-Ray's EPSILON for "the sub-shape is closed"

bool same(const Vec2& a, const Vec2& b) {
  return std::abs(a[0] - b[0]) < kSamePoint && std::abs(a[1] - b[1]) < kSamePoint;
}

// POV-Ray's check before it builds the pieces: does every sub-shape come back to its first
// point? Linear and quadratic / cubic sub-shapes start at point 0 / 1 and are skipped past
// (by 1, 2 or 3 points: the cubic's extra control points) where they close; a Bezier prism is
// closed when each piece starts where the previous one ended. Returns the open sub-shape's
// first point in `start` (for closing a linear prism).
bool prism_closed(SplineType type, const std::vector<Vec2>& p, Vec2& start) {
  const int n = static_cast<int>(p.size());
  if (type == SplineType::Bezier) {
    for (int i = 0; i < n; i += 4)
      if (!same(p[static_cast<size_t>(i)], p[static_cast<size_t>((i - 1 + n) % n)])) return false;
    return true;
  }
  const int skip = type == SplineType::Linear ? 1 : type == SplineType::Quadratic ? 2 : 3;
  int i = type == SplineType::Linear ? 1 : 2;
  start = p[static_cast<size_t>(i - 1)];
  bool closed = false;
  for (; i < n; ++i) {
    closed = false;
    if (same(start, p[static_cast<size_t>(i)])) {
      i += skip;
      if (i < n) start = p[static_cast<size_t>(i)];
      closed = true;
    }
  }
  return closed;
}

// The piece of points i .. i+3 (as many as the type uses) of a prism or a lathe.
CurveSegment piece(SplineType type, const std::vector<Vec2>& p, size_t i) {
  switch (type) {
    case SplineType::Linear: return line_segment(p[i], p[i + 1]);
    case SplineType::Quadratic:  // from p[i+1] to p[i+2], its slope at the start from p[i]
      return make_segment(p[i + 1], 0.5 * (p[i + 2] - p[i]), 0.5 * p[i] - p[i + 1] + 0.5 * p[i + 2], Vec2::Zero());
    case SplineType::Cubic:  // Catmull-Rom from p[i+1] to p[i+2]
      return make_segment(p[i + 1], 0.5 * (p[i + 2] - p[i]), p[i] - 2.5 * p[i + 1] + 2 * p[i + 2] - 0.5 * p[i + 3],
                          -0.5 * p[i] + 1.5 * p[i + 1] - 1.5 * p[i + 2] + 0.5 * p[i + 3]);
    case SplineType::Bezier: return bezier_segment(p[i], p[i + 1], p[i + 2], p[i + 3]);
  }
  return {};
}

}  // namespace

std::vector<CurveSegment> prism_segments(SplineType type, std::vector<Vec2> p, const ShapeArgs& args) {
  const int n = static_cast<int>(p.size());
  const char* const rule = type == SplineType::Linear      ? n < 3 ? "at least three points" : nullptr
                           : type == SplineType::Quadratic ? n < 5 ? "at least five points" : nullptr
                           : type == SplineType::Cubic     ? n < 6 ? "at least six points" : nullptr
                                                           : n == 0 || n % 4 ? "four points per segment" : nullptr;
  if (rule) fail("prism", std::string("with ") + spline_name(type) + " splines needs " + rule + ", got " + std::to_string(n));
  Vec2 start;
  if (!prism_closed(type, p, start)) {
    if (type != SplineType::Linear) {
      args.warn("not closed, ignored (as POV-Ray does)");
      return {};
    }
    p.push_back(start);
    args.warn("linear prism not closed, closed it");
  }
  // The pieces, skipping from a sub-shape's closing point to the next sub-shape.
  const size_t m = p.size();
  const size_t used = type == SplineType::Linear ? 1 : type == SplineType::Quadratic ? 2 : 3;
  std::vector<CurveSegment> out;
  Vec2 first = type == SplineType::Linear ? p[0] : p[1];
  for (size_t i = 0; i + 1 < m; ++i) {
    if (i + used >= m) fail("prism", "too few points: a sub-shape's control points are missing");
    out.push_back(piece(type, p, i));
    switch (type) {
      case SplineType::Linear:
        if (same(p[i + 1], first) && ++i + 1 < m) first = p[i + 1];
        break;
      case SplineType::Quadratic:
        if (same(p[i + 2], first) && (i += 2) + 2 < m) first = p[i + 2];
        break;
      case SplineType::Cubic:
        if (same(p[i + 2], first) && (i += 3) + 2 < m) first = p[i + 2];
        break;
      case SplineType::Bezier:
        i += 3;
        break;
    }
  }
  return out;
}

std::vector<CurveSegment> lathe_segments(SplineType type, const std::vector<Vec2>& p) {
  const int n = static_cast<int>(p.size());
  const char* const rule = type == SplineType::Linear      ? n < 2 ? "at least two points" : nullptr
                           : type == SplineType::Quadratic ? n < 3 ? "at least three points" : nullptr
                           : type == SplineType::Cubic     ? n < 4 ? "at least four points" : nullptr
                                                           : n == 0 || n % 4 ? "four points per segment" : nullptr;
  if (rule) fail("lathe", std::string("with ") + spline_name(type) + " splines needs " + rule + ", got " + std::to_string(n));
  for (int i = 1; i + 1 < n; ++i)
    if (p[static_cast<size_t>(i)][0] < 0)
      fail("lathe", "point " + std::to_string(i + 1) + " has a negative radius " + num(p[static_cast<size_t>(i)][0]));
  const size_t pieces = type == SplineType::Linear      ? p.size() - 1
                        : type == SplineType::Quadratic ? p.size() - 2
                        : type == SplineType::Cubic     ? p.size() - 3
                                                        : p.size() / 4;
  std::vector<CurveSegment> out;
  for (size_t k = 0; k < pieces; ++k) out.push_back(piece(type, p, type == SplineType::Bezier ? 4 * k : k));
  return out;
}

}  // namespace pss::sweep
