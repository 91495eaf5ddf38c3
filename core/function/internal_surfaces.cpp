// The internal functions that are formulas of the point (functions.inc's surfaces), written
// from the formulas functions.inc and r3_3 document. p[0..2] are x, y, z; p[3..] the extras
// in functions.inc's order.
#include <algorithm>
#include <cmath>

#include "core/function/internal.h"

namespace pss::fn {

namespace {

constexpr double kPiD = 3.14159265358979323846;

double f_ellipsoid(const double* p, const InternalEnv&) {  // inverse scales p3, p4, p5
  return std::sqrt(p[0] * p[0] * p[3] * p[3] + p[1] * p[1] * p[4] * p[4] + p[2] * p[2] * p[5] * p[5]);
}

// Angle around the y axis of a point, with POV-Ray's nudge off the axis itself.
double around_y(double x, double z) { return std::atan2(z, x == 0 && z == 0 ? 1e-6 : x); }

// A cross section of exponent e (1 circle, 2 diamond, 0 square, others rounded rectangles).
double section(double a, double b, double e) {
  if (e == 0) return std::max(std::fabs(a), std::fabs(b));
  const double t = 2.0 / e;
  return std::pow(std::pow(std::fabs(a), t) + std::pow(std::fabs(b), t), e * 0.5);
}

// p3 helices, p4 frequency, p5 minor radius, p6 major radius, p7 shape, p8 cross section,
// p9 its rotation in degrees.
double f_helix1(const double* p, const InternalEnv&) {
  const double r = std::sqrt(p[0] * p[0] + p[2] * p[2]);
  double th = std::fmod(around_y(p[0], p[2]) * p[3] + p[1] * p[4] * p[3], 2 * kPiD);
  if (th < 0) th += 2 * kPiD;
  double a = r - p[6];
  double b = (th - kPiD) / p[7] / (p[4] * p[3]);
  double d;
  if (p[8] == 1) {
    d = std::sqrt(a * a + b * b);
  } else {
    if (p[9] != 0) {
      const double c = std::cos(p[9] * kPiD / 180), s = std::sin(p[9] * kPiD / 180);
      const double ra = a * c - b * s;
      b = a * s + b * c;
      a = ra;
    }
    d = section(a, b, p[8]);
  }
  return -p[5] + std::min(p[6] + r, d);
}

double f_ph(const double* p, const InternalEnv&) { return std::atan2(std::sqrt(p[0] * p[0] + p[2] * p[2]), p[1]); }
double f_r(const double* p, const InternalEnv&) { return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]); }
double f_th(const double* p, const InternalEnv&) { return std::atan2(p[0], p[2]); }

double f_sphere(const double* p, const InternalEnv& e) { return f_r(p, e) - p[3]; }

// Box of half sizes p4, p5, p6 with edges rounded by radius p3: the distance outside the box
// shrunk by p3, minus p3 (POV-Ray keeps a -1e-6 so the surface sits just outside).
double f_rounded_box(const double* p, const InternalEnv&) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double inner = p[4 + i] - p[3];
    const double out = std::max({p[i] - inner, -inner - p[i], 0.0});
    d2 += out * out;
  }
  return -p[3] + std::sqrt(d2) - 1e-6;
}

// superellipsoid { <e, n> }: 1 - ((|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n))^(n/2).
double f_superellipsoid(const double* p, const InternalEnv&) {
  const double e = p[3], n = p[4];
  const double xy = std::pow(std::fabs(p[0]), 2 / e) + std::pow(std::fabs(p[1]), 2 / e);
  return 1 - std::pow(std::pow(xy, e / n) + std::pow(std::fabs(p[2]), 2 / n), n * 0.5);
}

// Torus around y of major radius p3, minor p4.
double f_torus(const double* p, const InternalEnv&) {
  const double ring = std::sqrt(p[0] * p[0] + p[2] * p[2]) - p[3];
  return std::sqrt(ring * ring + p[1] * p[1]) - p[4];
}

}  // namespace

InternalFn internal_surface(int index) {
  switch (index) {
    case 17: return f_ellipsoid;
    case 25: return f_helix1;
    case 47: return f_ph;
    case 57: return f_r;
    case 60: return f_rounded_box;
    case 61: return f_sphere;
    case 68: return f_superellipsoid;
    case 69: return f_th;
    case 70: return f_torus;
    default: return nullptr;
  }
}

}  // namespace pss::fn
