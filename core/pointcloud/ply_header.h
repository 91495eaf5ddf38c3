// Internal to core/pointcloud: a strict PLY header parser, run before PCL's PLY reader so that
// PCL only ever sees headers whose layout it handles safely and whose counts fit the file.
//
// Refused, with the header line: unknown keywords, formats and property types; a property
// before any element; an element with a count but no properties (PCL would loop over billions
// of empty records); list properties, repeated names and misordered colour channels in the
// vertex element (PCL asserts or writes outside the point); PCL's range_grid element (PCL
// copies its indices unchecked); obj_info num_cols / num_rows that disagree with the vertex
// count (PCL sizes the cloud from them). Then the counts are checked against the file's size.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace pss::detail {

struct PlyProperty {
  std::string name;
  std::string type;  // scalar type, or the element type of a list
  bool list = false;
  std::string count_type;  // a list's count type
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::size_t line = 0;       // header line of the `element` keyword
  std::size_t min_bytes = 0;  // least binary size of one record (lists counted empty)
  bool has_lists = false;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  bool ascii = true;
  bool big_endian = false;  // binary_big_endian
  std::size_t header_bytes = 0;  // offset of the body
  std::vector<PlyElement> elements;

  const PlyElement* vertex() const;
};

// Bytes of a PLY scalar type (both spellings: uchar / uint8, ...); 0 for anything else.
std::size_t ply_scalar_bytes(const std::string& type);

// Parses and validates the header; throws PointCloudError "path:line: ..." (or "path: ..." for
// what concerns the whole header) when the file is not PLY or its header is refused (above).
PlyHeader read_ply_header(const std::string& path);

// When the body is shorter than the header declares: a message such as "truncated file: header
// declares 50 vertices, file has 30"; empty when the file is long enough. ASCII records are
// lines; binary records are at least min_bytes each, so every count is bounded by the file.
std::string describe_ply_truncation(const std::string& path, const PlyHeader& header);

// Non-blank lines from byte `offset` to the end of the file, counting stops once `enough` are
// seen. Reads in blocks and allocates nothing per line.
std::size_t count_content_lines(const std::string& path, std::size_t offset, std::size_t enough);

}  // namespace pss::detail
