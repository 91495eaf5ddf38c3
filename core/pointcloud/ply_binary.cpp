// PCL's PLY reader parses a binary body value by value through callbacks: on a million points
// that is two thirds of the loading (1.58 G of 2.33 G instructions, callgrind) and a third of
// the whole point-set setup. The common binary layout needs none of that: each vertex is a
// fixed-size record at a known offset, read here in blocks and converted field by field.
#include "core/pointcloud/ply_binary.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

namespace pss::detail {

namespace {

// Where one property lies in a vertex record and how to read it.
struct FieldReader {
  std::size_t offset = 0;
  std::size_t bytes = 0;
  bool is_float = false, is_signed = false;

  double read(const unsigned char* record, bool swap) const {
    unsigned char b[8];
    std::memcpy(b, record + offset, bytes);
    if (swap) std::reverse(b, b + bytes);
    auto as = [&b]<typename T>(T) {
      T v;
      std::memcpy(&v, b, sizeof v);
      return double(v);
    };
    if (is_float) return bytes == 4 ? as(float{}) : as(double{});
    switch (bytes) {
      case 1: return is_signed ? as(std::int8_t{}) : as(std::uint8_t{});
      case 2: return is_signed ? as(std::int16_t{}) : as(std::uint16_t{});
      default: return is_signed ? as(std::int32_t{}) : as(std::uint32_t{});
    }
  }
};

bool find_field(const PlyElement& vertex, std::initializer_list<const char*> names, FieldReader& out) {
  std::size_t offset = 0;
  for (const PlyProperty& p : vertex.properties) {
    const std::size_t bytes = ply_scalar_bytes(p.type);
    for (const char* name : names)
      if (p.name == name) {
        out.offset = offset;
        out.bytes = bytes;
        out.is_float = p.type == "float" || p.type == "float32" || p.type == "double" || p.type == "float64";
        out.is_signed = p.type == "char" || p.type == "int8" || p.type == "short" || p.type == "int16" ||
                        p.type == "int" || p.type == "int32";
        return true;
      }
    offset += bytes;
  }
  return false;
}

// Byte offset of the vertex records from the start of the body; false when an element before
// them has lists (variable-size records).
bool vertex_offset(const PlyHeader& header, std::size_t& offset) {
  offset = 0;
  for (const PlyElement& e : header.elements) {
    if (e.name == "vertex") return true;
    if (e.has_lists) return false;
    offset += e.count * e.min_bytes;  // bounded by the file size: truncation was checked
  }
  return false;
}

}  // namespace

bool read_ply_binary_vertices(const std::string& path, const PlyHeader& header, PointCloud& out) {
  const PlyElement* vertex = header.vertex();
  std::size_t offset = 0;
  if (header.ascii || !vertex || vertex->has_lists || !vertex_offset(header, offset)) return false;
  FieldReader xyz[3], nrm[3];
  if (!find_field(*vertex, {"x"}, xyz[0]) || !find_field(*vertex, {"y"}, xyz[1]) || !find_field(*vertex, {"z"}, xyz[2]))
    throw PointCloudError(path + ": no x, y, z point fields");
  const bool with_normals = find_field(*vertex, {"nx", "normal_x"}, nrm[0]) &&
                            find_field(*vertex, {"ny", "normal_y"}, nrm[1]) &&
                            find_field(*vertex, {"nz", "normal_z"}, nrm[2]);
  std::ifstream in(path, std::ios::binary);
  in.seekg(std::streamoff(header.header_bytes + offset));
  if (!in) throw PointCloudError(path + ": cannot read the file");

  const std::size_t record = vertex->min_bytes, n = vertex->count;
  const std::size_t block = std::max<std::size_t>(1, (std::size_t(1) << 20) / record);  // ~1 MB at a time
  std::vector<unsigned char> buf(std::min(n, block) * record);
  PointCloud cloud;
  cloud.points.reserve(n);
  if (with_normals) cloud.normals.reserve(n);
  const bool swap = header.big_endian != (std::endian::native == std::endian::big);
  for (std::size_t done = 0; done < n;) {
    const std::size_t count = std::min(block, n - done);
    in.read(reinterpret_cast<char*>(buf.data()), std::streamsize(count * record));
    if (std::size_t(in.gcount()) != count * record)
      throw PointCloudError(path + ": truncated file: header declares " + std::to_string(n) + " vertices, read " +
                            std::to_string(done + std::size_t(in.gcount()) / record));
    for (std::size_t i = 0; i < count; ++i) {
      const unsigned char* r = buf.data() + i * record;
      cloud.points.emplace_back(xyz[0].read(r, swap), xyz[1].read(r, swap), xyz[2].read(r, swap));
      if (with_normals) cloud.normals.emplace_back(nrm[0].read(r, swap), nrm[1].read(r, swap), nrm[2].read(r, swap));
    }
    done += count;
  }
  out = std::move(cloud);
  return true;
}

}  // namespace pss::detail
