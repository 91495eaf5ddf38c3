#include "parser/source.h"

#include <algorithm>

namespace pss {

std::string SourceFile::line(int line_number) const {
  size_t pos = 0;
  for (int l = 1; l < line_number; ++l) {
    pos = text.find('\n', pos);
    if (pos == std::string::npos) return {};
    ++pos;
  }
  size_t end = text.find('\n', pos);
  if (end == std::string::npos) end = text.size();
  std::string s = text.substr(pos, end - pos);
  if (!s.empty() && s.back() == '\r') s.pop_back();
  return s;
}

namespace {

constexpr size_t kMaxMessageBytes = 1000;
constexpr size_t kShownLineBytes = 160;  // of the source line, around the column

bool is_control(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

std::string escaped(char c) {
  static const char hex[] = "0123456789abcdef";
  const auto u = static_cast<unsigned char>(c);
  return {'\\', 'x', hex[u >> 4], hex[u & 15]};
}

// The stretch of `src` around column col (1-based) with a caret line under it. Tabs stay (the
// caret line copies them, so the caret lines up in any tab width); other control characters
// are escaped and the caret line pads to their escaped width.
std::string source_and_caret(const std::string& src, int col) {
  const size_t at = col > 1 ? static_cast<size_t>(col - 1) : 0;
  const size_t begin = at > kShownLineBytes / 2 ? at - kShownLineBytes / 2 : 0;
  const size_t end = std::min(src.size(), begin + kShownLineBytes);
  std::string shown = begin > 0 ? "..." : "", caret = begin > 0 ? "   " : "";
  for (size_t i = begin; i < end; ++i) {
    const char c = src[i];
    const std::string piece = c == '\t' || !is_control(c) ? std::string(1, c) : escaped(c);
    shown += piece;
    if (i < at) caret += c == '\t' ? std::string("\t") : std::string(piece.size(), ' ');
  }
  for (size_t i = end; i < at; ++i) caret += ' ';  // a column just past the line's end
  if (end < src.size()) shown += "...";
  return shown + "\n" + caret + "^";
}

}  // namespace

std::string printable(const std::string& text, size_t max_bytes) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max_bytes) return out + "...";
    out += is_control(text[i]) ? escaped(text[i]) : std::string(1, text[i]);
  }
  return out;
}

std::string format_diagnostic(const FileLoc& loc, const std::string& kind, const std::string& message,
                              bool with_source) {
  std::string out = printable(loc.file_name(), kMaxMessageBytes) + ":" + std::to_string(loc.line) + ":" +
                    std::to_string(loc.col) + ": " + kind + ": " + printable(message, kMaxMessageBytes);
  if (!with_source || !loc.file || loc.line < 1) return out;
  return out + "\n" + source_and_caret(loc.file->line(loc.line), loc.col);
}

void throw_error(const FileLoc& loc, const std::string& message) {
  throw SceneError(format_diagnostic(loc, "error", message, true));
}

}  // namespace pss
