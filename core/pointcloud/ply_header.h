// Internal to core/pointcloud: a minimal PLY header parser, used to check what PCL's PLY reader
// returns against what the header declares, and to say how a truncated file is short.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace pss::detail {

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::size_t record_bytes = 0;  // binary size of one element; 0 when it has list properties
};

struct PlyHeader {
  bool ascii = true;
  std::size_t header_bytes = 0;  // offset of the body
  std::vector<PlyElement> elements;

  const PlyElement* vertex() const;
};

// Throws PointCloudError naming `path` when the file is not PLY or the header is malformed.
PlyHeader read_ply_header(const std::string& path);

// When the body is shorter than the header declares: a message such as "truncated file: header
// declares 50 vertices, file has 30"; empty when the file looks complete (or cannot be judged).
// Cheap enough to run before PCL reads (which allocates the declared count up front).
std::string describe_ply_truncation(const std::string& path, const PlyHeader& header);

// Non-blank lines from byte `offset` to the end of the file, counting stops once `enough` are
// seen. Reads in blocks and allocates nothing per line. Also used for ASCII PCD bodies.
std::size_t count_content_lines(const std::string& path, std::size_t offset, std::size_t enough);

}  // namespace pss::detail
