// triangle { <a>, <b>, <c> } and smooth_triangle { <a>, <na>, <b>, <nb>, <c>, <nc> }: one-triangle
// meshes (POV-Ray: infinitely thin, nothing inside).
#include "core/shapes/mesh/mesh_shape.h"
#include "core/shapes/shape_util.h"

namespace pss {

std::unique_ptr<Shape> make_triangle(const ShapeArgs& args) {
  auto m = std::make_shared<MeshData>();
  m->vertices = {args.vector(0), args.vector(1), args.vector(2)};
  m->triangles = {MeshTriangle{{0, 1, 2}}};
  return make_mesh(std::move(m), std::nullopt, "triangle");
}

std::unique_ptr<Shape> make_smooth_triangle(const ShapeArgs& args) {
  auto m = std::make_shared<MeshData>();
  m->vertices = {args.vector(0), args.vector(2), args.vector(4)};
  m->normals = {args.vector(1), args.vector(3), args.vector(5)};
  MeshTriangle t{{0, 1, 2}};
  t.n = {0, 1, 2};
  m->triangles = {t};
  return make_mesh(std::move(m), std::nullopt, "smooth_triangle");
}

}  // namespace pss
