#include "core/function/spline.h"

#include <algorithm>

namespace pss {

void Spline::insert(double t, const double* values, int count) {
  count = std::clamp(count, 0, kMaxComponents);
  components_ = std::max(components_, count);
  auto at = std::lower_bound(points_.begin(), points_.end(), t, [](const Point& p, double x) { return p.t < x; });
  if (at == points_.end() || at->t != t) at = points_.insert(at, Point{});
  at->t = t;
  at->v.fill(0);
  std::copy(values, values + count, at->v.begin());
  prepared_ = false;
}

size_t Spline::segment_end(double t) const {
  if (t <= points_.front().t) return 0;
  if (t >= points_.back().t) return points_.size();
  auto at = std::lower_bound(points_.begin(), points_.end(), t, [](const Point& p, double x) { return p.t < x; });
  return static_cast<size_t>(at - points_.begin());
}

// The natural cubic spline's second derivatives (zero at both ends): the tridiagonal system
// h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1] = 6 (slope[i] - slope[i-1]), solved
// by elimination and back substitution, per component.
void Spline::prepare() {
  prepared_ = true;
  const size_t n = points_.size();
  for (Point& p : points_) p.second.fill(0);
  if (n < 3) return;
  std::vector<double> diag(n), rhs(n);
  for (int k = 0; k < kMaxComponents; ++k) {
    auto h = [&](size_t i) { return points_[i + 1].t - points_[i].t; };
    auto slope = [&](size_t i) { return (points_[i + 1].v[k] - points_[i].v[k]) / h(i); };
    for (size_t i = 1; i + 1 < n; ++i) {
      diag[i] = 2 * (h(i - 1) + h(i));
      rhs[i] = 6 * (slope(i) - slope(i - 1));
      if (i > 1) {
        const double f = h(i - 1) / diag[i - 1];
        diag[i] -= f * h(i - 1);
        rhs[i] -= f * rhs[i - 1];
      }
    }
    for (size_t i = n - 2; i >= 1; --i)
      points_[i].second[k] = (rhs[i] - h(i) * points_[i + 1].second[k]) / diag[i];
  }
}

double Spline::linear(size_t i, int k, double t) const {
  const Point &a = points_[i], &b = points_[i + 1];
  return a.v[k] + (t - a.t) * (b.v[k] - a.v[k]) / (b.t - a.t);
}

// The parabola through three points, in Lagrange's form.
double Spline::quadratic(size_t i, int k, double t) const {
  const Point &a = points_[i - 1], &b = points_[i], &c = points_[i + 1];
  return a.v[k] * (t - b.t) * (t - c.t) / ((a.t - b.t) * (a.t - c.t)) +
         b.v[k] * (t - a.t) * (t - c.t) / ((b.t - a.t) * (b.t - c.t)) +
         c.v[k] * (t - a.t) * (t - b.t) / ((c.t - a.t) * (c.t - b.t));
}

// Hermite segment whose tangents are the mean of the slopes on either side of each end (scaled
// to the segment): POV-Ray's cubic_spline, a Catmull-Rom spline for uneven parameters.
double Spline::cubic(size_t i, int k, double t) const {
  const Point &p0 = points_[i - 1], &p1 = points_[i], &p2 = points_[i + 1], &p3 = points_[i + 2];
  const double dt = p2.t - p1.t, u = (t - p1.t) / dt;
  const double mid = (p2.v[k] - p1.v[k]) / dt;
  const double m1 = ((p1.v[k] - p0.v[k]) / (p1.t - p0.t) + mid) / 2 * dt;
  const double m2 = ((p3.v[k] - p2.v[k]) / (p3.t - p2.t) + mid) / 2 * dt;
  const double u2 = u * u, u3 = u2 * u;
  return p1.v[k] * (2 * u3 - 3 * u2 + 1) + m1 * (u3 - 2 * u2 + u) + p2.v[k] * (3 * u2 - 2 * u3) + m2 * (u3 - u2);
}

double Spline::natural(size_t i, int k, double t) const {
  const Point &a = points_[i], &b = points_[i + 1];
  const double h = b.t - a.t, d = t - a.t;
  const double first = (b.v[k] - a.v[k]) / h - h * (b.second[k] + 2 * a.second[k]) / 6;
  return a.v[k] + d * (first + d * (a.second[k] / 2 + d * (b.second[k] - a.second[k]) / (6 * h)));
}

Spline::Vector Spline::eval(double t, Type as) const {
  Vector out{};
  const size_t n = points_.size();
  if (n == 0) return out;
  if (n == 1) return points_[0].v;
  if (as == Type::Natural && !prepared_) {  // not yet prepared: slow, but right
    Spline ready = *this;
    ready.prepare();
    return ready.eval(t, as);
  }
  const size_t seg = segment_end(t);
  for (int k = 0; k < kMaxComponents; ++k) {
    double& o = out[static_cast<size_t>(k)];
    if (as == Type::Cubic) {  // valid from the second point to the next-to-last
      if (n == 2) o = (points_[0].v[k] + points_[1].v[k]) / 2;
      else if (seg < 2) o = points_[1].v[k];
      else if (seg >= n - 1) o = points_[n - 2].v[k];
      else o = cubic(seg - 1, k, t);
      continue;
    }
    if (seg == 0) o = points_[0].v[k];
    else if (seg >= n) o = points_[n - 1].v[k];
    else if (as == Type::Linear || (as == Type::Quadratic && n == 2)) o = linear(seg - 1, k, t);
    else if (as == Type::Quadratic) o = quadratic(seg > 1 ? seg - 1 : 1, k, t);
    else o = natural(seg - 1, k, t);
  }
  return out;
}

}  // namespace pss
