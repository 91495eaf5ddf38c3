// isosurface { function { F(x, y, z) } contained_by { box | sphere } threshold accuracy
// max_gradient evaluate open max_trace all_intersections }: the solid where F < threshold,
// inside the container. POV-Ray's root finder (its manual, r3_4 "Isosurface"): recursive
// bisection of the ray's span in the container, an interval kept only while its end values
// leave room for a root under the gradient bound max_gradient.
#pragma once

#include <memory>

#include "core/function/function.h"
#include "core/shape.h"
#include "core/shape_args.h"
#include "core/shapes/implicit/container.h"

namespace pss {

struct IsosurfaceParams {
  std::shared_ptr<const Function> function;  // of x, y, z
  Container container = Container::box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  double threshold = 0;
  double accuracy = 0.001;
  double max_gradient = 1.1;
  bool evaluate = false;
  double eval[3] = {0, 0, 0};  // P0 minimum estimate, P1 over-estimation, P2 attenuation
  bool open = false;           // the container's surface is not seen
  // What the render notes (max_gradient warnings) start with: "scene.pov:3:1: warning: ...".
  std::string where;
};

// Throws ShapeError on bad parameters (accuracy <= 0, a function not of x, y, z, ...).
std::unique_ptr<Shape> make_isosurface(IsosurfaceParams params);
std::unique_ptr<Shape> make_isosurface(const ShapeArgs& args);  // the registry's reader

}  // namespace pss
