// parametric { function { x(u, v) } function { y(u, v) } function { z(u, v) } <u1, v1>, <u2, v2>
// contained_by { box | sphere } max_gradient G accuracy A precompute D x, y, z }: the surface
// of the points <x(u, v), y(u, v), z(u, v)> over the (u, v) rectangle, seen where they lie in
// the container. A surface, not a solid (POV-Ray's manual: "hollow, like a thin shell"):
// nothing is inside it, and its crossing leaves the inside state unchanged. A ray reports
// only its nearest hit, also to CSG, as POV-Ray does (measured: in an intersection that keeps
// only the far half of a parametric sphere, POV-Ray shows nothing from the front, and cut
// below, the sphere shows its upper part).
//
// The search (ours, from the manual's definitions): the (u, v) rectangle is halved, u and v
// in turn, while a piece's bounding box meets the ray; a piece's box is its centre's point
// +- max_gradient times its half sizes (max_gradient bounds every partial derivative, as the
// manual defines it), or with precompute the boxes of the first D levels made once from their
// corner points, which bounds the same points more tightly. A piece smaller than the accuracy
// on both sides is a hit at its box's entry; the nearest such hit is the ray's.
#pragma once

#include <memory>
#include <string>

#include "core/function/function.h"
#include "core/shape.h"
#include "core/shape_args.h"
#include "core/shapes/implicit/container.h"

namespace pss {

constexpr int kMaxPrecomputeDepth = 20;  // the manual's maximum

struct ParametricParams {
  std::shared_ptr<const Function> f[3];  // x, y, z of (u, v)
  double u1 = 0, v1 = 0, u2 = 1, v2 = 1;
  Container container = Container::box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  double max_gradient = 2;  // POV-Ray's holes start at the same steepness (measured with trace())
  double accuracy = 0.001;
  int precompute_depth = 0;               // 0: none
  bool precompute_axis[3] = {false, false, false};
};

// Throws ShapeError on bad parameters (accuracy <= 0, a NaN range, depth over 20, ...).
std::unique_ptr<Shape> make_parametric(ParametricParams params);
std::unique_ptr<Shape> make_parametric(const ShapeArgs& args);  // the registry's reader

}  // namespace pss
