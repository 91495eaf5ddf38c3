// The internal functions that are algebraic surfaces (functions.inc: "Field Strength" first):
// a polynomial of the point, times the field strength, clamped to [-10, 10], written from the
// surfaces' equations. The `_2d` forms are curves in the x-y plane that functions.inc can
// also revolve around y (its "SOR switch, offset, angle" parameters).
#include <algorithm>
#include <cmath>

#include "core/function/internal.h"

namespace pss::fn {

namespace {

double field(double strength, double r) { return std::clamp(strength * r, -10.0, 10.0); }

// The point of a 2d curve: x, y, or with the SOR switch on, the distance from the y axis less
// the offset, rotated by the angle (degrees) in the x-y plane.
struct Plane2d {
  double x, y;
};
Plane2d sor(const double* p, double on, double offset, double angle) {
  if (!(on > 0)) return {p[0], p[1]};
  const double d = std::sqrt(p[0] * p[0] + p[2] * p[2]) - offset;
  const double th = angle * 3.14159265358979323846 / 180;
  if (th == 0) return {d, p[1]};
  return {d * std::cos(th) - p[1] * std::sin(th), d * std::sin(th) + p[1] * std::cos(th)};
}

struct Sq {
  double x, y, z;  // squares of the coordinates
  explicit Sq(const double* p) : x(p[0] * p[0]), y(p[1] * p[1]), z(p[2] * p[2]) {}
};

// Algebraic cylinders (curves in x-y): -clamp(P0 r) for the first, clamp for the others,
// with P1 the field limit.
double f_algbr_cyl1(const double* p, const InternalEnv&) {
  const Plane2d q = sor(p, p[5], p[6], p[7]);
  const double x2 = q.x * q.x, y2 = q.y * q.y;
  const double r = -(x2 * std::fabs(q.x) - x2 + y2);
  return -std::min(p[4], std::max(p[3] * r, -p[4]));
}
double algbr_cyl(const double* p, int which) {
  const Plane2d q = sor(p, p[5], p[6], p[7]);
  const double x2 = q.x * q.x, y2 = q.y * q.y, X = q.x, Y = q.y;
  double r = 0;
  if (which == 2) r = -(2 * x2 * x2 - 3 * x2 * Y + y2 - 2 * y2 * Y + y2 * y2);
  if (which == 3) r = -(x2 * x2 + x2 * y2 - 2 * x2 * Y - X * y2 + y2);
  if (which == 4) r = -(x2 * x2 + y2 * y2 + 2 * x2 * y2 + 3 * x2 * Y - y2 * Y);
  return std::min(p[4], std::max(p[3] * r, -p[4]));
}
double f_algbr_cyl2(const double* p, const InternalEnv&) { return algbr_cyl(p, 2); }
double f_algbr_cyl3(const double* p, const InternalEnv&) { return algbr_cyl(p, 3); }
double f_algbr_cyl4(const double* p, const InternalEnv&) { return algbr_cyl(p, 4); }

double f_bicorn(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double a2 = p[4] * p[4];
  const double t = s.x + s.z + 2 * p[4] * p[1] - a2;
  return field(p[3], s.y * (a2 - (s.x + s.z)) - t * t);
}
double f_bifolia(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double r = s.x + s.y + s.z;
  return field(p[3], -(r * r - p[4] * (s.x + s.z) * p[1]));
}
double f_crossed_trough(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], s.x * s.z - p[1]);
}
double f_cubic_saddle(const double* p, const InternalEnv&) {
  return field(p[3], -(p[0] * p[0] * p[0] - p[1] * p[1] * p[1] - p[2]));
}
// f_cushion and f_odd share one quartic (functions.inc documents them alike).
double cushion(const double* p) {
  const Sq s(p);
  const double z = p[2];
  return s.z * s.x - s.z * s.z - 2 * z * s.x + 2 * s.z * z + s.x - s.z - (s.x - z) * (s.x - z) - s.y * s.y -
         2 * s.x * s.y - s.y * s.z + 2 * s.y * z + s.y;
}
double f_cushion(const double* p, const InternalEnv&) { return field(p[3], cushion(p)); }
double f_odd(const double* p, const InternalEnv&) { return field(p[3], cushion(p)); }
double f_devils_curve(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], -(s.x * s.x + 2 * s.x * s.z - 0.36 * s.x - s.y * s.y + 0.25 * s.y + s.z * s.z));
}
double f_devils_curve_2d(const double* p, const InternalEnv&) {
  const Plane2d q = sor(p, p[6], p[7], p[8]);
  const double x2 = q.x * q.x, y2 = q.y * q.y;
  return field(p[3], -(x2 * (x2 - p[4] * p[4]) - y2 * (y2 - p[5] * p[5])));
}
double f_folium_surface(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], (s.y + s.z) * (1 + (p[5] - 4 * p[4]) * p[0]) + s.x * (1 + p[5]));
}
double f_folium_surface_2d(const double* p, const InternalEnv&) {
  const Plane2d q = sor(p, p[6], p[7], p[8]);
  return field(p[3], -(q.y * q.y * (1 + (p[5] - 4 * p[4]) * q.x) + q.x * q.x * (1 + p[5])));
}
double f_glob(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], 0.5 * s.x * s.x * p[0] + 0.5 * s.x * s.x - (s.y + s.z));
}
double f_heart(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double a = 2 * s.x + s.y + s.z - 1;
  return field(p[3], -(a * a * a - 0.1 * s.x * s.z * p[2] - s.y * s.z * p[2]));
}
double f_hunt_surface(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double a = s.x + s.y + s.z - 13, b = 3 * s.x + s.y - 4 * s.z - 12;
  return field(p[3], -(4 * a * a * a + 27 * b * b));
}
double f_kampyle_of_eudoxus(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double b2 = p[5] * p[5];
  return field(p[3], -((s.y + s.z) - b2 * s.x * s.x + b2 * p[4] * p[4] * s.x));
}
double f_kampyle_of_eudoxus_2d(const double* p, const InternalEnv&) {
  const Plane2d q = sor(p, p[6], p[7], p[8]);
  const double x2 = q.x * q.x, b2 = p[5] * p[5];
  return field(p[3], -(q.y * q.y - b2 * x2 * x2 + b2 * p[4] * p[5] * x2));
}
double f_kummer_surface_v1(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], -(s.x * s.x + s.y * s.y + s.z * s.z - s.x - s.y - s.z - s.x * s.y - s.x * s.z - s.y * s.z + 1));
}
double f_kummer_surface_v2(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], -(s.x * s.x + s.y * s.y + s.z * s.z + p[4] * (s.x + s.y + s.z) +
                       p[5] * (s.x * s.y + s.x * s.z + s.y * s.z) + p[6] * p[0] * p[1] * p[2] - 1));
}
double f_lemniscate_of_gerono(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], -(s.x * s.x - s.x + s.y + s.z));
}
double f_lemniscate_of_gerono_2d(const double* p, const InternalEnv&) {
  const Plane2d q = sor(p, p[6], p[7], p[8]);
  const double x2 = q.x * q.x, b2 = p[5] * p[5];
  return field(p[3], -(q.y * q.y - b2 * p[4] * p[4] * x2 + b2 * x2 * x2));
}
double f_mitre(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], -(4 * s.x * (s.x + s.y + s.z) - s.y * (1 - s.y - s.z)));
}
double f_nodal_cubic(const double* p, const InternalEnv&) {
  return field(p[3], -(p[1] * p[1] * p[1] + p[2] * p[2] * p[2] - 6 * p[1] * p[2]));
}
double f_ovals_of_cassini(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double a2 = p[4] * p[4], t = s.x + s.y + s.z + a2;
  return field(p[3], -(t * t - p[6] * a2 * (s.x + s.z) - p[5] * p[5]));
}
double f_paraboloid(const double* p, const InternalEnv&) { return field(p[3], -(p[0] * p[0] - p[1] + p[2] * p[2])); }
double f_pillow(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], s.x * s.x + s.y * s.y + s.z * s.z - (s.x + s.y + s.z));
}
double f_piriform(const double* p, const InternalEnv&) {
  const Sq s(p);
  return -field(p[3], -((s.x * s.x - s.x * p[0]) + s.y + s.z));
}
double f_piriform_2d(const double* p, const InternalEnv&) {
  const Plane2d q = sor(p, p[7], p[8], p[9]);
  const double x2 = q.x * q.x, c2 = p[6] * p[6];
  return field(p[3], -(q.y * q.y - p[4] * c2 * x2 * q.x - p[5] * c2 * x2 * x2));
}
double f_quartic_paraboloid(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], -(s.x * s.x + s.z * s.z - p[1]));
}
double f_quartic_saddle(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], -(s.x * s.x - s.z * s.z - p[1]));
}
double f_quartic_cylinder(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double b2 = p[5] * p[5];
  return field(p[3], -((s.x + s.z) * s.y + b2 * (s.x + s.z) - b2 * p[4] * p[4]));
}
double f_steiners_roman(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], -(s.x * s.y + s.x * s.z + s.y * s.z + p[0] * p[1] * p[2]));
}
double f_strophoid(const double* p, const InternalEnv&) {
  const double x2 = p[0] * p[0], c2 = p[6] * p[6];
  return field(p[3], -((p[5] - p[0]) * (p[1] * p[1] + p[2] * p[2]) - c2 * p[4] * x2 - c2 * x2 * p[0]));
}
double f_strophoid_2d(const double* p, const InternalEnv&) {
  const Plane2d q = sor(p, p[7], p[8], p[9]);
  const double x2 = q.x * q.x, c2 = p[6] * p[6];
  return field(p[3], -((p[5] - q.x) * q.y * q.y - c2 * p[4] * x2 - c2 * x2 * q.x));
}
double f_torus2(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double a = p[4] * p[4], b = p[5] * p[5];
  return field(p[3], -(s.x * s.x + s.y * s.y + s.z * s.z + 2 * s.x * s.y + 2 * s.x * s.z + 2 * s.y * s.z -
                       2 * (a + b) * s.x + 2 * (a - b) * s.y - 2 * (a + b) * s.z + (a - b) * (a - b)));
}
double f_torus_gumdrop(const double* p, const InternalEnv&) {
  const Sq s(p);
  return field(p[3], -(4 * (s.x * s.x + (s.y + s.z) * (s.y + s.z)) + 17 * s.x * (s.y + s.z) -
                       20 * (s.x + s.y + s.z) + 17));
}
double f_umbrella(const double* p, const InternalEnv&) { return field(p[3], -(p[0] * p[0] - p[1] * p[2] * p[2])); }
double f_witch_of_agnesi(const double* p, const InternalEnv&) {
  return field(p[3], -(p[4] * (p[1] - 1) + (p[0] * p[0] + p[2] * p[2]) * p[1]));
}
double f_witch_of_agnesi_2d(const double* p, const InternalEnv&) {
  const Plane2d q = sor(p, p[6], p[7], p[8]);
  return field(p[3], -(p[4] * p[4] * q.y + q.x * q.x * q.y - p[5]));
}

