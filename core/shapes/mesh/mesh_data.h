// A triangle mesh's data as the scene or a file gives it: shared vertex, normal and uv lists
// and triangles indexing them. Immutable once a shape is made of it, so copies of a declared
// mesh share one MeshData (and one BVH).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/math.h"

namespace pss {

struct MeshTriangle {
  std::array<int, 3> v{};              // into vertices
  std::array<int, 3> n{-1, -1, -1};    // into normals; -1: flat (no normals)
  std::array<int, 3> uv{-1, -1, -1};   // into uvs; -1: none
  int texture = -1;                    // into the mesh's texture list; -1: the object's texture
};

struct MeshData {
  std::vector<Vec3> vertices;
  std::vector<Vec3> normals;
  std::vector<Eigen::Vector2d> uvs;
  std::vector<MeshTriangle> triangles;
};

// The most triangles (and vertices) a mesh may hold: far above real scans (a million-triangle
// scan is 1e6), low enough that an absurd count in a file or a mesh2 is refused before it
// allocates gigabytes.
inline constexpr long long kMaxMeshElements = 50'000'000;

// Checks a mesh's indices, values and sizes; returns "" or what is wrong ("face 12: vertex
// index 40 out of range (30 vertices)").
std::string check_mesh(const MeshData& m);

}  // namespace pss
