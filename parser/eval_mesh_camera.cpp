// mesh_camera { rays_per_pixel distribution [max_distance] mesh { } | mesh2 { } ... [smooth] }
// with POV-Ray 3.7's rules and messages of its own for what POV-Ray refuses.
#include <cmath>
#include <sstream>

#include "core/cameras/mesh_camera.h"
#include "parser/evaluator.h"
#include "parser/grammar.h"

namespace pss {

namespace {

// A whole number in [lo, hi] or an error naming `what`.
int whole_number(double v, int lo, int hi, const FileLoc& at, const std::string& what) {
  if (!(v >= lo && v <= hi) || v != std::floor(v)) {
    std::ostringstream s;
    s << "mesh_camera: " << what << " must be a whole number from " << lo << " to " << hi << ", found " << v;
    throw_error(at, s.str());
  }
  return static_cast<int>(v);
}

// distribution 3 reads the first mesh's uv coordinates; every face needs them.
void require_uvs(const MeshData& m, const FileLoc& at) {
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    if (m.triangles[i].uv[0] < 0)
      throw_error(at, "mesh_camera: distribution type 3 maps pixels through the mesh's uv coordinates, and face " +
                          std::to_string(i) + " has none (give uv_vectors)");
}

}  // namespace

std::shared_ptr<const MeshCamera> Evaluator::eval_mesh_camera(const Block& b) {
  std::vector<std::pair<double, FileLoc>> numbers;
  std::vector<MeshCamera::Mesh> meshes;
  std::vector<FileLoc> mesh_locs;
  bool smooth = false;
  walk(b.items, [&](const Item& it) {
    if (it.kind == ItemKind::Expr) {
      if (!meshes.empty() || smooth) throw_error(it.loc, "mesh_camera: its numbers come before its meshes");
      if (numbers.size() == 3)
        throw_error(it.loc, "mesh_camera takes at most 3 numbers (rays per pixel, distribution type, max distance)");
      numbers.emplace_back(eval_float(*it.args[0]), it.loc);
    } else if (it.kind == ItemKind::Block && (it.word == "mesh" || it.word == "mesh2")) {
      if (smooth) throw_error(it.loc, "mesh_camera: 'smooth' comes after the meshes");
      const std::shared_ptr<const ObjectDesc> d = eval_object(*it.block);
      meshes.push_back({d->args->mesh, d->xf});
      mesh_locs.push_back(it.loc);
    } else if (it.kind == ItemKind::Block && is_object_keyword(it.word)) {
      throw_error(it.loc, "mesh_camera takes only mesh and mesh2 objects, found '" + it.word + "'");
    } else if (it.word == "smooth") {
      smooth = true;
    } else {
      not_allowed(it, "mesh_camera");
    }
  });
  if (numbers.size() < 2)
    throw_error(numbers.empty() ? b.loc : numbers[0].second,
                "mesh_camera needs its rays per pixel and its distribution type (0 to 3) first");
  const int rays = whole_number(numbers[0].first, 1, MeshCamera::kMaxRaysPerPixel, numbers[0].second, "rays per pixel");
  const auto dist = static_cast<MeshCamera::Distribution>(whole_number(numbers[1].first, 0, 3, numbers[1].second, "the distribution type"));
  const double max_distance = numbers.size() > 2 ? require_finite(numbers[2].first, numbers[2].second, "mesh_camera max distance") : 0.0;
  const int type = static_cast<int>(dist);
  if ((dist == MeshCamera::Distribution::SideBySide || dist == MeshCamera::Distribution::UvMap) && rays != 1)
    throw_error(numbers[0].second, "mesh_camera: distribution type " + std::to_string(type) + " takes 1 ray per pixel, found " + std::to_string(rays));
  if (meshes.empty()) throw_error(b.loc, "mesh_camera needs a mesh or mesh2 after its numbers");
  if (dist == MeshCamera::Distribution::PerRay && rays > int(meshes.size()))
    throw_error(numbers[0].second, "mesh_camera: distribution type 0 gives ray k of a pixel to mesh k, so " +
                                       std::to_string(rays) + " rays per pixel need " + std::to_string(rays) +
                                       " meshes, found " + std::to_string(meshes.size()));
  if (smooth && dist != MeshCamera::Distribution::UvMap)
    throw_error(b.loc, "mesh_camera: 'smooth' works only with distribution type 3, found " + std::to_string(type));
  if (dist == MeshCamera::Distribution::UvMap) {
    if (meshes.size() > 1) warn(mesh_locs[1], "mesh_camera: distribution type 3 uses only its first mesh");
    require_uvs(*meshes[0].data, mesh_locs[0]);
  }
  return std::make_shared<MeshCamera>(rays, dist, max_distance, smooth, std::move(meshes));
}

}  // namespace pss
