// Checks on what tinygltf reads; see gltf_input.h.
#include "core/pointcloud/gltf_input.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <filesystem>
#include <fstream>

#include "core/pointcloud/point_cloud.h"

namespace pss::detail {

namespace {

// Deepest bracket nesting of JSON text, ignoring brackets inside strings.
std::size_t json_depth(const char* text, std::size_t size) {
  std::size_t depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

}  // namespace

void check_gltf_nesting(const std::string& path, bool binary) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const char* json = bytes.data();
  std::size_t size = bytes.size();
  if (binary) {
    // 12-byte header (magic, version, length), then the JSON chunk: length, type, data.
    if (size < 20) throw PointCloudError(path + ": GLB file shorter than its 20-byte header");
    const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::size_t chunk = le32(u + 12);
    if (chunk > size - 20)
      throw PointCloudError(path + ": GLB JSON chunk of " + std::to_string(chunk) + " bytes, file has " +
                            std::to_string(size - 20) + " after the header");
    json += 20;
    size = chunk;
  }
  if (json_depth(json, size) > kMaxJsonDepth)
    throw PointCloudError(path + ": glTF JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
}

bool gltf_file_allowed(const std::string& candidate, const GltfFolder& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(candidate, ec)) return false;
  const fs::path base = fs::weakly_canonical(folder.folder.empty() ? "." : folder.folder, ec);
  if (ec) return false;
  const fs::path file = fs::weakly_canonical(candidate, ec);
  if (ec) return false;
  // Inside the folder: its components are a prefix of the file's (symlinks resolved).
  const std::vector<fs::path> b(base.begin(), base.end()), f(file.begin(), file.end());
  std::size_t n = b.size();
  while (n > 0 && b[n - 1].empty()) --n;  // a trailing separator
  return n < f.size() && std::equal(b.begin(), b.begin() + std::ptrdiff_t(n), f.begin());
}

bool gltf_read_file(std::vector<unsigned char>* out, std::string* err, const std::string& candidate,
                    const GltfFolder& folder) {
  if (!gltf_file_allowed(candidate, folder)) {
    if (err) *err += "'" + candidate + "' is not a regular file in the glTF file's folder\n";
    return false;
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(candidate, ec);
  if (ec || size > kMaxExternalBytes) {
    if (err) *err += "'" + candidate + "' is larger than " + std::to_string(kMaxExternalBytes) + " bytes\n";
    return false;
  }
  std::ifstream in(candidate, std::ios::binary);
  out->resize(std::size_t(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
    if (err) *err += "cannot read '" + candidate + "'\n";
    return false;
  }
  return true;
}

}  // namespace pss::detail
