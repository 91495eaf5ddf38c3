// Wavefront OBJ meshes through tinyobjloader. Materials (mtllib) are not read: a scene gives
// the mesh its textures, and an .mtl may name files anywhere.
#include <fstream>

#include <tiny_obj_loader.h>

#include "core/shape_args.h"
#include "core/shapes/mesh/mesh_file.h"

namespace pss::detail {

namespace {

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

// A corner's normal or uv index, or -1 when a corner of the face lacks it.
std::array<int, 3> corner_indices(const tinyobj::index_t* c, int tinyobj::index_t::*field) {
  std::array<int, 3> out{c[0].*field, c[1].*field, c[2].*field};
  if (out[0] < 0 || out[1] < 0 || out[2] < 0) return {-1, -1, -1};
  return out;
}

}  // namespace

std::shared_ptr<MeshData> read_mesh_obj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ShapeError(path + ": cannot open the file");
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, true))
    throw ShapeError(path + ": cannot read OBJ" + (err.empty() ? std::string() : ": " + trimmed(err)));
  auto m = std::make_shared<MeshData>();
  for (std::size_t i = 0; i + 2 < attrib.vertices.size(); i += 3)
    m->vertices.emplace_back(attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]);
  for (std::size_t i = 0; i + 2 < attrib.normals.size(); i += 3)
    m->normals.emplace_back(attrib.normals[i], attrib.normals[i + 1], attrib.normals[i + 2]);
  for (std::size_t i = 0; i + 1 < attrib.texcoords.size(); i += 2)
    m->uvs.emplace_back(attrib.texcoords[i], attrib.texcoords[i + 1]);
  for (const tinyobj::shape_t& s : shapes) {
    const std::vector<tinyobj::index_t>& idx = s.mesh.indices;
    std::size_t at = 0;
    for (unsigned char n : s.mesh.num_face_vertices) {
      if (n != 3 || at + 3 > idx.size()) throw ShapeError(path + ": a face of '" + s.name + "' is not a triangle");
      MeshTriangle t;
      t.v = corner_indices(&idx[at], &tinyobj::index_t::vertex_index);
      if (t.v[0] < 0) t.v = {idx[at].vertex_index, idx[at + 1].vertex_index, idx[at + 2].vertex_index};
      t.n = corner_indices(&idx[at], &tinyobj::index_t::normal_index);
      t.uv = corner_indices(&idx[at], &tinyobj::index_t::texcoord_index);
      m->triangles.push_back(t);
      at += 3;
    }
  }
  return m;
}

}  // namespace pss::detail
