// Source files and locations in them, and the diagnostic format shared by errors and warnings.
#pragma once

#include <string>
#include <vector>

#include "parser/scene_error.h"

namespace pss {

struct SourceFile {
  std::string name;  // as it appears in messages (the path as given or as found)
  std::string text;
  std::string line(int line_number) const;  // 1-based, without the newline
};

// A position in a source file; line and col are 1-based. A tab counts as one column.
struct FileLoc {
  const SourceFile* file = nullptr;
  int line = 0;
  int col = 0;
  std::string file_name() const { return file ? file->name : std::string("<unknown>"); }
};

// Text fit to echo in a message: control characters (a NUL would end what() early, others
// upset the terminal) become \xNN, and past max_bytes it is cut short with "...".
std::string printable(const std::string& text, size_t max_bytes);

// "file:line:col: <kind>: message" then, when the source is known, the line and a caret.
std::string format_diagnostic(const FileLoc& loc, const std::string& kind, const std::string& message,
                              bool with_source);

[[noreturn]] void throw_error(const FileLoc& loc, const std::string& message);
inline std::string format_warning(const FileLoc& loc, const std::string& message) {
  return format_diagnostic(loc, "warning", message, false);
}

}  // namespace pss
