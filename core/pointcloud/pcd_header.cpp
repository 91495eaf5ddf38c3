// Minimal PCD header check; see pcd_header.h.
#include "core/pointcloud/pcd_header.h"

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/pointcloud/ply_header.h"
#include "core/pointcloud/point_cloud.h"

namespace pss::detail {

namespace {

// A header count; negative or malformed counts are errors here, not wrapped to huge unsigned.
std::uint64_t parse_count(const std::string& path, const std::string& keyword, const std::string& word) {
  if (!word.empty() && word[0] == '-')
    throw PointCloudError(path + ": PCD header declares " + keyword + " " + word + " (a negative count)");
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (word.empty() || ec != std::errc{} || end != word.data() + word.size())
    throw PointCloudError(path + ": malformed PCD header: " + keyword + " '" + word + "' is not a count");
  return v;
}

std::vector<std::uint64_t> parse_counts(const std::string& path, const std::string& keyword, std::istringstream& words) {
  std::vector<std::uint64_t> out;
  std::string w;
  while (words >> w) out.push_back(parse_count(path, keyword, w));
  return out;
}

}  // namespace

void check_pcd_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::vector<std::uint64_t> sizes, counts;
  std::uint64_t width = 0, height = 1;
  bool have_width = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword, value;
    words >> keyword;
    if (keyword.empty() || keyword[0] == '#') continue;
    if (keyword == "SIZE") {
      sizes = parse_counts(path, keyword, words);
    } else if (keyword == "COUNT") {
      counts = parse_counts(path, keyword, words);
    } else if (keyword == "WIDTH" || keyword == "HEIGHT" || keyword == "POINTS") {
      words >> value;
      const std::uint64_t v = parse_count(path, keyword, value);
      if (keyword == "WIDTH") width = v, have_width = true;
      if (keyword == "HEIGHT") height = v;
    } else if (keyword == "DATA") {
      words >> value;
      if (!have_width || !in) return;  // PCL reports the malformed header
      const std::size_t body = std::size_t(in.tellg());
      if (height != 0 && width > UINT64_MAX / height) return;  // cannot even be expressed; PCL rejects it
      const std::uint64_t declared = width * height;
      std::uint64_t available = 0;  // points present
      if (value == "ascii") {
        available = count_content_lines(path, body, std::size_t(declared));
      } else if (value == "binary") {
        std::uint64_t step = 0;
        for (std::size_t i = 0; i < sizes.size(); ++i) step += sizes[i] * (i < counts.size() ? counts[i] : 1);
        std::error_code ec;
        const auto file = std::filesystem::file_size(path, ec);
        if (step == 0 || ec) return;
        available = file > body ? (file - body) / step : 0;
      } else {
        return;  // binary_compressed: the body size says nothing about the point count
      }
      if (available < declared)
        throw PointCloudError(path + ": truncated file: header declares " + std::to_string(declared) +
                              " points, file has " + std::to_string(available));
      return;
    }
  }
}

}  // namespace pss::detail
