#include "parser/source.h"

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

std::string format_diagnostic(const FileLoc& loc, const std::string& kind, const std::string& message,
                              bool with_source) {
  std::string out = loc.file_name() + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col) +
                    ": " + kind + ": " + message;
  if (!with_source || !loc.file || loc.line < 1) return out;
  const std::string src = loc.file->line(loc.line);
  // The caret line copies tabs from the source so the caret lines up in any tab width.
  std::string caret;
  for (int i = 0; i + 1 < loc.col; ++i)
    caret += (static_cast<size_t>(i) < src.size() && src[static_cast<size_t>(i)] == '\t') ? '\t' : ' ';
  caret += '^';
  return out + "\n" + src + "\n" + caret;
}

void throw_error(const FileLoc& loc, const std::string& message) {
  throw SceneError(format_diagnostic(loc, "error", message, true));
}

}  // namespace pss
