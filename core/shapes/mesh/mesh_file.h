// Meshes read from files: `mesh { "file" }` in a scene. The format comes from the extension:
// .ply (ASCII or binary; vertex x y z, optional nx ny nz and u v / s t, face vertex_indices
// polygons fan-triangulated), .obj (tinyobjloader: positions, normals, texture coordinates,
// polygons triangulated; materials ignored), .gltf / .glb (tinygltf: the TRIANGLES primitives
// of the default scene's nodes, node transforms applied, POSITION / NORMAL / TEXCOORD_0).
// Throws ShapeError "path: what is wrong" on anything malformed or hostile (truncated files,
// indices out of range, non-finite values, counts beyond kMaxMeshElements).
#pragma once

#include <memory>
#include <string>

#include "core/shapes/mesh/mesh_data.h"

namespace pss {

std::shared_ptr<MeshData> read_mesh_file(const std::string& path);

namespace detail {
std::shared_ptr<MeshData> read_mesh_ply(const std::string& path);   // mesh_file_ply.cpp
std::shared_ptr<MeshData> read_mesh_obj(const std::string& path);   // mesh_file_obj.cpp
std::shared_ptr<MeshData> read_mesh_gltf(const std::string& path);  // mesh_file_gltf.cpp
}  // namespace detail

}  // namespace pss
