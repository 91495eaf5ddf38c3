// Minimal PLY header parsing; see ply_header.h.
#include "core/pointcloud/ply_header.h"

#include <charconv>
#include <cstdint>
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

std::string element_noun(const std::string& name) {
  return name == "vertex" ? " vertices" : " '" + name + "' elements";
}

}  // namespace

std::size_t count_content_lines(const std::string& path, std::size_t offset, std::size_t enough) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(std::streamoff(offset));
  if (!in) return 0;
  // Block reads, no per-line strings: a header may claim billions of lines for a tiny file, and
  // a real file may be hundreds of megabytes; stop as soon as `enough` lines are seen.
  char block[1 << 16];
  std::size_t lines = 0;
  bool content = false;  // the current line has a non-blank character
  while (lines < enough && in) {
    in.read(block, sizeof block);
    const std::streamsize got = in.gcount();
    for (std::streamsize i = 0; i < got; ++i) {
      const char c = block[i];
      if (c == '\n') {
        lines += content;
        content = false;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        content = true;
      }
    }
  }
  return lines + content;  // a last line without its newline
}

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
      std::string count;
      if (!(words >> e.name >> count)) throw PointCloudError(path + ": malformed PLY element line '" + line + "'");
      // Parsed by hand: istream would wrap "-1" to SIZE_MAX and PCL would then try to allocate it.
      if (count[0] == '-')
        throw PointCloudError(path + ": PLY header declares " + count + element_noun(e.name) + " (a negative count)");
      const auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (ec != std::errc{} || end != count.data() + count.size())
        throw PointCloudError(path + ": malformed PLY element line '" + line + "'");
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
    std::size_t needed = 0;  // lines the header promises (saturating: counts may be absurd)
    for (const auto& e : header.elements) needed = e.count > SIZE_MAX - needed ? SIZE_MAX : needed + e.count;
    available = count_content_lines(path, header.header_bytes, needed);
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
    if (e.count <= available / unit) {  // not count * unit: that can overflow
      available -= e.count * unit;
      continue;
    }
    return "truncated file: header declares " + std::to_string(e.count) + element_noun(e.name) + ", file has " +
           std::to_string(available / unit);
  }
  return {};
}

}  // namespace pss::detail
