#include "parser/language/scene_files.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/file_output.h"

namespace pss {

namespace {

struct BinaryType {
  const char* word;
  int bytes;
  bool is_signed;
  bool big_endian;
};

// POV-Ray 3.7's binary word types of #write (no unsigned 32-bit one).
constexpr BinaryType kBinaryTypes[] = {
    {"uint8", 1, false, false},    {"sint8", 1, true, false},     {"uint16be", 2, false, true},
    {"uint16le", 2, false, false}, {"sint16be", 2, true, true},   {"sint16le", 2, true, false},
    {"sint32be", 4, true, true},   {"sint32le", 4, true, false}};

const BinaryType* binary_type(const std::string& word) {
  for (const BinaryType& t : kBinaryTypes)
    if (word == t.word) return &t;
  return nullptr;
}

}  // namespace

bool is_binary_word_type(const std::string& word) { return binary_type(word) != nullptr; }

std::string binary_word(const std::string& type, double value) {
  const BinaryType& t = *binary_type(type);
  const double bits = 8.0 * t.bytes;
  const double lo = t.is_signed ? -std::pow(2.0, bits - 1) : 0.0;
  const double hi = t.is_signed ? std::pow(2.0, bits - 1) - 1 : std::pow(2.0, bits) - 1;
  const double r = std::isnan(value) ? 0.0 : std::round(value);
  const auto n = static_cast<int64_t>(r < lo ? lo : r > hi ? hi : r);
  const auto u = static_cast<uint64_t>(n);  // two's complement
  std::string out(static_cast<size_t>(t.bytes), '\0');
  for (int i = 0; i < t.bytes; ++i) {
    const int shift = 8 * (t.big_endian ? t.bytes - 1 - i : i);
    out[static_cast<size_t>(i)] = static_cast<char>((u >> shift) & 0xff);
  }
  return out;
}

std::string written_float(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void flush_scene_file(const SceneFile& f, const FileLoc& loc) {
  std::string bytes;
  if (f.append) {  // the present content, then what the scene wrote
    std::ifstream in(f.path, std::ios::binary);
    if (in) {
      std::ostringstream ss;
      ss << in.rdbuf();
      bytes = ss.str();
    }
  }
  bytes += f.text;
  try {
    write_file_whole(f.path, bytes);
  } catch (const std::runtime_error& e) {
    throw_error(loc, std::string("#fopen \"") + f.name + "\": " + e.what());
  }
}

}  // namespace pss
