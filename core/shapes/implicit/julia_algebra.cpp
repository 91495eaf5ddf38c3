#include "core/shapes/implicit/julia_algebra.h"

#include <cmath>

namespace pss {
namespace {

using C = std::complex<double>;

Quat qmul(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Quat qadd(const Quat& a, const Quat& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]}; }

double norm2(const Quat& h) { return h[0] * h[0] + h[1] * h[1] + h[2] * h[2] + h[3] * h[3]; }

double dot(const Quat& a, const Quat& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }

// h -> (z1, z2), the two complex planes of the hypercomplex numbers, and back.
void split(const Quat& h, C& z1, C& z2) {
  z1 = C(h[0] - h[3], h[1] + h[2]);
  z2 = C(h[0] + h[3], h[1] - h[2]);
}
Quat join(const C& z1, const C& z2) {
  const C s = 0.5 * (z1 + z2), t = 0.5 * (z2 - z1);
  return {s.real(), s.imag(), -t.imag(), t.real()};
}

// POV-Ray's hypercomplex cube iterates as its sqr does (measured: inside() agrees at all of
// 400 random points with max_iteration 3), so cube is h^2 there.
JuliaFunction hypercomplex_function(JuliaFunction f) { return f == JuliaFunction::Cube ? JuliaFunction::Sqr : f; }

}  // namespace

const char* const* julia_function_names() {
  static const char* const names[kJuliaFunctionCount] = {"sqr",   "cube", "exp",  "reciprocal", "sin",  "asin",
                                                         "sinh",  "asinh", "cos", "acos",       "cosh", "acosh",
                                                         "tan",   "atan", "tanh", "atanh",      "ln",   "pwr"};
  return names;
}

C julia_complex(JuliaFunction f, C z, C power, C* d) {
  const C one(1, 0);
  switch (f) {
    case JuliaFunction::Sqr: *d = 2.0 * z; return z * z;
    case JuliaFunction::Cube: *d = 3.0 * z * z; return z * z * z;
    case JuliaFunction::Exp: *d = std::exp(z); return *d;
    case JuliaFunction::Reciprocal: *d = -one / (z * z); return one / z;
    case JuliaFunction::Sin: *d = std::cos(z); return std::sin(z);
    case JuliaFunction::Asin: *d = one / std::sqrt(one - z * z); return std::asin(z);
    case JuliaFunction::Sinh: *d = std::cosh(z); return std::sinh(z);
    case JuliaFunction::Asinh: *d = one / std::sqrt(z * z + one); return std::asinh(z);
    case JuliaFunction::Cos: *d = -std::sin(z); return std::cos(z);
    case JuliaFunction::Acos: *d = -one / std::sqrt(one - z * z); return std::acos(z);
    case JuliaFunction::Cosh: *d = std::sinh(z); return std::cosh(z);
    case JuliaFunction::Acosh: *d = one / (std::sqrt(z - one) * std::sqrt(z + one)); return std::acosh(z);
    case JuliaFunction::Tan: *d = one / (std::cos(z) * std::cos(z)); return std::tan(z);
    case JuliaFunction::Atan: *d = one / (one + z * z); return std::atan(z);
    case JuliaFunction::Tanh: *d = one / (std::cosh(z) * std::cosh(z)); return std::tanh(z);
    case JuliaFunction::Atanh: *d = one / (one - z * z); return std::atanh(z);
    case JuliaFunction::Ln: *d = one / z; return std::log(z);
    case JuliaFunction::Pwr: {
      const C w = std::exp(power * std::log(z));
      *d = power * w / z;
      return w;
    }
  }
  *d = one;
  return z;
}

Quat JuliaIteration::step(const Quat& h) const {
  if (algebra == JuliaAlgebra::Quaternion) {
    const Quat h2 = qmul(h, h);
    return qadd(function == JuliaFunction::Cube ? qmul(h2, h) : h2, p);
  }
  C z1, z2, d;
  split(h, z1, z2);
  const JuliaFunction f = hypercomplex_function(function);
  return qadd(join(julia_complex(f, z1, power, &d), julia_complex(f, z2, power, &d)), p);
}

bool JuliaIteration::inside(const Quat& h0) const {
  Quat h = h0;
  for (int n = 0;; ++n) {
    if (!(norm2(h) <= bailout2)) return false;  // NaN escapes too
    if (n + 1 >= max_iteration) return true;
    h = step(h);
  }
}

bool JuliaIteration::gradient(const Quat& h0, const Quat (&dirs)[3], double (&g)[3]) const {
  const bool ok = algebra == JuliaAlgebra::Quaternion ? quaternion_gradient(h0, dirs, g)
                                                      : hypercomplex_gradient(h0, dirs, g);
  return ok && std::isfinite(g[0]) && std::isfinite(g[1]) && std::isfinite(g[2]);
}

// d(h^2) = dh h + h dh, d(h^3) = dh h^2 + h dh h + h^2 dh, carried along each direction.
bool JuliaIteration::quaternion_gradient(const Quat& h0, const Quat (&dirs)[3], double (&g)[3]) const {
  Quat h = h0, dh[3] = {dirs[0], dirs[1], dirs[2]};
  const bool cube = function == JuliaFunction::Cube;
  for (int n = 0; n < max_iteration; ++n) {
    const Quat h2 = qmul(h, h);
    for (Quat& d : dh) {
      const Quat sq = qadd(qmul(d, h), qmul(h, d));
      d = cube ? qadd(qmul(sq, h), qmul(h2, d)) : sq;
    }
    h = qadd(cube ? qmul(h2, h) : h2, p);
    if (!(norm2(h) < 1e150)) return false;
  }
  for (int k = 0; k < 3; ++k) g[k] = 2 * dot(h, dh[k]);
  return true;
}

// In each complex plane z(n+1) = f(z(n)) + p is holomorphic, so its derivative is the product
// of f'(z(n)); grad |z|^2 over (Re, Im) of the start is then 2 z conj(derivative).
bool JuliaIteration::hypercomplex_gradient(const Quat& h0, const Quat (&dirs)[3], double (&g)[3]) const {
  C z1, z2, p1, p2;
  split(h0, z1, z2);
  split(p, p1, p2);
  C d1(1, 0), d2(1, 0), f1, f2;
  const JuliaFunction f = hypercomplex_function(function);
  for (int n = 0; n < max_iteration; ++n) {
    z1 = julia_complex(f, z1, power, &f1) + p1;
    z2 = julia_complex(f, z2, power, &f2) + p2;
    d1 *= f1, d2 *= f2;
    if (!(std::norm(z1) + std::norm(z2) < 1e300)) return false;
  }
  const C g1 = 2.0 * z1 * std::conj(d1), g2 = 2.0 * z2 * std::conj(d2);
  // The 4-D gradient from the planes' (u1 = a - d, v1 = b + c, u2 = a + d, v2 = b - c).
  const Quat grad4{0.5 * (g1.real() + g2.real()), 0.5 * (g1.imag() + g2.imag()), 0.5 * (g1.imag() - g2.imag()),
                   0.5 * (g2.real() - g1.real())};
  for (int k = 0; k < 3; ++k) g[k] = dot(grad4, dirs[k]);
  return true;
}

}  // namespace pss
