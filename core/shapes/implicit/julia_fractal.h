// julia_fractal { <p> quaternion | hypercomplex  sqr | cube | exp | ... | pwr(X, Y)
// max_iteration N  precision P  slice <n>, d }: the 3-D slice of a 4-D Julia set, a solid.
//
// What POV-Ray 3.7 does, measured with inside() and trace() (its manual gives only the
// iteration and the algebras; how each was measured is in julia_fractal.cpp):
// - a point is inside when h(0) .. h(max_iteration - 1) stay within the escape radius:
//   quaternion 1 + |p|, at most 2; hypercomplex 4;
// - the 3-D point (x, y, z) is the 4-D point (x, y, z, w) of the hyperplane n.h = d (n made
//   unit length), i.e. the slice is projected along w;
// - rays sample the solid every 1 / precision object units from where they enter the escape
//   sphere (a stretch inside shorter than that is missed), then bisect each change;
// - the normal is the gradient of |h(max_iteration)|^2.
#pragma once

#include <memory>

#include "core/shape.h"
#include "core/shape_args.h"
#include "core/shapes/implicit/julia_algebra.h"

namespace pss {

// Bounds that keep a ray's work finite: iterations per point, and samples times iterations
// along one ray.
constexpr int kMaxJuliaIterations = 100000;
constexpr double kMaxJuliaWork = 1e7;

struct JuliaFractalParams {
  JuliaIteration iteration;    // bailout2 is set by the factory from the algebra and p
  double precision = 20;       // below 1 it is 1, as the manual says
  Quat slice_normal{0, 0, 0, 1};
  double slice_distance = 0;
};

// Throws ShapeError on bad parameters (zero slice normal or one with w = 0, max_iteration
// out of range, a function the algebra does not have, work that would never end).
std::unique_ptr<Shape> make_julia_fractal(JuliaFractalParams params);
std::unique_ptr<Shape> make_julia_fractal(const ShapeArgs& args);  // the registry's reader

}  // namespace pss