double f_boy_surface(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double X = p[0], Y = p[1], Z = p[2], w = 1 - Z, ph = s.x + s.y, r2 = std::sqrt(2.0);
  const double r = p[4] * (64 * w * w * w * s.z * Z - 48 * w * w * s.z * (3 * s.x + 3 * s.y + 2 * s.z) +
                           12 * w * Z * (27 * ph * ph - 24 * s.z * ph + 36 * r2 * Y * Z * (s.y - 3 * s.x) + 4 * s.z * s.z) +
                           (9 * s.x + 9 * s.y - 2 * s.z) *
                               (-81 * ph * ph - 72 * s.z * ph + 108 * r2 * X * Z * (s.x - 3 * s.y) + 4 * s.z * s.z));
  return field(p[3], r);
}
// Dupin cyclid: P1 major, P2 minor radius, P3, P4 displacement, P5 radius of inversion.
double f_dupin_cyclid(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double X = p[0], Y = p[1];
  const double k2 = p[8] * p[8], b2 = p[5] * p[5], d2 = p[7] * p[7];
  const double q1 = b2 - d2 - (p[6] + p[4]) * (p[6] + p[4]);
  const double q2 = b2 - d2 - (p[6] - p[4]) * (p[6] - p[4]);
  const double c2 = p[6] * p[6], a2 = p[4] * p[4];
  const double r = -(q1 * q2 * (s.x * s.x + s.y * s.y + s.z * s.z) + 2 * (q1 * q2 * (s.x * s.y + s.x * s.z + s.y * s.z)) +
                     2 * k2 * ((-d2 - c2 + b2 + a2) * (2 * X * p[6] + 2 * Y * p[7] - k2) - 4 * p[7] * b2 * Y) *
                         (s.x + s.y + s.z) +
                     4 * k2 * k2 * (p[6] * X + p[7] * Y) * (-k2 + p[7] * Y + p[6] * X) + 4 * k2 * k2 * a2 * s.y +
                     k2 * k2 * k2 * k2);
  return field(p[3], r);
}
double f_enneper(const double* p, const InternalEnv&) {
  const Sq s(p);
  // The divisions keep |z| >= 0.2 (functions.inc's surface has a pole at z = 0); z^2 is the point's.
  const double z = std::fabs(p[2]) < 0.2 ? 0.2 : p[2], z2 = s.z;
  // Enneper's surface has constant terms 2/3, -(x^2 + y^2 + 8/9 z^2)/4 and 2/9 here; POV-Ray 3.7
  // computes them as 0 (measured at two points to 6 digits: its integer divisions), and we match it.
  const double a = (s.y - s.x) / (2 * z) + 2 * z2 / 9;
  const double b = (s.y - s.x) / (4 * z);
  return field(p[3], -(a * a * a - 6 * b * b));
}
double torus_quartic(const double* p, double sz) {  // f_hyperbolic_torus: z enters with sign sz
  const Sq s(p);
  const double a = p[4] * p[4], b = p[5] * p[5];
  return -(s.x * s.x + 2 * s.x * s.y + 2 * sz * s.x * s.z - 2 * (a + b) * s.x + s.y * s.y + 2 * sz * s.y * s.z +
           2 * (a - b) * s.y + s.z * s.z - 2 * sz * (a + b) * s.z + (a - b) * (a - b));
}
double f_hyperbolic_torus(const double* p, const InternalEnv&) { return field(p[3], torus_quartic(p, -1)); }
double f_klein_bottle(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double r2 = s.x + s.y + s.z, a = r2 + 2 * p[1] - 1, b = r2 - 2 * p[1] - 1;
  return field(p[3], -(a * (b * b - 8 * s.z) + 16 * p[0] * p[2] * b));
}
double f_parabolic_torus(const double* p, const InternalEnv&) {
  const Sq s(p);
  const double a = p[4] * p[4], b = p[5] * p[5], Z = p[2];
  return field(p[3], -(s.x * s.x + 2 * s.x * s.y - 2 * s.x * Z - (a + b) * s.x + s.y * s.y - 2 * s.y * Z +
                       (a - b) * s.y + s.z + (a + b) * Z + (a - b) * (a - b)));
}

}  // namespace

