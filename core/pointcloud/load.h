// Loading point clouds from scan files: PLY, PCD, XYZ/TXT, glTF/GLB.
#pragma once

#include <string>
#include <vector>

#include "core/pointcloud/point_cloud.h"

namespace pss {

// Loads the points (and normals, when the file has them) of a scan file. The format follows the
// extension, case-insensitively:
//   .ply        ASCII or binary PLY (via PCL). Vertex properties x y z [nx ny nz]; faces and
//               other elements are ignored, so a mesh PLY gives its vertices.
//   .pcd        PCL's PCD, fields x y z [normal_x normal_y normal_z | nx ny nz].
//   .xyz, .txt  text, one point a line: 3 or 6 numbers `x y z [nx ny nz]` separated by
//               whitespace and/or commas; `#` starts a comment; blank lines are skipped. Every
//               data line must have as many numbers as the first one.
//   .gltf, .glb the POSITION (and NORMAL) accessors of every primitive of every mesh reachable
//               from the default scene (scene 0 when none is set), with node transforms (matrix
//               or TRS, composed down the hierarchy) applied; normals by the inverse transpose.
//               Only float, non-sparse accessors are supported. External buffers must be
//               regular files in the glTF file's folder; images are not decoded.
//
// Repairs, in this order, each reported as one line appended to `warnings`:
//   - points with a NaN or infinite coordinate are dropped
//       "dropped 3 points with non-finite coordinates"
//   - points with a coordinate beyond kMaxCoordinate (1e15) in magnitude are dropped
//       "dropped 1 point with a coordinate beyond 1e15 in magnitude"
//   - points at exactly the same position as an earlier one are merged into it (the first one
//     and its normal are kept)           "merged 12 duplicate points"
//   - if any normal is zero or non-finite, the whole set of normals is dropped (the cloud then
//     has none; estimate them)           "dropped the normals: 2 are zero or non-finite"
//   - the other normals are scaled to unit length (silently: many writers round them).
//
// Throws PointCloudError, with a message that starts with `path` (and a line number for text
// formats), for: a missing or unreadable file, an unknown extension, a malformed or truncated
// file, an empty file, a header that is refused (ply_header.h, pcd_header.h, gltf_input.h; with
// the header line where there is one), and fewer than 10 points after the repairs (an MLS
// surface fit needs neighbours):
//   "bunny.ply: file not found", "x.xyz:17: expected 3 or 6 numbers, found 2",
//   "few.xyz: needs at least 10 points for a surface fit, has 4" (with "(after dropping 3
//   unusable points)" and/or "(after merging 5 duplicates)" when the repairs took them).
PointCloud load_point_cloud(const std::string& path, std::vector<std::string>& warnings);

// The repairs described above, on a cloud from any source; `name` prefixes the error message.
// `normals` may be empty or hold one vector per point.
void repair_point_cloud(PointCloud& cloud, const std::string& name, std::vector<std::string>& warnings);

inline constexpr std::size_t kMinSurfacePoints = 10;

// Coordinates beyond this are dropped on loading. No scan in any unit comes near it (the
// Earth's diameter is 1.3e13 mm), while the surface code needs headroom above the points:
// squared distances and the fit's moment sums (fourth powers, 1e60 here) must stay finite in
// double, and Embree's balls are floats (largest 3.4e38: a point at 2.4e18 used to end in a
// blank image). Clouds far from the origin are fine: Embree stores them relative to their
// centre (the feature-size check in PointSetShape covers their spread).
inline constexpr double kMaxCoordinate = 1e15;

}  // namespace pss
