// PLY and PCD through PCL (the only TU of the loaders that includes PCL headers).
//
// Both formats are read into a pcl::PCLPointCloud2 (the untyped blob) and converted here field
// by field, so float, double and integer properties all work and no fromPCLPointCloud2 field
// matching (and its console noise about missing 'curvature') is involved.
//
// PCL trusts its headers (it allocates the declared point count before reading the body, and
// some layouts make it write outside a point), so ply_header.cpp and pcd_header.cpp check every
// header and its counts against the file first and refuse layouts PCL mishandles. PCL's own
// failures and a successful read's count and fields are still checked afterwards.
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <stdexcept>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include "core/pointcloud/loaders.h"
#include "core/pointcloud/pcd_header.h"
#include "core/pointcloud/ply_binary.h"
#include "core/pointcloud/ply_header.h"

namespace pss::detail {

namespace {

// PCL reports problems on stderr; we report them as exceptions, so silence it while reading.
class QuietPcl {
 public:
  QuietPcl() : saved_(pcl::console::getVerbosityLevel()) { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }
  ~QuietPcl() { pcl::console::setVerbosityLevel(saved_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL saved_;
};

const pcl::PCLPointField* find_field(const pcl::PCLPointCloud2& blob, std::initializer_list<const char*> names) {
  for (const char* name : names)
    for (const auto& f : blob.fields)
      if (f.name == name) return &f;
  return nullptr;
}

double read_value(const std::uint8_t* p, std::uint8_t type) {
  auto get = [p]<typename T>(T) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return double(v);
  };
  using F = pcl::PCLPointField;
  switch (type) {
    case F::INT8: return get(std::int8_t{});
    case F::UINT8: return get(std::uint8_t{});
    case F::INT16: return get(std::int16_t{});
    case F::UINT16: return get(std::uint16_t{});
    case F::INT32: return get(std::int32_t{});
    case F::UINT32: return get(std::uint32_t{});
    case F::INT64: return get(std::int64_t{});
    case F::UINT64: return get(std::uint64_t{});
    case F::FLOAT32: return get(float{});
    case F::FLOAT64: return get(double{});
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

std::size_t value_bytes(std::uint8_t type) {
  using F = pcl::PCLPointField;
  switch (type) {
    case F::INT8: case F::UINT8: return 1;
    case F::INT16: case F::UINT16: return 2;
    case F::INT32: case F::UINT32: case F::FLOAT32: return 4;
    case F::INT64: case F::UINT64: case F::FLOAT64: return 8;
    default: return 0;
  }
}

// The field must lie inside one point: the headers were checked, but this is what keeps the
// copy below inside the blob whatever PCL made of them.
void check_field(const pcl::PCLPointField& f, const pcl::PCLPointCloud2& blob, const std::string& path) {
  const std::size_t bytes = value_bytes(f.datatype);
  if (bytes == 0 || f.count == 0 || std::size_t(f.offset) + bytes > blob.point_step)
    throw PointCloudError(path + ": field '" + f.name + "' does not fit in a point of " +
                          std::to_string(blob.point_step) + " bytes");
}

PointCloud from_blob(const pcl::PCLPointCloud2& blob, const std::string& path) {
  const pcl::PCLPointField* xyz[3] = {find_field(blob, {"x"}), find_field(blob, {"y"}), find_field(blob, {"z"})};
  if (!xyz[0] || !xyz[1] || !xyz[2]) throw PointCloudError(path + ": no x, y, z point fields");
  const pcl::PCLPointField* nrm[3] = {find_field(blob, {"nx", "normal_x"}), find_field(blob, {"ny", "normal_y"}),
                                      find_field(blob, {"nz", "normal_z"})};
  const bool with_normals = nrm[0] && nrm[1] && nrm[2];
  for (const pcl::PCLPointField* f : xyz) check_field(*f, blob, path);
  if (with_normals)
    for (const pcl::PCLPointField* f : nrm) check_field(*f, blob, path);

  const std::size_t n = std::size_t(blob.width) * blob.height;
  if (std::size_t(blob.point_step) * n > blob.data.size())
    throw PointCloudError(path + ": truncated file (point data shorter than declared)");
  PointCloud cloud;
  cloud.points.reserve(n);
  if (with_normals) cloud.normals.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* base = blob.data.data() + i * blob.point_step;
    cloud.points.emplace_back(read_value(base + xyz[0]->offset, xyz[0]->datatype),
                              read_value(base + xyz[1]->offset, xyz[1]->datatype),
                              read_value(base + xyz[2]->offset, xyz[2]->datatype));
    if (with_normals)
      cloud.normals.emplace_back(read_value(base + nrm[0]->offset, nrm[0]->datatype),
                                 read_value(base + nrm[1]->offset, nrm[1]->datatype),
                                 read_value(base + nrm[2]->offset, nrm[2]->datatype));
  }
  return cloud;
}

// PCL reports most failures by return value, but some of its parsing throws (boost, the
// standard library): those become the file's error too. std::bad_alloc passes through to
// load_point_cloud, which names it.
template <typename Read>
int pcl_read(const std::string& path, Read read) {
  try {
    return read();
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw PointCloudError(path + ": cannot read the file: " + e.what());
  }
}

}  // namespace

PointCloud read_ply(const std::string& path) {
  const PlyHeader header = read_ply_header(path);
  const PlyElement* vertex = header.vertex();
  if (!vertex) throw PointCloudError(path + ": PLY file has no vertex element");
  // Before PCL, which allocates the declared count up front: a header claiming 4e9 vertices
  // in a 100-byte file must be a clear error, not std::bad_alloc (or gigabytes and seconds).
  if (const std::string truncation = describe_ply_truncation(path, header); !truncation.empty())
    throw PointCloudError(path + ": " + truncation);
  if (vertex->count == 0) return {};
  if (PointCloud direct; read_ply_binary_vertices(path, header, direct)) return direct;
  QuietPcl quiet;
  pcl::PCLPointCloud2 blob;
  pcl::PLYReader reader;
  if (pcl_read(path, [&] { return reader.read(path, blob); }) < 0) {
    const std::string truncation = describe_ply_truncation(path, header);
    throw PointCloudError(path + ": " + (truncation.empty() ? "malformed or truncated PLY file" : truncation));
  }
  const std::size_t got = std::size_t(blob.width) * blob.height;
  if (got != vertex->count)
    throw PointCloudError(path + ": truncated file: header declares " + std::to_string(vertex->count) +
                          " vertices, read " + std::to_string(got));
  return from_blob(blob, path);
}

PointCloud read_pcd(const std::string& path) {
  check_pcd_header(path);  // before PCL: its readHeader already allocates WIDTH * HEIGHT points
  QuietPcl quiet;
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 header;
  if (pcl_read(path, [&] { return reader.readHeader(path, header); }) < 0)
    throw PointCloudError(path + ": malformed PCD header");
  const std::size_t declared = std::size_t(header.width) * header.height;
  if (declared == 0) return {};
  pcl::PCLPointCloud2 blob;
  if (pcl_read(path, [&] { return reader.read(path, blob); }) < 0)
    throw PointCloudError(path + ": malformed or truncated PCD file");
  const std::size_t got = std::size_t(blob.width) * blob.height;
  if (got != declared)
    throw PointCloudError(path + ": truncated file: header declares " + std::to_string(declared) + " points, read " +
                          std::to_string(got));
  return from_blob(blob, path);
}

}  // namespace pss::detail
