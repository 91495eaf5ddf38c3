// Internal to core/pointcloud: a strict PCD header check, run before PCL, which trusts the
// header: its readHeader allocates WIDTH x HEIGHT points at once (POINTS alone when WIDTH is
// missing), and its body readers copy SIZE bytes into fields whose TYPE may be wider.
#pragma once

#include <string>

namespace pss::detail {

// Throws PointCloudError "path:line: ..." for a header PCL could mishandle: unknown or repeated
// keywords; SIZE, TYPE or COUNT lists that do not match FIELDS; sizes other than 1, 2, 4, 8 (4
// or 8 for F); COUNT 0; negative or non-numeric counts; POINTS different from WIDTH x HEIGHT;
// no x, y, z field; an unknown DATA kind; an ASCII line with the wrong number of values. And
// "path: truncated file: header declares 15 points, file has 9" when the body is shorter than
// declared (for binary_compressed: when the compressed block is cut short, or its unpacked
// size disagrees with the header or is beyond what LZF can expand the block to).
void check_pcd_header(const std::string& path);

}  // namespace pss::detail
