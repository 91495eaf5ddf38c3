// Plain-text point lists (.xyz, .txt): `x y z [nx ny nz]` a line, see load.h.
#include <charconv>
#include <fstream>
#include <string_view>

#include "core/pointcloud/loaders.h"

namespace pss::detail {

namespace {

bool is_separator(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\f' || c == '\v'; }

// Parses one number token; from_chars takes no leading '+', so skip it ourselves. Returns
// what is wrong with it, or nullptr.
const char* parse_number(std::string_view token, double& value) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-') token.remove_prefix(1);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (end != token.data() + token.size()) return "is not a number";
  if (ec == std::errc::result_out_of_range) return "is out of range for a double";
  return ec == std::errc() ? nullptr : "is not a number";
}

}  // namespace

PointCloud read_xyz(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PointCloudError(path + ": cannot open file for reading");
  PointCloud cloud;
  std::string line;
  std::size_t line_number = 0, first_data_line = 0, columns = 0;
  double v[6];
  while (std::getline(in, line)) {
    ++line_number;
    std::string_view rest(line);
    if (const auto hash = rest.find('#'); hash != std::string_view::npos) rest = rest.substr(0, hash);
    std::size_t count = 0;
    while (true) {
      std::size_t b = 0;
      while (b < rest.size() && is_separator(rest[b])) ++b;
      rest.remove_prefix(b);
      if (rest.empty()) break;
      std::size_t e = 0;
      while (e < rest.size() && !is_separator(rest[e])) ++e;
      const std::string_view token = rest.substr(0, e);
      rest.remove_prefix(e);
      double value = 0;
      if (const char* problem = parse_number(token, value))
        throw PointCloudError(path + ":" + std::to_string(line_number) + ": '" + std::string(token) + "' " +
                              problem);
      if (count < 6) v[count] = value;
      ++count;
    }
    if (count == 0) continue;  // blank or comment-only line
    const auto where = path + ":" + std::to_string(line_number) + ": ";
    if (count != 3 && count != 6)
      throw PointCloudError(where + "expected 3 or 6 numbers, found " + std::to_string(count));
    if (columns == 0) {
      columns = count;
      first_data_line = line_number;
    } else if (count != columns) {
      throw PointCloudError(where + "found " + std::to_string(count) + " numbers, but line " +
                            std::to_string(first_data_line) + " has " + std::to_string(columns));
    }
    cloud.points.emplace_back(v[0], v[1], v[2]);
    if (count == 6) cloud.normals.emplace_back(v[3], v[4], v[5]);
  }
  if (in.bad()) throw PointCloudError(path + ": read error");
  return cloud;
}

}  // namespace pss::detail