InternalFn internal_algebraic(int index) {
  switch (index) {
    case 0: return f_algbr_cyl1;
    case 1: return f_algbr_cyl2;
    case 2: return f_algbr_cyl3;
    case 3: return f_algbr_cyl4;
    case 4: return f_bicorn;
    case 5: return f_bifolia;
    case 8: return f_boy_surface;
    case 11: return f_crossed_trough;
    case 12: return f_cubic_saddle;
    case 13: return f_cushion;
    case 14: return f_devils_curve;
    case 15: return f_devils_curve_2d;
    case 16: return f_dupin_cyclid;
    case 18: return f_enneper;
    case 20: return f_folium_surface;
    case 21: return f_folium_surface_2d;
    case 22: return f_glob;
    case 23: return f_heart;
    case 30: return f_hunt_surface;
    case 31: return f_hyperbolic_torus;
    case 33: return f_kampyle_of_eudoxus;
    case 34: return f_kampyle_of_eudoxus_2d;
    case 35: return f_klein_bottle;
    case 36: return f_kummer_surface_v1;
    case 37: return f_kummer_surface_v2;
    case 38: return f_lemniscate_of_gerono;
    case 39: return f_lemniscate_of_gerono_2d;
    case 41: return f_mitre;
    case 42: return f_nodal_cubic;
    case 43: return f_odd;
    case 44: return f_ovals_of_cassini;
    case 45: return f_paraboloid;
    case 46: return f_parabolic_torus;
    case 48: return f_pillow;
    case 49: return f_piriform;
    case 50: return f_piriform_2d;
    case 54: return f_quartic_paraboloid;
    case 55: return f_quartic_saddle;
    case 56: return f_quartic_cylinder;
    case 65: return f_steiners_roman;
    case 66: return f_strophoid;
    case 67: return f_strophoid_2d;
    case 71: return f_torus2;
    case 72: return f_torus_gumdrop;
    case 73: return f_umbrella;
    case 74: return f_witch_of_agnesi;
    case 75: return f_witch_of_agnesi_2d;
    default: return nullptr;
  }
}

}  // namespace pss::fn
