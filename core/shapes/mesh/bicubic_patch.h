// bicubic_patch { type 0|1 [flatness F] [u_steps N] [v_steps M] [accuracy A]
//                 [uv_vectors <a>, <b>, <c>, <d>] <16 control points> }: a Bezier patch, made
// into smooth triangles as POV-Ray 3.7 makes it (the same pieces, vertex normals and uv), so
// the mesh BVH traces it. Not a solid: nothing is inside it.
//
// POV-Ray's subdivision: the patch is halved by de Casteljau in u and v at every level below
// both u_steps and v_steps, in u alone below u_steps only, in v alone below v_steps only (so
// at most 2^u_steps * 2^v_steps pieces); a piece whose 16 control points all lie within
// `flatness` of the plane of its corners stops early. Each piece is two triangles over its
// corners; a triangle's normal interpolates the patch's exact normals at its corners.
// Types 0 and 1 differ only in what POV-Ray keeps in memory: the same image.
#pragma once

#include <array>
#include <memory>

#include "core/shape.h"
#include "core/shape_args.h"
#include "core/shapes/mesh/mesh_data.h"

namespace pss {

// u_steps and v_steps at most this: 2^10 * 2^10 pieces (2M triangles), far beyond the 3 or 4
// POV-Ray recommends, low enough that `u_steps 1e9` is refused before it allocates.
inline constexpr int kMaxPatchSteps = 10;

struct BicubicPatchSpec {
  // Point_1 ... Point_16 in the scene's order: points[4 * i + j] is row i (the patch's u
  // parameter, POV-Ray's first index) and column j (v).
  std::array<Vec3, 16> points{};
  int u_steps = 0, v_steps = 0;
  double flatness = 0;
  // POV-Ray transforms the control points and then subdivides, so flatness is a distance in
  // world space: the linear part of the object's transform (translation changes nothing).
  Eigen::Matrix3d world = Eigen::Matrix3d::Identity();
  // uv_vectors: the texture uv of the corners (u, v) = (0, 0), (1, 0), (1, 1), (0, 1) of
  // POV-Ray's uv square, whose first axis is the patch's v and second its u.
  std::array<Eigen::Vector2d, 4> uv_corners{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1),
                                            Eigen::Vector2d(0, 1)};
};

// The patch's triangles: vertex normals the patch's own, vertex uvs POV-Ray's uv square
// (before uv_vectors). Throws ShapeError on steps out of range.
std::shared_ptr<MeshData> tessellate_bicubic_patch(const BicubicPatchSpec& spec);

// The point and the unit normal (POV-Ray's: cross(dP/du, dP/dv), <1, 0, 0> where that vanishes)
// of the patch at (u, v).
void bicubic_patch_point(const std::array<Vec3, 16>& points, double u, double v, Vec3& p, Vec3& n);

std::unique_ptr<Shape> make_bicubic_patch(const BicubicPatchSpec& spec);
// From the scene: the keywords and then uv_vectors' 4 corners (when given) and the 16 points as
// the Values list.
std::unique_ptr<Shape> make_bicubic_patch(const ShapeArgs& args);

}  // namespace pss
