// Factories of the analytic primitives. Each is defined in its own file core/shapes/<name>.cpp
// and registered by one line in parser/shape_registry.cpp. The ShapeArgs overloads read the
// positional arguments and keywords the registry declares; the direct overloads serve tests.
// All throw ShapeError on degenerate input (negative radius, zero-size box, ...).
#pragma once

#include <memory>
#include <vector>

#include "core/shape.h"
#include "core/shape_args.h"

namespace pss {

std::unique_ptr<Shape> make_sphere(const ShapeArgs& args);    // sphere { <center>, radius }
std::unique_ptr<Shape> make_sphere(const Vec3& center, double radius);

std::unique_ptr<Shape> make_box(const ShapeArgs& args);       // box { <corner1>, <corner2> }
std::unique_ptr<Shape> make_box(const Vec3& corner1, const Vec3& corner2);

std::unique_ptr<Shape> make_plane(const ShapeArgs& args);     // plane { <normal>, distance }
std::unique_ptr<Shape> make_plane(const Vec3& normal, double distance);

// cylinder { <base>, <cap>, radius [open] }
std::unique_ptr<Shape> make_cylinder(const ShapeArgs& args);
std::unique_ptr<Shape> make_cylinder(const Vec3& base, const Vec3& cap, double radius, bool open);

// cone { <base>, base_radius, <cap>, cap_radius [open] }
std::unique_ptr<Shape> make_cone(const ShapeArgs& args);
std::unique_ptr<Shape> make_cone(const Vec3& base, double base_radius, const Vec3& cap,
                                 double cap_radius, bool open);

// torus { major, minor } in the x-z plane around the y axis
std::unique_ptr<Shape> make_torus(const ShapeArgs& args);
std::unique_ptr<Shape> make_torus(double major, double minor);

// disc { <center>, <normal>, radius [, hole_radius] }
std::unique_ptr<Shape> make_disc(const ShapeArgs& args);
std::unique_ptr<Shape> make_disc(const Vec3& center, const Vec3& normal, double radius, double hole_radius);

// quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }
std::unique_ptr<Shape> make_quadric(const ShapeArgs& args);
std::unique_ptr<Shape> make_quadric(const Vec3& abc, const Vec3& def, const Vec3& ghi, double j);

// poly { order, <A1 ... An> } (n = (order+1)(order+2)(order+3)/6 coefficients, POV-Ray's term
// order), cubic { <A1 ... A20> }, quartic { <A1 ... A35> }
std::unique_ptr<Shape> make_poly(const ShapeArgs& args);
std::unique_ptr<Shape> make_cubic(const ShapeArgs& args);
std::unique_ptr<Shape> make_quartic(const ShapeArgs& args);
std::unique_ptr<Shape> make_poly(int order, const std::vector<double>& coefficients, const char* keyword);
int poly_term_count(int order);

}  // namespace pss
