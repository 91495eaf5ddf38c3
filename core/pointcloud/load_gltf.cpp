// glTF 2.0 (.gltf with embedded or external buffers, .glb) through tinygltf: the vertices of
// every mesh primitive reachable from the default scene, in world coordinates.
#include <cctype>
#include <cstring>
#include <filesystem>

#include <tiny_gltf.h>  // Debian's compiled libtinygltf: no TINYGLTF_IMPLEMENTATION here

#include "core/pointcloud/gltf_input.h"
#include "core/pointcloud/gltf_node.h"
#include "core/pointcloud/loaders.h"

namespace pss::detail {

namespace {

// Reads a float VEC3 accessor, checking every offset against the buffer.
std::vector<Vec3> read_vec3(const tinygltf::Model& model, int index, const std::string& path, const char* what) {
  const std::string where = path + ": accessor " + std::to_string(index) + " (" + what + "): ";
  if (index < 0 || std::size_t(index) >= model.accessors.size()) throw PointCloudError(where + "does not exist");
  const tinygltf::Accessor& acc = model.accessors[std::size_t(index)];
  if (acc.sparse.isSparse) throw PointCloudError(where + "sparse accessors are not supported");
  if (acc.type != TINYGLTF_TYPE_VEC3) throw PointCloudError(where + "expected type VEC3");
  if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw PointCloudError(where + "component type " + std::to_string(acc.componentType) +
                          " is not supported (only 5126, float)");
  if (acc.bufferView < 0 || std::size_t(acc.bufferView) >= model.bufferViews.size())
    throw PointCloudError(where + "has no buffer view");
  const tinygltf::BufferView& view = model.bufferViews[std::size_t(acc.bufferView)];
  if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
    throw PointCloudError(where + "buffer view refers to a missing buffer");
  const std::vector<unsigned char>& data = model.buffers[std::size_t(view.buffer)].data;
  const int stride = acc.ByteStride(view);
  if (stride < int(3 * sizeof(float))) throw PointCloudError(where + "invalid byteStride");
  std::vector<Vec3> out;
  if (acc.count == 0) return out;
  // In this order, so that nothing overflows: the view inside its buffer, the accessor's
  // first element inside the view, then the count against what the rest of the view holds.
  const std::size_t step = std::size_t(stride), element = 3 * sizeof(float);
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset ||
      acc.byteOffset > view.byteLength || element > view.byteLength - acc.byteOffset ||
      acc.count - 1 > (view.byteLength - acc.byteOffset - element) / step)
    throw PointCloudError(where + "runs past the end of its buffer");
  const std::size_t first = view.byteOffset + acc.byteOffset;
  out.reserve(acc.count);
  for (std::size_t i = 0; i < acc.count; ++i) {
    float v[3];
    std::memcpy(v, data.data() + first + i * std::size_t(stride), sizeof v);
    out.emplace_back(v[0], v[1], v[2]);
  }
  return out;
}

// Instancing is not bounded by the file's size: ten nodes each listing the next ten times
// make 10^10 instances of one mesh from a few hundred bytes. Real scenes stay far below these.
constexpr std::size_t kMaxGltfPoints = 20'000'000;
constexpr std::size_t kMaxNodeVisits = 1'000'000;

struct Collector {
  const tinygltf::Model& model;
  const std::string& path;
  PointCloud cloud;
  bool any_without_normals = false;
  std::size_t visits = 0;

  void add_mesh(const tinygltf::Mesh& mesh, const Mat4& world) {
    const Mat3 linear = world.topLeftCorner<3, 3>();
    const Mat3 normal_matrix = linear.inverse().transpose();
    for (const tinygltf::Primitive& prim : mesh.primitives) {
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) continue;  // nothing to sample
      const std::vector<Vec3> p = read_vec3(model, pos->second, path, "POSITION");
      if (p.size() > kMaxGltfPoints - cloud.points.size())
        throw PointCloudError(path + ": the scene's meshes give more than " + std::to_string(kMaxGltfPoints) +
                              " points (instanced too often?)");
      std::vector<Vec3> n;
      if (const auto nrm = prim.attributes.find("NORMAL"); nrm != prim.attributes.end()) {
        n = read_vec3(model, nrm->second, path, "NORMAL");
        if (n.size() != p.size()) throw PointCloudError(path + ": NORMAL and POSITION counts differ");
      }
      for (std::size_t i = 0; i < p.size(); ++i) {
        cloud.points.push_back((world * p[i].homogeneous()).head<3>());
        // Zero when missing: the repairs then drop the whole normal set with a warning.
        Vec3 wn = n.empty() ? Vec3::Zero() : Vec3(normal_matrix * n[i]);
        if (wn.squaredNorm() > 0) wn.normalize();
        cloud.normals.push_back(wn);
      }
      if (n.empty()) any_without_normals = true;
    }
  }

  void visit(int index, const Mat4& parent, int depth) {
    if (index < 0 || std::size_t(index) >= model.nodes.size()) throw PointCloudError(path + ": node index out of range");
    if (depth > 64) throw PointCloudError(path + ": node hierarchy deeper than 64 (a cycle?)");
    if (++visits > kMaxNodeVisits)
      throw PointCloudError(path + ": more than " + std::to_string(kMaxNodeVisits) +
                            " node instances (instanced too often?)");
    const tinygltf::Node& node = model.nodes[std::size_t(index)];
    const Mat4 world = parent * gltf_node_matrix(node);
    if (node.mesh >= 0) {
      if (std::size_t(node.mesh) >= model.meshes.size()) throw PointCloudError(path + ": mesh index out of range");
      add_mesh(model.meshes[std::size_t(node.mesh)], world);
    }
    for (int child : node.children) visit(child, world, depth + 1);
  }
};

// No images are decoded: only the geometry is used (and stb_image is a wide attack surface).
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

// tinygltf's file access, confined as gltf_input.h describes.
tinygltf::FsCallbacks confined_files(const GltfFolder& folder) {
  tinygltf::FsCallbacks fs{};
  fs.FileExists = [](const std::string& p, void* user) {
    return gltf_file_allowed(p, *static_cast<const GltfFolder*>(user));
  };
  fs.ExpandFilePath = [](const std::string& p, void*) { return p; };
  fs.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err, const std::string& p, void* user) {
    return gltf_read_file(out, err, p, *static_cast<const GltfFolder*>(user));
  };
  fs.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is not allowed\n";
    return false;
  };
  fs.user_data = const_cast<GltfFolder*>(&folder);
  return fs;
}

}  // namespace

PointCloud read_gltf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  const bool binary = ext == ".glb";
  check_gltf_nesting(path, binary);
  // The glTF file itself is read through the same callbacks: its folder is where it is.
  const GltfFolder folder{std::filesystem::path(path).parent_path().string()};
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  loader.SetFsCallbacks(confined_files(folder));
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw PointCloudError(path + ": cannot read glTF" + (err.empty() ? std::string() : ": " + err));
  }
  if (model.scenes.empty()) throw PointCloudError(path + ": glTF file has no scene");
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (std::size_t(scene) >= model.scenes.size()) throw PointCloudError(path + ": default scene out of range");
  Collector collect{model, path, {}};
  for (int root : model.scenes[std::size_t(scene)].nodes) collect.visit(root, Mat4::Identity(), 0);
  if (collect.any_without_normals) {
    bool none = true;
    for (const Vec3& n : collect.cloud.normals) none = none && n.squaredNorm() == 0;
    if (none) collect.cloud.normals.clear();  // no primitive had normals: simply a cloud without
  }
  return std::move(collect.cloud);
}

}  // namespace pss::detail
