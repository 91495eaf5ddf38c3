// Factories of the swept and revolved shapes (core/shapes/sweep/), registered in
// parser/shape_registry.cpp. Each throws ShapeError on bad input.
#pragma once

#include <memory>
#include <vector>

#include "core/shape.h"
#include "core/shape_args.h"
#include "core/shapes/sweep/curve2d.h"

namespace pss {

// prism { [spline] [linear_sweep | conic_sweep] h1, h2, N, <p1>, ... <pN> [open] [sturm] }
std::unique_ptr<Shape> make_prism(const ShapeArgs& args);
// The kernel itself: closed curves in the x-z plane swept from y = h1 to y = h2 (conic: the
// curve scaled by y, towards the origin).
std::unique_ptr<Shape> make_prism(sweep::ClosedCurves curves, double h1, double h2, bool conic, bool open);

// lathe { [spline] N, <p1>, ... <pN> [sturm] }: the profile (radius, height) about the y axis.
std::unique_ptr<Shape> make_lathe(const ShapeArgs& args);
std::unique_ptr<Shape> make_lathe(std::vector<sweep::CurveSegment> profile);

// sor { N, <p1>, ... <pN> [open] [sturm] }
std::unique_ptr<Shape> make_sor(const ShapeArgs& args);

// superellipsoid { <e, n> }, ovus { bottom_radius, top_radius }
std::unique_ptr<Shape> make_superellipsoid(const ShapeArgs& args);
std::unique_ptr<Shape> make_ovus(const ShapeArgs& args);

// sphere_sweep { linear_spline | b_spline | cubic_spline  N, <c1>, r1, ... [tolerance t] }
std::unique_ptr<Shape> make_sphere_sweep(const ShapeArgs& args);

// text { ttf "font" "string" thickness, <offset> }
std::unique_ptr<Shape> make_text(const ShapeArgs& args);

}  // namespace pss
