// Strict PCD header check; see pcd_header.h.
#include "core/pointcloud/pcd_header.h"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "core/pointcloud/ply_header.h"
#include "core/pointcloud/point_cloud.h"

namespace pss::detail {

namespace {

// LZF, PCL's binary_compressed codec, turns 3 bytes into at most 264: a block cannot unpack to
// more than this many times its size, so a header claiming more lies (and would be allocated).
constexpr std::uint64_t kMaxLzfExpansion = 90;
constexpr std::size_t kMaxFields = 1024;
constexpr std::uint64_t kMaxFieldCount = 1 << 20;

struct PcdField {
  std::string name;
  std::uint64_t size = 0;
  char type = 0;
  std::uint64_t count = 1;
};

class PcdHeaderCheck {
 public:
  explicit PcdHeaderCheck(const std::string& path) : path_(path) {}

  void run() {
    std::ifstream in(path_, std::ios::binary);
    std::string text;
    while (std::getline(in, text)) {
      ++line_;
      if (!text.empty() && text.back() == '\r') text.pop_back();
      std::istringstream words(text);
      std::string keyword;
      words >> keyword;
      if (keyword.empty() || keyword[0] == '#') continue;
      if (!seen_.insert(keyword)) fail(keyword + " given twice");
      if (keyword == "DATA") {
        data(words, std::size_t(in.tellg()));
        return;
      }
      line(keyword, words);
    }
    throw PointCloudError(path_ + ": PCD header has no DATA line");
  }

 private:
  // Keywords seen so far: at most the ten PCD knows, so a vector is enough.
  struct Seen {
    std::vector<std::string> words;
    bool insert(const std::string& w) {
      for (const auto& s : words)
        if (s == w) return false;
      words.push_back(w);
      return true;
    }
    bool has(const char* w) const {
      for (const auto& s : words)
        if (s == w) return true;
      return false;
    }
  };

  const std::string& path_;
  std::size_t line_ = 0;
  Seen seen_;
  std::vector<PcdField> fields_;
  std::optional<std::uint64_t> width_, height_, points_;

  [[noreturn]] void fail(const std::string& message) const {
    throw PointCloudError(path_ + ":" + std::to_string(line_) + ": " + message);
  }

  // A header count; negative or malformed counts are errors here, not wrapped to huge unsigned.
  std::uint64_t count(const std::string& keyword, const std::string& word) const {
    if (!word.empty() && word[0] == '-') fail("PCD header declares " + keyword + " " + word + " (a negative count)");
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (word.empty() || ec != std::errc{} || end != word.data() + word.size())
      fail(keyword + " '" + word + "' is not a count");
    return v;
  }

  std::vector<std::string> rest(std::istringstream& words) const {
    std::vector<std::string> out;
    for (std::string w; words >> w;) out.push_back(w);
    return out;
  }

  // One value per field, after FIELDS.
  std::vector<std::string> per_field(const std::string& keyword, std::istringstream& words) const {
    if (fields_.empty()) fail(keyword + " before FIELDS");
    std::vector<std::string> values = rest(words);
    if (values.size() != fields_.size())
      fail(keyword + " has " + std::to_string(values.size()) + " entries for " + std::to_string(fields_.size()) +
           " FIELDS");
    return values;
  }

