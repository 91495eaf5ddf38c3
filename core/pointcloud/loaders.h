// Internal to core/pointcloud: one reader per file format. Each returns the raw contents
// (positions and normals exactly as stored, no repairs) or throws PointCloudError naming `path`.
// No library types here: PCL and tinygltf stay inside their .cpp files.
#pragma once

#include <string>

#include "core/pointcloud/point_cloud.h"

namespace pss::detail {

PointCloud read_ply(const std::string& path);   // load_ply_pcd.cpp
PointCloud read_pcd(const std::string& path);   // load_ply_pcd.cpp
PointCloud read_xyz(const std::string& path);   // load_xyz.cpp
PointCloud read_gltf(const std::string& path);  // load_gltf.cpp (.gltf and .glb)

}  // namespace pss::detail
