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

// `message` with control bytes shown as \xNN (a NUL from a hostile file would cut the message
// short, an escape sequence would reach the terminal) and cut to kMaxErrorMessage characters
// (a header "word" may be megabytes long).
std::string printable_message(const std::string& message);
inline constexpr std::size_t kMaxErrorMessage = 500;

// Thrown by loaders and normal estimation; the message names the file.
struct PointCloudError : std::runtime_error {
  explicit PointCloudError(const std::string& message) : std::runtime_error(printable_message(message)) {}
};

}  // namespace pss