  void line(const std::string& keyword, std::istringstream& words) {
    if (keyword == "VERSION") {
      if (rest(words).size() != 1) fail("VERSION needs one value");
    } else if (keyword == "FIELDS") {
      fields(rest(words));
    } else if (keyword == "SIZE") {
      const auto values = per_field(keyword, words);
      for (std::size_t i = 0; i < values.size(); ++i) {
        fields_[i].size = count(keyword, values[i]);
        if (fields_[i].size != 1 && fields_[i].size != 2 && fields_[i].size != 4 && fields_[i].size != 8)
          fail("SIZE " + values[i] + " of field '" + fields_[i].name + "' is not 1, 2, 4 or 8");
      }
    } else if (keyword == "TYPE") {
      types(per_field(keyword, words));
    } else if (keyword == "COUNT") {
      const auto values = per_field(keyword, words);
      for (std::size_t i = 0; i < values.size(); ++i) {
        fields_[i].count = count(keyword, values[i]);
        if (fields_[i].count == 0 || fields_[i].count > kMaxFieldCount)
          fail("COUNT " + values[i] + " of field '" + fields_[i].name + "' is not in 1.." +
               std::to_string(kMaxFieldCount));
      }
    } else if (keyword == "WIDTH" || keyword == "HEIGHT" || keyword == "POINTS") {
      const auto values = rest(words);
      if (values.size() != 1) fail(keyword + " needs one value");
      const std::uint64_t v = count(keyword, values[0]);
      if (v > UINT32_MAX) fail(keyword + " " + values[0] + " is more than the 4294967295 a PCD reader supports");
      (keyword == "WIDTH" ? width_ : keyword == "HEIGHT" ? height_ : points_) = v;
    } else if (keyword == "VIEWPOINT") {
      viewpoint(rest(words));
    } else {
      fail("unknown PCD header keyword '" + keyword + "'");
    }
  }

  void fields(const std::vector<std::string>& names) {
    if (names.empty()) fail("FIELDS lists no fields");
    if (names.size() > kMaxFields) fail("more than " + std::to_string(kMaxFields) + " FIELDS");
    for (const auto& n : names) {
      for (const auto& f : fields_)
        if (f.name == n && n != "_") fail("field '" + n + "' listed twice");
      fields_.push_back({n});
    }
    for (const char* axis : {"x", "y", "z"}) {
      bool found = false;
      for (const auto& f : fields_) found = found || f.name == axis;
      if (!found) fail(std::string("FIELDS has no '") + axis + "'");
    }
  }

  void types(const std::vector<std::string>& values) {
    if (!seen_.has("SIZE")) fail("TYPE before SIZE");
    for (std::size_t i = 0; i < values.size(); ++i) {
      PcdField& f = fields_[i];
      const std::string& t = values[i];
      if (t != "I" && t != "U" && t != "F") fail("TYPE '" + t + "' of field '" + f.name + "' is not I, U or F");
      f.type = t[0];
      if (f.type == 'F' && f.size != 4 && f.size != 8)
        fail("field '" + f.name + "' has TYPE F and SIZE " + std::to_string(f.size) + " (a float is 4 or 8 bytes)");
    }
  }

  void viewpoint(const std::vector<std::string>& values) const {
    bool numbers = values.size() == 7;
    for (const auto& v : values) {
      double d = 0;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
      numbers = numbers && ec == std::errc{} && end == v.data() + v.size();
    }
    if (!numbers) fail("VIEWPOINT needs 7 numbers (tx ty tz qw qx qy qz)");
  }

  std::uint64_t declared_points() const {
    for (const char* needed : {"FIELDS", "SIZE", "TYPE", "POINTS"})
      if (!seen_.has(needed)) fail(std::string("PCD header has no ") + needed + " line before DATA");
    if (height_ && !width_) fail("PCD header has HEIGHT but no WIDTH");
    if (width_) {
      const std::uint64_t product = *width_ * height_.value_or(1);  // both < 2^32: no overflow
      if (product != *points_)
        fail("POINTS " + std::to_string(*points_) + " is not WIDTH x HEIGHT = " + std::to_string(product));
    }
    return *points_;
  }

  void data(std::istringstream& words, std::size_t body) const {
    const auto kind = rest(words);
    if (kind.size() != 1 || (kind[0] != "ascii" && kind[0] != "binary" && kind[0] != "binary_compressed"))
      fail("DATA must be ascii, binary or binary_compressed");
    const std::uint64_t declared = declared_points();
    std::uint64_t step = 0, values_per_point = 0;  // bounded: 1024 fields x 2^20 x 8 bytes
    for (const auto& f : fields_) step += f.size * f.count, values_per_point += f.count;
    if (step > UINT32_MAX) fail("a point of " + std::to_string(step) + " bytes is more than a PCD reader supports");
    if (declared == 0) return;
    std::uint64_t available = 0;
    if (kind[0] == "ascii") {
      available = check_ascii_body(body, declared, values_per_point);
    } else {
      std::error_code ec;
      const std::uint64_t file = std::filesystem::file_size(path_, ec);
      if (ec) throw PointCloudError(path_ + ": cannot determine the file's size");
      const std::uint64_t bytes = file > body ? file - body : 0;
      if (kind[0] == "binary") available = bytes / step;
      else available = check_compressed_body(body, bytes, declared, step);
    }
    if (available < declared)
      throw PointCloudError(path_ + ": truncated file: header declares " + std::to_string(declared) +
                            " points, file has " + std::to_string(available));
  }

