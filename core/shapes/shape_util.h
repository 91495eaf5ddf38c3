// Helpers shared by the analytic primitives: reporting one convex span of a ray, and the
// wording of factory errors. Internal to core/shapes.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "core/shape.h"
#include "core/shape_args.h"

namespace pss::shapes_detail {

// The ray is inside a convex solid exactly on the open span (t_in, t_out). Appends the span's
// ends that lie in (tmin, tmax) and returns whether ray.at(tmin) is inside. Deriving the start
// state from the same roots as the crossings (rather than from a separate inside() test) keeps
// the list consistent even when tmin sits within rounding distance of a surface, e.g. a
// secondary ray leaving a hit point.
template <class NormalAt>
inline bool append_span(double t_in, double t_out, double tmin, double tmax, NormalAt&& normal_at,
                        int id_in, int id_out, std::vector<LocalCrossing>& out) {
  if (!(t_in < t_out)) return false;  // empty (also rejects NaN)
  if (t_in > tmin && t_in < tmax) out.push_back({t_in, normal_at(t_in, id_in), true, id_in});
  if (t_out > tmin && t_out < tmax) out.push_back({t_out, normal_at(t_out, id_out), false, id_out});
  return t_in < tmin && tmin < t_out;
}

// Shortest round-trip-ish text of a number for error messages ("-1", "0.5").
inline std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// "<x, y, z>". Streamed rather than built with "<" + ...: g++ 12 warns (-Wrestrict, a
// false positive) on const char* + std::string&& here.
inline std::string vec(const Vec3& v) {
  std::ostringstream s;
  s << '<' << v.x() << ", " << v.y() << ", " << v.z() << '>';
  return s.str();
}

// Throws ShapeError("<shape>: <what>") - the evaluator prefixes file:line:col.
[[noreturn]] inline void fail(const char* shape, const std::string& what) {
  throw ShapeError(std::string(shape) + ": " + what);
}

inline bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace pss::shapes_detail
