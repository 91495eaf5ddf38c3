// Format dispatch and the repairs every loaded cloud goes through (see load.h).
#include "core/pointcloud/load.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <unordered_map>

#include "core/pointcloud/loaders.h"

namespace pss {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

void check_readable(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw PointCloudError(path + ": file not found");
  if (!std::filesystem::is_regular_file(status)) throw PointCloudError(path + ": not a regular file");
  if (std::filesystem::file_size(path, ec) == 0 && !ec) throw PointCloudError(path + ": empty file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw PointCloudError(path + ": cannot open file for reading");
}

// Exact position key: the bit patterns of the coordinates, with -0 folded into +0 so that
// positions that compare equal also hash equal.
struct PositionKey {
  std::uint64_t bits[3];
  bool operator==(const PositionKey& o) const { return std::equal(bits, bits + 3, o.bits); }
};
struct PositionKeyHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::uint64_t b : k.bits) h = (h ^ b) * 0xff51afd7ed558ccdull, h ^= h >> 32;
    return std::size_t(h);
  }
};
PositionKey key_of(const Vec3& p) {
  PositionKey k;
  for (int a = 0; a < 3; ++a) {
    const double v = p[a] + 0.0;  // -0.0 + 0.0 == +0.0
    std::memcpy(&k.bits[a], &v, sizeof v);
  }
  return k;
}

std::string plural(std::size_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

}  // namespace

std::string printable_message(const std::string& message) {
  std::string out;
  for (const char ch : message) {
    const auto c = static_cast<unsigned char>(ch);
    if (out.size() >= kMaxErrorMessage) return out + "...";
    if (c < 0x20 || c == 0x7f) {
      const char* hex = "0123456789abcdef";
      out += {'\\', 'x', hex[c >> 4], hex[c & 15]};
    } else {
      out += ch;
    }
  }
  return out;
}

void repair_point_cloud(PointCloud& cloud, const std::string& name, std::vector<std::string>& warnings) {
  const bool with_normals = cloud.has_normals();
  if (with_normals && cloud.normals.size() != cloud.points.size())
    throw PointCloudError(name + ": " + std::to_string(cloud.normals.size()) + " normals for " +
                          std::to_string(cloud.points.size()) + " points");

  // One pass drops non-finite and far-off points and merges duplicates, compacting in place
  // (stable).
  std::unordered_map<PositionKey, std::size_t, PositionKeyHash> seen;
  seen.reserve(cloud.points.size());
  std::size_t non_finite = 0, far_off = 0, duplicates = 0, out = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Vec3 p = cloud.points[i];
    if (!p.allFinite()) {
      ++non_finite;
      continue;
    }
    if (p.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      ++far_off;
      continue;
    }
    if (!seen.emplace(key_of(p), out).second) {
      ++duplicates;
      continue;
    }
    cloud.points[out] = p;
    if (with_normals) cloud.normals[out] = cloud.normals[i];
    ++out;
  }
  cloud.points.resize(out);
  if (with_normals) cloud.normals.resize(out);
  if (non_finite > 0) warnings.push_back("dropped " + plural(non_finite, "point") + " with non-finite coordinates");
  if (far_off > 0)
    warnings.push_back("dropped " + plural(far_off, "point") + " with a coordinate beyond 1e15 in magnitude");
  if (duplicates > 0) warnings.push_back("merged " + plural(duplicates, "duplicate point"));

  if (with_normals) {
    // A single unusable normal means the writer had no real normals for some points; a partly
    // valid set would leave holes, so the whole set goes and normals get estimated instead.
    const auto bad = std::count_if(cloud.normals.begin(), cloud.normals.end(), [](const Vec3& n) {
      return !n.allFinite() || n.squaredNorm() == 0.0 || !std::isfinite(n.squaredNorm());
    });
    if (bad > 0) {
      cloud.normals.clear();
      warnings.push_back("dropped the normals: " + std::to_string(bad) + (bad == 1 ? " is" : " are") +
                         " zero or non-finite");
    } else {
      for (Vec3& n : cloud.normals) n.normalize();
    }
  }

  if (cloud.points.size() < kMinSurfacePoints) {
    // The warnings are lost with the exception, so say here where the points went.
    const std::size_t dropped = non_finite + far_off;
    throw PointCloudError(name + ": needs at least " + std::to_string(kMinSurfacePoints) +
                          " points for a surface fit, has " + std::to_string(cloud.points.size()) +
                          (dropped > 0 ? " (after dropping " + plural(dropped, "unusable point") + ")" : "") +
                          (duplicates > 0 ? " (after merging " + plural(duplicates, "duplicate") + ")" : ""));
  }
}

PointCloud load_point_cloud(const std::string& path, std::vector<std::string>& warnings) {
  const std::string ext = lower_extension(path);
  PointCloud (*reader)(const std::string&) = nullptr;
  if (ext == ".ply")
    reader = detail::read_ply;
  else if (ext == ".pcd")
    reader = detail::read_pcd;
  else if (ext == ".xyz" || ext == ".txt")
    reader = detail::read_xyz;
  else if (ext == ".gltf" || ext == ".glb")
    reader = detail::read_gltf;
  else
    throw PointCloudError(path + ": " + (ext.empty() ? "no file extension" : "unknown point cloud format '" + ext + "'") +
                          " (expected .ply, .pcd, .xyz, .txt, .gltf or .glb)");
  check_readable(path);
  PointCloud cloud;
  try {
    cloud = reader(path);
  } catch (const std::bad_alloc&) {
    // The size checks catch headers that lie; this is the last resort (e.g. compressed PCD),
    // so the user learns which file, not just "std::bad_alloc".
    throw PointCloudError(path + ": out of memory reading the file (does its header declare more points than it holds?)");
  }
  if (cloud.points.empty()) throw PointCloudError(path + ": no points in file");
  repair_point_cloud(cloud, path, warnings);
  return cloud;
}

}  // namespace pss
