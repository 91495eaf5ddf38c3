// PLY meshes: the header through core/pointcloud's strict parser (which bounds every count
// by the file's size), then the body read here, ASCII or binary of either byte order.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/pointcloud/ply_header.h"
#include "core/pointcloud/point_cloud.h"
#include "core/shape_args.h"
#include "core/shapes/mesh/mesh_file.h"

namespace pss::detail {

namespace {

// Reads the values of a PLY body one scalar at a time, ASCII or binary.
class PlyBody {
 public:
  PlyBody(const std::string& path, const PlyHeader& h) : path_(path), ascii_(h.ascii), swap_(h.big_endian) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(h.header_bytes));
    data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  double next(const std::string& type, const std::string& what) {
    return ascii_ ? next_text(what) : next_binary(type, what);
  }

 private:
  std::string path_;
  bool ascii_, swap_;
  std::string data_;
  std::size_t pos_ = 0;

  [[noreturn]] void truncated(const std::string& what) const {
    throw ShapeError(path_ + ": truncated file: it ends in " + what);
  }

  double next_text(const std::string& what) {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    if (pos_ >= data_.size()) truncated(what);
    const char* start = data_.c_str() + pos_;
    char* end = nullptr;
    const double v = std::strtod(start, &end);
    if (end == start)
      throw ShapeError(path_ + ": " + what + ": '" + std::string(start, std::min<std::size_t>(20, std::strcspn(start, " \t\r\n"))) + "' is not a number");
    pos_ += std::size_t(end - start);
    return v;
  }

  double next_binary(const std::string& type, const std::string& what) {
    const std::size_t n = ply_scalar_bytes(type);
    if (pos_ + n > data_.size()) truncated(what);
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    if (swap_) std::reverse(b, b + n);
    auto as = [&](auto v) {
      std::memcpy(&v, b, sizeof v);
      return double(v);
    };
    if (type == "char" || type == "int8") return as(std::int8_t{});
    if (type == "uchar" || type == "uint8") return as(std::uint8_t{});
    if (type == "short" || type == "int16") return as(std::int16_t{});
    if (type == "ushort" || type == "uint16") return as(std::uint16_t{});
    if (type == "int" || type == "int32") return as(std::int32_t{});
    if (type == "uint" || type == "uint32") return as(std::uint32_t{});
    if (type == "float" || type == "float32") return as(float{});
    return as(double{});
  }
};

int property_index(const PlyElement& e, std::initializer_list<const char*> names) {
  for (std::size_t i = 0; i < e.properties.size(); ++i)
    for (const char* n : names)
      if (e.properties[i].name == n) return int(i);
  return -1;
}

void read_vertices(PlyBody& body, const PlyElement& e, MeshData& m, const std::string& path) {
  const int ix = property_index(e, {"x"}), iy = property_index(e, {"y"}), iz = property_index(e, {"z"});
  if (ix < 0 || iy < 0 || iz < 0) throw ShapeError(path + ": the vertex element has no x, y and z");
  const int inx = property_index(e, {"nx"}), iny = property_index(e, {"ny"}), inz = property_index(e, {"nz"});
  const int iu = property_index(e, {"u", "s", "texture_u"}), iv = property_index(e, {"v", "t", "texture_v"});
  const bool normals = inx >= 0 && iny >= 0 && inz >= 0, uvs = iu >= 0 && iv >= 0;
  std::vector<double> row(e.properties.size());
  for (std::size_t r = 0; r < e.count; ++r) {
    const std::string what = "vertex " + std::to_string(r);
    for (std::size_t p = 0; p < row.size(); ++p) row[p] = body.next(e.properties[p].type, what);
    m.vertices.emplace_back(row[size_t(ix)], row[size_t(iy)], row[size_t(iz)]);
    if (normals) m.normals.emplace_back(row[size_t(inx)], row[size_t(iny)], row[size_t(inz)]);
    if (uvs) m.uvs.emplace_back(row[size_t(iu)], row[size_t(iv)]);
  }
}

// Any element but the vertices: a face element's vertex_indices (or vertex_index) lists are
// fan-triangulated; everything else is read past.
void read_element(PlyBody& body, const PlyElement& e, MeshData& m, const std::string& path) {
  const bool faces = e.name == "face";
  const int list = faces ? property_index(e, {"vertex_indices", "vertex_index"}) : -1;
  if (faces && (list < 0 || !e.properties[size_t(list)].list))
    throw ShapeError(path + ": the face element has no vertex_indices list");
  std::vector<int> idx;
  for (std::size_t r = 0; r < e.count; ++r) {
    const std::string what = e.name + " " + std::to_string(r);
    for (std::size_t p = 0; p < e.properties.size(); ++p) {
      const PlyProperty& prop = e.properties[p];
      if (!prop.list) {
        body.next(prop.type, what);
        continue;
      }
      const double n = body.next(prop.count_type, what);
      if (!(n >= 0 && n <= 1e6)) throw ShapeError(path + ": " + what + ": list of " + std::to_string(n) + " entries");
      idx.clear();
      for (std::size_t k = 0; k < std::size_t(n); ++k) {
        const double v = body.next(prop.type, what);
        idx.push_back(v >= -1 && v < 2147483647.0 ? int(v) : -1);
      }
      if (int(p) != list) continue;
      if (idx.size() < 3) throw ShapeError(path + ": " + what + " has " + std::to_string(idx.size()) + " vertices (at least 3)");
      for (std::size_t k = 1; k + 1 < idx.size(); ++k) {
        if (static_cast<long long>(m.triangles.size()) >= kMaxMeshElements)
          throw ShapeError(path + ": more than " + std::to_string(kMaxMeshElements) + " triangles");
        MeshTriangle t;
        t.v = {idx[0], idx[k], idx[k + 1]};
        m.triangles.push_back(t);
      }
    }
  }
}

}  // namespace

std::shared_ptr<MeshData> read_mesh_ply(const std::string& path) {
  PlyHeader h;
  try {
    h = read_ply_header(path);
    const std::string short_by = describe_ply_truncation(path, h);
    if (!short_by.empty()) throw ShapeError(path + ": " + short_by);
  } catch (const PointCloudError& e) {
    throw ShapeError(e.what());
  }
  auto m = std::make_shared<MeshData>();
  PlyBody body(path, h);
  for (const PlyElement& e : h.elements) {
    if (static_cast<long long>(e.count) > kMaxMeshElements)
      throw ShapeError(path + ": element '" + e.name + "' claims " + std::to_string(e.count) + " records (at most " +
                       std::to_string(kMaxMeshElements) + ")");
    if (e.name == "vertex") read_vertices(body, e, *m, path);
    else read_element(body, e, *m, path);
  }
  // Per-vertex normals and uvs: each corner's index is its vertex's.
  for (MeshTriangle& t : m->triangles) {
    if (m->normals.size() == m->vertices.size()) t.n = t.v;
    if (m->uvs.size() == m->vertices.size()) t.uv = t.v;
  }
  return m;
}

}  // namespace pss::detail
