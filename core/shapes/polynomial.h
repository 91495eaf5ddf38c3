// Real roots of polynomials on an interval, for the torus and poly / cubic / quartic. Internal to core/shapes.
//
// Method: derivative cascade. The roots of p' split [lo, hi] into intervals on which p is
// monotonic; each interval whose ends have different signs holds exactly one root, found by
// Newton steps safeguarded by bisection. p' is solved the same way, down to a quadratic in
// closed form. Unlike Ferrari's or Cardano's formulas this cannot lose a simple root to
// cancellation, and the root count is always the number of sign changes, so a tangent
// (double) root is reported either twice or not at all - never once. That keeps the
// crossing list of a solid alternating.
#pragma once

namespace pss::shapes_detail {

// poly allows order 35, as POV-Ray does.
inline constexpr int kMaxDegree = 35;

// Evaluates c[0] + c[1] x + ... + c[degree] x^degree.
double poly_eval(const double* c, int degree, double x);

// Writes the real roots of the polynomial in the open interval (lo, hi) to roots (room for
// `degree` values), ascending, and returns their count. Coefficients ascending by power;
// degree <= kMaxDegree; leading zero coefficients are allowed (the degree drops).
// A root is a point where the sign changes (p > 0 versus p <= 0).
int real_roots(const double* c, int degree, double lo, double hi, double* roots);

}  // namespace pss::shapes_detail
