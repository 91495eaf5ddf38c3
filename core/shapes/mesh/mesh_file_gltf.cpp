// glTF 2.0 meshes (.gltf, .glb) through tinygltf: the TRIANGLES primitives of the nodes of the
// default scene, each placed by its node's transform. The file's external buffers are
// confined as core/pointcloud/gltf_input.h describes (the point-cloud loader's rules).
#include <cctype>
#include <cstring>
#include <filesystem>

#include <tiny_gltf.h>  // Debian's compiled libtinygltf: no TINYGLTF_IMPLEMENTATION here

#include "core/pointcloud/gltf_input.h"
#include "core/pointcloud/gltf_node.h"
#include "core/pointcloud/point_cloud.h"
#include "core/shape_args.h"
#include "core/shapes/mesh/mesh_file.h"

namespace pss::detail {

namespace {

struct GltfMeshReader {
  const tinygltf::Model& model;
  const std::string& path;
  MeshData& mesh;
  std::size_t visits = 0;

  [[noreturn]] void fail(const std::string& what) const { throw ShapeError(path + ": " + what); }

  // The bytes of accessor `index`'s elements, each checked to lie in its buffer.
  template <class Fn>
  void read(int index, int type, const char* what, Fn&& fn) const {
    const std::string where = std::string("accessor ") + std::to_string(index) + " (" + what + "): ";
    if (index < 0 || std::size_t(index) >= model.accessors.size()) fail(where + "does not exist");
    const tinygltf::Accessor& acc = model.accessors[std::size_t(index)];
    if (acc.sparse.isSparse) fail(where + "sparse accessors are not supported");
    if (acc.type != type) fail(where + "has the wrong type");
    if (acc.bufferView < 0 || std::size_t(acc.bufferView) >= model.bufferViews.size()) fail(where + "has no buffer view");
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(acc.bufferView)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size()) fail(where + "refers to a missing buffer");
    const std::vector<unsigned char>& data = model.buffers[std::size_t(view.buffer)].data;
    const int size = tinygltf::GetComponentSizeInBytes(std::uint32_t(acc.componentType));
    const int comps = tinygltf::GetNumComponentsInType(std::uint32_t(acc.type));
    if (size <= 0 || comps <= 0) fail(where + "has an unknown component type");
    const int stride = acc.ByteStride(view);
    const std::size_t element = std::size_t(size * comps);
    if (stride < int(element)) fail(where + "invalid byteStride");
    if (acc.count == 0) return;
    if (acc.count > std::size_t(kMaxMeshElements) * 3) fail(where + "claims " + std::to_string(acc.count) + " elements (at most " + std::to_string(3 * kMaxMeshElements) + ")");
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset ||
        acc.byteOffset > view.byteLength || element > view.byteLength - acc.byteOffset ||
        acc.count - 1 > (view.byteLength - acc.byteOffset - element) / std::size_t(stride))
      fail(where + "runs past the end of its buffer");
    const unsigned char* first = data.data() + view.byteOffset + acc.byteOffset;
    for (std::size_t i = 0; i < acc.count; ++i) fn(first + i * std::size_t(stride), acc.componentType);
  }

  std::vector<Vec3> vec3s(int index, const char* what) const {
    std::vector<Vec3> out;
    read(index, TINYGLTF_TYPE_VEC3, what, [&](const unsigned char* p, int ct) {
      if (ct != TINYGLTF_COMPONENT_TYPE_FLOAT) fail(std::string(what) + ": only float components are supported");
      float v[3];
      std::memcpy(v, p, sizeof v);
      out.emplace_back(v[0], v[1], v[2]);
    });
    return out;
  }

  void add_primitive(const tinygltf::Primitive& prim, const Mat4& world);
  void visit(int index, const Mat4& parent, int depth);
};