  std::uint64_t check_ascii_body(std::size_t body, std::uint64_t declared, std::uint64_t values_per_point) const;
  std::uint64_t check_compressed_body(std::size_t body, std::uint64_t bytes, std::uint64_t declared,
                                      std::uint64_t step) const;
};

// Counts the point lines (non-blank) up to `declared`, checking each has one value per field
// element: PCL indexes the line's tokens by field without checking how many there are.
std::uint64_t PcdHeaderCheck::check_ascii_body(std::size_t body, std::uint64_t declared,
                                               std::uint64_t values_per_point) const {
  std::ifstream in(path_, std::ios::binary);
  in.seekg(std::streamoff(body));
  std::uint64_t points = 0, tokens = 0;
  std::size_t line = line_ + 1;
  bool in_token = false;
  auto end_line = [&] {
    if (in_token) ++tokens;
    if (tokens != 0 && tokens != values_per_point)
      throw PointCloudError(path_ + ":" + std::to_string(line) + ": expected " + std::to_string(values_per_point) +
                            " values, found " + std::to_string(tokens));
    points += tokens != 0;
    tokens = 0;
    in_token = false;
    ++line;
  };
  char block[1 << 16];
  while (points < declared && in) {
    in.read(block, sizeof block);
    const std::streamsize got = in.gcount();
    for (std::streamsize i = 0; i < got && points < declared; ++i) {
      const char c = block[i];
      if (c == '\n') end_line();
      else if (c == ' ' || c == '\t' || c == '\r') tokens += in_token, in_token = false;
      else in_token = true;
    }
  }
  if (points < declared && (in_token || tokens)) end_line();  // a last line without its newline
  return points;
}

// binary_compressed: two little-endian uint32 (packed and unpacked size), then the LZF block.
std::uint64_t PcdHeaderCheck::check_compressed_body(std::size_t body, std::uint64_t bytes, std::uint64_t declared,
                                                    std::uint64_t step) const {
  if (bytes < 8) throw PointCloudError(path_ + ": truncated file: binary_compressed data has no size words");
  std::ifstream in(path_, std::ios::binary);
  in.seekg(std::streamoff(body));
  unsigned char sizes[8];
  if (!in.read(reinterpret_cast<char*>(sizes), 8)) throw PointCloudError(path_ + ": cannot read the compressed block");
  auto le32 = [&](int at) {
    return std::uint64_t(sizes[at]) | std::uint64_t(sizes[at + 1]) << 8 | std::uint64_t(sizes[at + 2]) << 16 |
           std::uint64_t(sizes[at + 3]) << 24;
  };
  const std::uint64_t packed = le32(0), unpacked = le32(4);
  if (packed > bytes - 8)
    throw PointCloudError(path_ + ": truncated file: compressed block of " + std::to_string(packed) +
                          " bytes, file has " + std::to_string(bytes - 8));
  if (unpacked != declared * step)  // both below 2^32: no overflow
    throw PointCloudError(path_ + ": binary_compressed data unpacks to " + std::to_string(unpacked) +
                          " bytes, but " + std::to_string(declared) + " points of " + std::to_string(step) +
                          " bytes need " + std::to_string(declared * step));
  if (unpacked > packed * kMaxLzfExpansion)
    throw PointCloudError(path_ + ": binary_compressed block of " + std::to_string(packed) +
                          " bytes cannot unpack to the " + std::to_string(unpacked) + " the header declares");
  return declared;
}

}  // namespace

void check_pcd_header(const std::string& path) { PcdHeaderCheck(path).run(); }

}  // namespace pss::detail
