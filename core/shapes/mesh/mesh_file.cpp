#include "core/shapes/mesh/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/shape_args.h"

namespace pss {

std::shared_ptr<MeshData> read_mesh_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  std::shared_ptr<MeshData> mesh;
  if (ext == ".ply") mesh = detail::read_mesh_ply(path);
  else if (ext == ".obj") mesh = detail::read_mesh_obj(path);
  else if (ext == ".gltf" || ext == ".glb") mesh = detail::read_mesh_gltf(path);
  else throw ShapeError(path + ": unknown mesh file type '" + ext + "' (use .ply, .obj, .gltf or .glb)");
  if (mesh->triangles.empty()) throw ShapeError(path + ": the file holds no triangles");
  const std::string problem = check_mesh(*mesh);
  if (!problem.empty()) throw ShapeError(path + ": " + problem);
  mesh->vertices.shrink_to_fit(), mesh->normals.shrink_to_fit(), mesh->uvs.shrink_to_fit(), mesh->triangles.shrink_to_fit();
  return mesh;
}

}  // namespace pss
