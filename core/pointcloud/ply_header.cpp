// Strict PLY header parsing; see ply_header.h for what is refused and why.
#include "core/pointcloud/ply_header.h"

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_set>

#include "core/pointcloud/point_cloud.h"

namespace pss::detail {

namespace {

// PCL's PLY parser searches its elements and properties linearly for each new one (quadratic:
// 10^5 empty elements take minutes). Real files have a handful of elements; 3D Gaussian splat
// files, among the widest, have 62 vertex properties.
constexpr std::size_t kMaxElements = 256;
constexpr std::size_t kMaxProperties = 1024;  // in the whole header

// The scalar types of the PLY format (both spellings); 0 for anything else.
std::size_t type_bytes(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

bool is_integer_type(const std::string& t) {
  return type_bytes(t) != 0 && t.find("float") == std::string::npos && t != "double";
}
bool is_uchar(const PlyProperty& p) { return !p.list && (p.type == "uchar" || p.type == "uint8"); }

std::string element_noun(const std::string& name) {
  return name == "vertex" ? " vertices" : " '" + name + "' elements";
}

// PCL packs uchar red, green, blue (or diffuse_*) into one rgb field and alpha into it, and
// writes them assuming exactly that order: any other use of those names writes outside the
// point. Returns an empty string when the vertex properties are safe for it.
std::string colour_problem(const std::vector<PlyProperty>& props) {
  const char* const triples[2][3] = {{"red", "green", "blue"}, {"diffuse_red", "diffuse_green", "diffuse_blue"}};
  std::set<std::size_t> in_triple;
  for (std::size_t i = 0; i < props.size(); ++i)
    for (const auto& t : triples)
      if (i + 2 < props.size() && props[i].name == t[0] && props[i + 1].name == t[1] && props[i + 2].name == t[2] &&
          is_uchar(props[i]) && is_uchar(props[i + 1]) && is_uchar(props[i + 2])) {
        in_triple.insert({i, i + 1, i + 2});
        if (i + 3 < props.size() && props[i + 3].name == "alpha") in_triple.insert(i + 3);
      }
  for (std::size_t i = 0; i < props.size(); ++i) {
    if (!is_uchar(props[i]) || in_triple.count(i)) continue;
    for (const char* name : {"red", "green", "blue", "diffuse_red", "diffuse_green", "diffuse_blue", "alpha"})
      if (props[i].name == name)
        return "uchar vertex property '" + props[i].name +
               "' is not part of a red, green, blue sequence (alpha only right after blue)";
  }
  return {};
}

class PlyHeaderParser {
 public:
  explicit PlyHeaderParser(const std::string& path) : path_(path) {}

  PlyHeader parse() {
    std::ifstream in(path_, std::ios::binary);
    std::string text;
    if (!std::getline(in, text) || trimmed(text) != "ply") throw PointCloudError(path_ + ": not a PLY file");
    while (std::getline(in, text)) {
      ++line_;
      std::istringstream words(trimmed(text));
      std::string keyword;
      words >> keyword;
      if (keyword == "end_header") {
        finish();
        header_.header_bytes = std::size_t(in.tellg());
        return header_;
      }
      if (keyword == "format") format(words);
      else if (keyword == "element") element(words);
      else if (keyword == "property") property(words);
      else if (keyword == "obj_info") obj_info(words);
      else if (keyword != "comment") fail("unknown PLY header keyword '" + keyword + "'");
    }
    throw PointCloudError(path_ + ": PLY header has no end_header");
  }

 private:
  const std::string& path_;
  std::size_t line_ = 1;
  PlyHeader header_;
  bool have_format_ = false;
  std::optional<std::size_t> num_cols_, num_rows_;  // obj_info: PCL sizes the cloud by them
  std::size_t obj_info_line_ = 0;
  std::size_t properties_ = 0;
  // Sets: a hostile header may list 10^5 elements or properties.
  std::unordered_set<std::string> element_names_, vertex_names_;

  static std::string trimmed(std::string s) {
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
  }
  [[noreturn]] void fail(const std::string& message, std::size_t line = 0) const {
    throw PointCloudError(path_ + ":" + std::to_string(line ? line : line_) + ": " + message);
  }

  // Parsed by hand: istream would wrap "-1" to SIZE_MAX and PCL would then try to allocate it.
  std::size_t count(const std::string& word, const std::string& what) const {
    if (!word.empty() && word[0] == '-') fail("PLY header declares " + word + what + " (a negative count)");
    std::size_t v = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (word.empty() || ec != std::errc{} || end != word.data() + word.size())
      fail("'" + word + "' is not a count");
    return v;
  }

  void format(std::istringstream& words) {
    std::string format, version;
    words >> format >> version;
    if (have_format_) fail("a second format line");
    if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
      fail("unknown PLY format '" + format + "' (expected ascii, binary_little_endian or binary_big_endian)");
    if (version != "1.0") fail("unsupported PLY version '" + version + "' (expected 1.0)");
    have_format_ = true;
    header_.ascii = format == "ascii";
    header_.big_endian = format == "binary_big_endian";
  }

  void element(std::istringstream& words) {
    close_element();
    PlyElement e;
    std::string n;
    if (!(words >> e.name >> n)) fail("malformed element line (expected: element <name> <count>)");
    e.count = count(n, element_noun(e.name));
    e.line = line_;
    if (e.name == "range_grid") fail("range_grid elements are not supported");
    if (!element_names_.insert(e.name).second) fail("a second '" + e.name + "' element");
    if (e.name == "vertex" && e.count > UINT32_MAX)
      fail("declares " + n + " vertices, more than the 4294967295 a PLY reader supports");
    if (header_.elements.size() == kMaxElements) fail("more than " + std::to_string(kMaxElements) + " elements");
    header_.elements.push_back(e);
  }

  void property(std::istringstream& words) {
    if (header_.elements.empty()) fail("property before any element");
    PlyElement& e = header_.elements.back();
    if (++properties_ > kMaxProperties) fail("more than " + std::to_string(kMaxProperties) + " properties");
    PlyProperty p;
    std::string type;
    words >> type;
    std::size_t bytes = 0;
    if (type == "list") {
      std::string count_type;
      words >> count_type >> p.type;
      if (!is_integer_type(count_type)) fail("list count type '" + count_type + "' is not an integer type");
      if (type_bytes(p.type) == 0) fail("unknown PLY property type '" + p.type + "'");
      p.list = true;
      p.count_type = count_type;
      bytes = type_bytes(count_type);
    } else {
      p.type = type;
      bytes = type_bytes(type);
      if (bytes == 0) fail("unknown PLY property type '" + type + "'");
    }
    if (!(words >> p.name)) fail("property without a name");
    if (e.name == "vertex") {
      if (p.list) fail("list property '" + p.name + "' in the vertex element is not supported");
      if (!vertex_names_.insert(p.name).second) fail("vertex property '" + p.name + "' listed twice");
    }
    e.min_bytes += bytes;
    e.has_lists = e.has_lists || p.list;
    e.properties.push_back(p);
  }

  void obj_info(std::istringstream& words) {
    std::string key, value;
    words >> key >> value;
    if (key != "num_cols" && key != "num_rows") return;  // free text, ignored by PCL too
    (key == "num_cols" ? num_cols_ : num_rows_) = count(value, " " + key);
    obj_info_line_ = line_;
  }

  // An element with records but no properties: PCL would spin through `count` empty records.
  void close_element() const {
    if (header_.elements.empty()) return;
    const PlyElement& e = header_.elements.back();
    if (e.count > 0 && e.properties.empty()) fail("element '" + e.name + "' has no properties", e.line);
    if (e.name != "vertex") return;
    if (const std::string problem = colour_problem(e.properties); !problem.empty()) fail(problem, e.line);
    for (const char* axis : {"x", "y", "z"}) {
      bool found = false;
      for (const auto& p : e.properties) found = found || p.name == axis;
      if (!found) fail(std::string("the vertex element has no '") + axis + "' property", e.line);
    }
  }

  void finish() {
    close_element();
    if (!have_format_) fail("PLY header has no format line");
    if (!num_cols_ && !num_rows_) return;
    const PlyElement* v = header_.vertex();
    const std::size_t vertices = v ? v->count : 0;
    if (!num_cols_ || !num_rows_ || (*num_rows_ != 0 && *num_cols_ > vertices / *num_rows_) ||
        *num_cols_ * *num_rows_ != vertices)
      fail("obj_info num_cols and num_rows must both be given and multiply to the vertex count (" +
               std::to_string(vertices) + ")",
           obj_info_line_);
  }
};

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

std::size_t ply_scalar_bytes(const std::string& type) { return type_bytes(type); }

const PlyElement* PlyHeader::vertex() const {
  for (const auto& e : elements)
    if (e.name == "vertex") return &e;
  return nullptr;
}

PlyHeader read_ply_header(const std::string& path) { return PlyHeaderParser(path).parse(); }

namespace {

// ASCII records are lines, and each value takes at least two bytes (a digit and a separator or
// the newline). The second bound matters because PCL allocates count x (bytes of all the
// properties) up front: a header of 10^5 properties over 10^4 short lines would ask for GBs.
std::string ascii_shortfall(const std::string& path, const PlyHeader& header, std::size_t body_bytes) {
  std::size_t needed = 0;  // lines the header promises (saturating: counts may be absurd)
  for (const auto& e : header.elements) needed = e.count > SIZE_MAX - needed ? SIZE_MAX : needed + e.count;
  std::size_t lines = count_content_lines(path, header.header_bytes, needed);
  std::size_t values = body_bytes / 2 + 1;  // at most this many values fit in the body
  for (const auto& e : header.elements) {
    if (e.count == 0) continue;  // may have no properties
    if (e.count > lines)
      return "truncated file: header declares " + std::to_string(e.count) + element_noun(e.name) + ", file has " +
             std::to_string(lines);
    lines -= e.count;
    const std::size_t per_record = e.properties.size();
    if (e.count > values / per_record)
      return "truncated file: header declares " + std::to_string(e.count) + element_noun(e.name) + " of " +
             std::to_string(per_record) + " values, the file has room for " + std::to_string(values / per_record);
    values -= e.count * per_record;
  }
  return {};
}

}  // namespace

std::string describe_ply_truncation(const std::string& path, const PlyHeader& header) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return "cannot determine the file's size";
  const std::size_t body_bytes = size > header.header_bytes ? std::size_t(size) - header.header_bytes : 0;
  if (header.ascii) return ascii_shortfall(path, header, body_bytes);
  // Walk the elements in file order; the first that does not fit is the one cut short. A
  // binary record with lists is at least its fixed part, so this bounds every count too.
  std::size_t available = body_bytes;
  for (const auto& e : header.elements) {
    if (e.count == 0) continue;
    if (e.count <= available / e.min_bytes) {  // not count * min_bytes: that can overflow
      available -= e.count * e.min_bytes;
      continue;
    }
    return "truncated file: header declares " + std::to_string(e.count) + element_noun(e.name) + ", file has " +
           (e.has_lists ? "at most " : "") + std::to_string(available / e.min_bytes);
  }
  return {};
}

}  // namespace pss::detail
