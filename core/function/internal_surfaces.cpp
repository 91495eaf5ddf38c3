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

// Two blob components on the x axis P0 apart: strengths P1, P3, inverse radii P2, P4.
double f_blob(const double* p, const InternalEnv&) {
  const double yz = p[1] * p[1] + p[2] * p[2], h = p[3] * 0.5;
  const double a = std::min(1.0, ((p[0] + h) * (p[0] + h) + yz) * p[5] * p[5]);
  const double b = std::min(1.0, ((p[0] - h) * (p[0] - h) + yz) * p[7] * p[7]);
  return -(p[4] * (1 - a) * (1 - a) + p[6] * (1 - b) * (1 - b));
}
// Gaussian blobs: threshold P3 less strength P2 times the sum (f_blob2: two components P0
// apart; the ellipsoid families: three ellipsoids of eccentricity P0 across the axes).
double gauss(double d2, double k) { return std::exp(-d2 * k); }
double f_blob2(const double* p, const InternalEnv&) {
  const double yz = p[1] * p[1] + p[2] * p[2], dx = p[0] - p[3];
  return p[6] - (gauss(p[0] * p[0] + yz, p[4]) + gauss(dx * dx + yz, p[4])) * p[5];
}
struct Three {
  double a, b, c;
};
Three ellipsoids(const double* p) {
  const double x2 = p[0] * p[0], y2 = p[1] * p[1], z2 = p[2] * p[2], e = p[3], k = p[4];
  return {gauss(x2 * e + y2 * e + z2, k), gauss(x2 * e + y2 + z2 * e, k), gauss(x2 + y2 * e + z2 * e, k)};
}
double f_cross_ellipsoids(const double* p, const InternalEnv&) {
  const Three t = ellipsoids(p);
  return p[6] - std::max({t.a, t.b, t.c}) * p[5];
}
double f_flange_cover(const double* p, const InternalEnv&) {
  const Three t = ellipsoids(p);
  return p[6] - (t.a + t.b + t.c) * p[5];
}
double f_isect_ellipsoids(const double* p, const InternalEnv&) {
  const Three t = ellipsoids(p);
  return p[6] - std::min({t.a, t.b, t.c}) * p[5];
}
// Spikes: a Gaussian sphere (inverse size P3, strength P4) less the three ellipsoids, times P2.
double f_spikes(const double* p, const InternalEnv&) {
  const double x2 = p[0] * p[0], y2 = p[1] * p[1], z2 = p[2] * p[2], e = p[3], k = p[4];
  const double r = gauss(x2 + y2 + z2, p[6]) * p[7] - gauss(x2 * e + y2 * e + z2, k) - gauss(x2 * e + y2 + z2 * e, k) -
                   gauss(x2 + y2 * e + z2 * e, k);
  return -r * p[5];
}
double f_spikes_2d(const double* p, const InternalEnv&) {
  return -(p[3] * std::cos(p[4] * p[0]) * std::cos(p[5] * p[2]) * std::exp(-p[6] * (p[0] * p[0] + p[2] * p[2])) - p[1]);
}
double f_comma(const double* p, const InternalEnv&) {
  const double x = p[0] == 0 && p[2] == 0 ? 0.0001 : p[0], z = p[2], y = p[1], s = p[3];
  const double th = std::atan2(z, x);
  const double r = std::sqrt((x + s * 0.25) * (x + s * 0.25) + z * z);
  const double tail = std::min(z, std::cos(th * 0.5) * s * 0.5 - std::sqrt((r - s * 0.75) * (r - s * 0.75) + y * y));
  const double head = s * 0.5 - std::sqrt((x - s * 0.5) * (x - s * 0.5) + z * z + y * y);
  return -std::max(tail, head);
}
// A helix winding along y (P1 frequency, P2 minor, P3 major radius, P5 cross section, P6 its angle).
double f_helix2(const double* p, const InternalEnv&) {
  const double c = std::cos(p[1] * p[4]), s = std::sin(p[1] * p[4]);
  const double dx = p[0] - p[6] * c, dz = p[2] - p[6] * s;
  const double a = dx * c + dz * s, b = -dx * s + dz * c;
  if (p[8] == 1) return std::sqrt(a * a + b * b) - p[5];
  return section(a, b, p[8]) - p[5];
}
// Hexagonal cells in x-y: the coordinates of the point in its cell (f_hex_x the distance to
// the cell's edge direction, f_hex_y across it).
struct HexCell {
  double x, y;
  bool rotated;
};
HexCell hex_cell(const double* p) {
  const double s3 = std::sqrt(3.0);
  double x1 = std::fabs(std::fmod(std::fabs(p[0]), s3) - s3 / 2), y1 = std::fabs(std::fmod(std::fabs(p[1]), 3.0) - 1.5);
  const double x2 = s3 / 2 - x1, y2 = 1.5 - y1;
  if (x1 * x1 + y1 * y1 > x2 * x2 + y2 * y2) x1 = x2, y1 = y2;
  return {x1, y1, std::atan2(y1, x1) >= kPiD / 6};
}
double f_hex_x(const double* p, const InternalEnv&) {
  const HexCell c = hex_cell(p);
  return c.rotated ? std::cos(kPiD / 3) * c.x + std::sin(kPiD / 3) * c.y : c.x;
}
double f_hex_y(const double* p, const InternalEnv&) {
  const HexCell c = hex_cell(p);
  return c.rotated ? std::fabs(-std::sin(kPiD / 3) * c.x + std::cos(kPiD / 3) * c.y) : c.y;
}
// A woven mesh: threads along x and z, P0 and P1 apart, P2 and P4 their thickness factors, P3
// the weave's amplitude.
double f_mesh1(const double* p, const InternalEnv&) {
  const double X = p[0], Y = p[1], Z = p[2];
  auto thread = [&](double along, double spacing, double wave_at, double wave_period, double sign) {
    double r = std::fmod(along, spacing * 2);
    if (r < 0) r += spacing * 2;
    r = std::fabs(r - spacing) * p[5];
    const double h = (Y + sign * std::cos(wave_at * kPiD / wave_period) * p[6]) * p[7];
    return -std::sqrt(h * h + r * r);
  };
  double t = thread(X, p[3], Z, p[4], -1);
  t = std::max(thread(X - p[3], p[3], Z, p[4], 1), t);
  t = std::max(thread(Z, p[4], X, p[3], 1), t);
  return -std::max(thread(Z - p[4], p[4], X, p[3], -1), t);
}
// A surface of revolution around y of radius P0 + P1 y + ... + P4 y^4 (not below -5).
double f_poly4(const double* p, const InternalEnv&) {
  const double y = p[1], y2 = y * y;
  const double r = std::max(-5.0, p[3] + p[4] * y + p[5] * y2 + p[6] * y2 * y + p[7] * y2 * y2);
  return -r + std::sqrt(p[0] * p[0] + p[2] * p[2]);
}
// P0 tubes around y at the radius the polynomial P1 .. P5 of y gives.
double f_polytubes(const double* p, const InternalEnv&) {
  const double y = p[1], y2 = y * y;
  const double ring = p[4] + p[5] * y + p[6] * y2 + p[7] * y2 * y + p[8] * y2 * y2;
  double r = -10000;
  const int n = whole(p[3], 0, 10000);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPiD / p[3] * i;
    const double dx = p[0] - ring * std::sin(a), dz = p[2] - ring * std::cos(a);
    r = std::max(r, -std::sqrt(dx * dx + dz * dz));
  }
  return -r;
}
double f_quantum(const double* p, const InternalEnv&) {
  const double x = p[0] == 0 && p[2] == 0 ? 1e-6 : p[0];
  double r = std::sqrt(x * x + p[2] * p[2]);
  const double c = std::cos(std::atan2(r, p[1]));
  r = std::sqrt(r * r + p[1] * p[1]) * 2;
  const double t = r * r * std::exp(-r * 0.33333333) * (3 * c * c - 1);  // functions.inc's constant
  return (t * t - 12) * -0.1;
}
// A spiral around y: P0 distance between turns, P1 thickness, P2 outer radius, P5 cross section.
double f_spiral(const double* p, const InternalEnv&) {
  double r = std::sqrt(p[0] * p[0] + p[2] * p[2]);
  r += p[3] * around_y(p[0], p[2]) / (2 * kPiD);
  double d = std::fmod(r, p[3]) - p[3] * 0.5;
  if (p[8] == 1) d = std::sqrt(d * d + p[1] * p[1]);
  else if (p[8] != 0) d = section(d, p[1], p[8]);
  else d = std::max(std::fabs(d), std::fabs(p[1]));
  const double dist = f_r(p, InternalEnv{});
  return -std::min(p[5] - dist, p[4] - std::min(d, dist));
}
double f_helical_torus(const double* p, const InternalEnv&) {
  const double R = p[3];
  double ring = std::sqrt(p[0] * p[0] + p[2] * p[2]);
  const double ph = std::atan2(p[0] == 0 && p[2] == 0 ? 1e-6 : p[0], p[2]);
  double t = std::atan2(ring - R, p[1]);
  const double r = std::sqrt((ring - R) * (ring - R) + p[1] * p[1]);
  double th = std::fmod(ph * p[4] + t * p[5], 2 * kPiD);
  if (th < 0) th += 2 * kPiD;
  t = std::atan2((th - kPiD) * p[11], r - p[8]);
  t = std::cos(t * p[10] + ph * p[12]) * p[6] + p[7];
  ring = p[7] + p[8] - R - ring;
  th -= kPiD;
  t -= std::min(std::sqrt((r - p[8]) * (r - p[8]) + th * th * p[9]), r + p[8]);
  return -std::max(ring, t);
}

}  // namespace

InternalFn internal_surface(int index) {
  switch (index) {
    case 6: return f_blob;
    case 7: return f_blob2;
    case 9: return f_comma;
    case 10: return f_cross_ellipsoids;
    case 17: return f_ellipsoid;
    case 19: return f_flange_cover;
    case 24: return f_helical_torus;
    case 25: return f_helix1;
    case 26: return f_helix2;
    case 27: return f_hex_x;
    case 28: return f_hex_y;
    case 32: return f_isect_ellipsoids;
    case 40: return f_mesh1;
    case 47: return f_ph;
    case 51: return f_poly4;
    case 52: return f_polytubes;
    case 53: return f_quantum;
    case 57: return f_r;
    case 60: return f_rounded_box;
    case 61: return f_sphere;
    case 62: return f_spikes;
    case 63: return f_spikes_2d;
    case 64: return f_spiral;
    case 68: return f_superellipsoid;
    case 69: return f_th;
    case 70: return f_torus;
    default: return nullptr;
  }
}

}  // namespace pss::fn
