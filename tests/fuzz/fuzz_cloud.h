// Shared body of the point-cloud fuzz targets (fuzz_ply, fuzz_pcd, fuzz_xyz, fuzz_gltf): the
// loaders read files, so the input is written to one temporary file per process, named with
// the format's extension, and loaded as a scene's point_set would load it. A loader error
// (PointCloudError) is the expected answer to most inputs; anything else escaping, a crash,
// a sanitizer report, a hang or a memory blow-up is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/pointcloud/load.h"
#include "core/pointcloud/normals.h"

namespace pss::fuzz {

// /dev/shm when there is one: libFuzzer runs thousands of inputs a second.
inline std::string temporary_path(const char* extension) {
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm")
                                                                                 : std::filesystem::temp_directory_path();
  return (dir / ("pssray_fuzz_" + std::to_string(getpid()) + extension)).string();
}

// Normal estimation is cheap for small clouds and runs on whatever the loader accepted.
constexpr std::size_t kMaxPointsForNormals = 300;

inline int load_as(const std::uint8_t* data, std::size_t size, const char* extension) {
  const std::string path = temporary_path(extension);
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    const bool written = std::fwrite(data, 1, size, f) == size;
    if (std::fclose(f) != 0 || !written) return 0;
  } else {
    return 0;
  }
  std::vector<std::string> warnings;
  try {
    PointCloud cloud = load_point_cloud(path, warnings);
    if (cloud.points.size() <= kMaxPointsForNormals) estimate_normals(cloud);
  } catch (const PointCloudError&) {
    // a clear error for a bad file: what we want
  }
  std::remove(path.c_str());
  return 0;
}

}  // namespace pss::fuzz