void GltfMeshReader::add_primitive(const tinygltf::Primitive& prim, const Mat4& world) {
  if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) return;  // points and lines have no surface
  const auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) return;
  const std::size_t base = mesh.vertices.size();
  const std::vector<Vec3> p = vec3s(pos->second, "POSITION");
  if (p.size() > std::size_t(kMaxMeshElements) - base) fail("more than " + std::to_string(kMaxMeshElements) + " vertices");
  const Mat3 normal_matrix = world.topLeftCorner<3, 3>().inverse().transpose();
  for (const Vec3& v : p) mesh.vertices.push_back((world * v.homogeneous()).head<3>());
  bool normals = false;
  if (const auto n = prim.attributes.find("NORMAL"); n != prim.attributes.end()) {
    const std::vector<Vec3> nv = vec3s(n->second, "NORMAL");
    if (nv.size() != p.size()) fail("NORMAL and POSITION counts differ");
    mesh.normals.resize(base);  // normals stay aligned with vertices (zero for primitives without)
    for (const Vec3& v : nv) mesh.normals.push_back(normal_matrix * v);
    normals = true;
  }
  std::vector<std::size_t> idx;
  if (prim.indices >= 0) {
    read(prim.indices, TINYGLTF_TYPE_SCALAR, "indices", [&](const unsigned char* b, int ct) {
      if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) idx.push_back(*b);
      else if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) { std::uint16_t v; std::memcpy(&v, b, 2); idx.push_back(v); }
      else if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) { std::uint32_t v; std::memcpy(&v, b, 4); idx.push_back(v); }
      else fail("indices: component type " + std::to_string(ct) + " is not an unsigned integer");
    });
  } else {
    for (std::size_t i = 0; i < p.size(); ++i) idx.push_back(i);
  }
  if (idx.size() % 3 != 0) fail("a TRIANGLES primitive has " + std::to_string(idx.size()) + " indices (not a multiple of 3)");
  for (std::size_t i = 0; i < idx.size(); i += 3) {
    MeshTriangle t;
    for (int k = 0; k < 3; ++k) {
      if (idx[i + size_t(k)] >= p.size()) fail("index " + std::to_string(idx[i + size_t(k)]) + " out of range (" + std::to_string(p.size()) + " vertices)");
      t.v[size_t(k)] = int(base + idx[i + size_t(k)]);
    }
    if (normals) t.n = t.v;
    if (static_cast<long long>(mesh.triangles.size()) >= kMaxMeshElements) fail("more than " + std::to_string(kMaxMeshElements) + " triangles");
    mesh.triangles.push_back(t);
  }
}

void GltfMeshReader::visit(int index, const Mat4& parent, int depth) {
  if (index < 0 || std::size_t(index) >= model.nodes.size()) fail("node index out of range");
  if (depth > 64) fail("node hierarchy deeper than 64 (a cycle?)");
  if (++visits > 1'000'000) fail("more than 1000000 node instances (instanced too often?)");
  const tinygltf::Node& node = model.nodes[std::size_t(index)];
  const Mat4 world = parent * gltf_node_matrix(node);
  if (node.mesh >= 0) {
    if (std::size_t(node.mesh) >= model.meshes.size()) fail("mesh index out of range");
    for (const tinygltf::Primitive& prim : model.meshes[std::size_t(node.mesh)].primitives) add_primitive(prim, world);
  }
  for (int child : node.children) visit(child, world, depth + 1);
}

bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }

}  // namespace

std::shared_ptr<MeshData> read_mesh_gltf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  const bool binary = ext == ".glb";
  try {
    check_gltf_nesting(path, binary);
  } catch (const PointCloudError& e) {
    throw ShapeError(e.what());
  }
  GltfFolder folder{std::filesystem::path(path).parent_path().string()};
  tinygltf::FsCallbacks fs{};
  fs.FileExists = [](const std::string& p, void* user) { return gltf_file_allowed(p, *static_cast<const GltfFolder*>(user)); };
  fs.ExpandFilePath = [](const std::string& p, void*) { return p; };
  fs.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err, const std::string& p, void* user) {
    return gltf_read_file(out, err, p, *static_cast<const GltfFolder*>(user));
  };
  fs.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is not allowed\n";
    return false;
  };
  fs.user_data = &folder;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  loader.SetFsCallbacks(fs);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path) : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw ShapeError(path + ": cannot read glTF" + (err.empty() ? std::string() : ": " + err));
  }
  if (model.scenes.empty()) throw ShapeError(path + ": glTF file has no scene");
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (std::size_t(scene) >= model.scenes.size()) throw ShapeError(path + ": default scene out of range");
  auto mesh = std::make_shared<MeshData>();
  GltfMeshReader reader{model, path, *mesh};
  for (int root : model.scenes[std::size_t(scene)].nodes) reader.visit(root, Mat4::Identity(), 0);
  if (mesh->normals.size() != mesh->vertices.size()) mesh->normals.resize(mesh->vertices.size(), Vec3::Zero());
  return mesh;
}

}  // namespace pss::detail
