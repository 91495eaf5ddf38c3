// Internal to core/pointcloud: a minimal PCD header reader, run before PCL because PCL's
// readHeader already allocates WIDTH * HEIGHT points, so a header that lies about its size
// (WIDTH 4000000000 in a 150-byte file) would otherwise end in std::bad_alloc.
#pragma once

#include <string>

namespace pss::detail {

// Throws PointCloudError naming `path` when WIDTH, HEIGHT or POINTS is negative or not a
// number, or when the body is shorter than the header declares ("truncated file: header
// declares 15 points, file has 9"). Anything else it cannot judge (compressed data, unusual
// headers) it leaves to PCL.
void check_pcd_size(const std::string& path);

}  // namespace pss::detail
