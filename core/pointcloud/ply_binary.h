// Internal to core/pointcloud: binary PLY vertices read directly, without PCL.
#pragma once

#include <string>

#include "core/pointcloud/ply_header.h"
#include "core/pointcloud/point_cloud.h"

namespace pss::detail {

// The vertices of a binary PLY file whose vertex element follows only list-free elements (the
// usual layout: vertices first), so its records have a fixed size at a known offset. False,
// with `out` untouched, for any other layout (PCL reads those). The header must have passed
// read_ply_header and describe_ply_truncation. Throws PointCloudError on a read failure.
bool read_ply_binary_vertices(const std::string& path, const PlyHeader& header, PointCloud& out);

}  // namespace pss::detail
