// POV-Ray's spline { } values (r3_3 "Spline"): points, each a parameter and a vector of 2 to 5
// components, interpolated as a linear, quadratic, cubic (Catmull-Rom) or natural cubic
// spline. Scenes call them as S(t) or S(t, type); functions call them through
// `function { spline { } }` (function.h).
//
// POV-Ray's rules, kept here: points are kept sorted by parameter, a point given at a
// parameter already there replaces it; outside the parameters the value stays at the end
// points (for cubic_spline: at the second and next-to-last point, as its first and last
// points only set the end tangents); with too few points a spline falls back (a quadratic
// of two points is linear, a cubic of two points their mean, of three its middle point).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace pss {

class Spline {
 public:
  enum class Type { Linear, Quadratic, Cubic, Natural };
  static constexpr int kMaxComponents = 5;
  using Vector = std::array<double, kMaxComponents>;

  explicit Spline(Type type = Type::Linear) : type_(type) {}

  Type type() const { return type_; }
  void set_type(Type t) { type_ = t; }
  // Adds a point of `count` components (the rest are 0), or replaces the one at parameter t
  // (finite). prepare() when done: it computes what natural splines need, once.
  void insert(double t, const double* values, int count);
  void prepare();
  size_t size() const { return points_.size(); }
  // Components of the values: those of the longest vector given (at least 2).
  int components() const { return components_; }

  // The value at t as the spline's type, or as `as`: components() entries of out are set.
  // A spline without points gives zeros.
  Vector eval(double t) const { return eval(t, type_); }
  Vector eval(double t, Type as) const;

 private:
  struct Point {
    double t = 0;
    Vector v{};
    Vector second{};  // the natural spline's second derivatives (set by prepare)
  };
  Type type_;
  int components_ = 2;
  std::vector<Point> points_;
  bool prepared_ = true;

  size_t segment_end(double t) const;  // the first point past t (0 before, size() after)
  double linear(size_t i, int k, double t) const;     // between points i and i + 1
  double quadratic(size_t i, int k, double t) const;  // through points i - 1, i, i + 1
  double cubic(size_t i, int k, double t) const;      // Catmull-Rom between points i and i + 1
  double natural(size_t i, int k, double t) const;    // between points i and i + 1
};

}  // namespace pss
