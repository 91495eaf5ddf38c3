// Minimal PLY header parsing; see ply_header.h.
#include "core/pointcloud/ply_header.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/pointcloud/point_cloud.h"

namespace pss::detail {

namespace {

std::size_t type_bytes(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

}  // namespace

const PlyElement* PlyHeader::vertex() const {
  for (const auto& e : elements)
    if (e.name == "vertex") return &e;
  return nullptr;
}

PlyHeader read_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) throw PointCloudError(path + ": not a PLY file");
  PlyHeader header;
  bool has_lists = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string format;
      words >> format;
      header.ascii = format == "ascii";
    } else if (keyword == "element") {
      PlyElement e;
      if (!(words >> e.name >> e.count)) throw PointCloudError(path + ": malformed PLY element line '" + line + "'");
      header.elements.push_back(e);
      has_lists = false;
    } else if (keyword == "property" && !header.elements.empty()) {
      std::string type;
      words >> type;
      PlyElement& e = header.elements.back();
      if (type == "list" || has_lists) {
        has_lists = true;
        e.record_bytes = 0;
      } else {
        e.record_bytes += type_bytes(type);
      }
    } else if (keyword == "end_header") {
      header.header_bytes = std::size_t(in.tellg());
      return header;
    }
  }
  throw PointCloudError(path + ": PLY header has no end_header");
}

std::string describe_ply_truncation(const std::string& path, const PlyHeader& header) {
  std::size_t available = 0;  // body units present: non-blank lines (ASCII) or bytes (binary)
  if (header.ascii) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(header.header_bytes));
    std::string line;
    while (std::getline(in, line))
      if (line.find_first_not_of(" \t\r") != std::string::npos) ++available;
  } else {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return {};
    available = size > header.header_bytes ? std::size_t(size) - header.header_bytes : 0;
  }
  // Walk the elements in file order; the first that does not fit is the one cut short.
  for (const auto& e : header.elements) {
    const std::size_t unit = header.ascii ? 1 : e.record_bytes;
    if (unit == 0) return {};  // binary list properties: sizes unknown without parsing
    if (available >= e.count * unit) {
      available -= e.count * unit;
      continue;
    }
    const std::string what = e.name == "vertex" ? " vertices" : " '" + e.name + "' elements";
    return "truncated file: header declares " + std::to_string(e.count) + what + ", file has " +
           std::to_string(available / unit);
  }
  return {};
}

}  // namespace pss::detail
