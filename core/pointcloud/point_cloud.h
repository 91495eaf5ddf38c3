// A point cloud as loaded from a scan: positions and (optionally) oriented unit normals.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/math.h"

namespace pss {

struct PointCloud {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;  // empty, or one unit normal per point, oriented outward

  bool has_normals() const { return !normals.empty(); }
};

// Thrown by loaders and normal estimation; the message names the file.
struct PointCloudError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace pss
