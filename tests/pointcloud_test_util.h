// Helper for the point-cloud tests: the loader's error for a file, or "(no error)".
#pragma once

#include <string>
#include <vector>

#include "core/pointcloud/load.h"
#include "tests/test_support.h"

namespace pss::test {

inline std::string cloud_load_error(const std::string& path) {
  std::vector<std::string> warnings;
  try {
    pss::load_point_cloud(path, warnings);
  } catch (const pss::PointCloudError& e) {
    return e.what();
  }
  return "(no error)";
}

// A file of tests/data/pointcloud/.
inline std::string cloud_data(const std::string& name) {
  return source_path("tests/data/pointcloud/" + name);
}

}  // namespace pss::test
