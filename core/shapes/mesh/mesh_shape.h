// Mesh shapes: triangle, smooth_triangle, mesh, mesh2 and file meshes all become one
// MeshShape over a MeshData; polygon is its own planar shape.
//
// Without inside_vector a mesh is a surface, not a solid (POV-Ray: nothing is inside it): its
// crossings leave the inside state unchanged (never inside), so CSG keeps or drops its
// surface by the other objects' insides. With inside_vector it is a solid: a point is inside
// when a ray from it along that vector crosses the mesh an odd number of times (POV-Ray's
// rule), and along any ray the state toggles at each crossing, from the parity of the
// crossings before the ray's start (the same line, so the list is consistent).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/shape.h"
#include "core/shape_args.h"
#include "core/shapes/mesh/mesh_data.h"

namespace pss {

// Throws ShapeError("<keyword>: ...") when the mesh is empty or its indices are bad.
std::unique_ptr<Shape> make_mesh(std::shared_ptr<const MeshData> mesh, std::optional<Vec3> inside_vector,
                                       const char* keyword);

// triangle { <a>, <b>, <c> }, smooth_triangle { <a>, <na>, <b>, <nb>, <c>, <nc> } (triangle.cpp)
std::unique_ptr<Shape> make_triangle(const ShapeArgs& args);
std::unique_ptr<Shape> make_smooth_triangle(const ShapeArgs& args);

// polygon { N, <p1>, ... <pN> }: points (z = 0 for 2-D ones) in one plane; a point equal to
// its sub-polygon's first point closes it and the next point starts a new one; holes by the
// even-odd rule. Throws ShapeError on fewer than 3 points or points not in one plane.
std::unique_ptr<Shape> make_polygon(const std::vector<Vec3>& points);

}  // namespace pss
