// The files a scene opens with #fopen: what is being read (the data file's tokens) or
// written (its text, kept in memory). A written file reaches the disk whole at #fclose or at
// the end of the parse (core/file_output.h); a parse that fails writes none of its open files.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "parser/lexer.h"
#include "parser/source.h"

namespace pss {

// uint8 sint8 uint16be uint16le sint16be sint16le sint32be sint32le: #write's binary types.
bool is_binary_word_type(const std::string& word);
// The bytes of `value` as binary type `type`: rounded, clamped to the type's range.
std::string binary_word(const std::string& type, double value);

// How #write prints a float: C's %g, as POV-Ray 3.7 does (1e+10, 0.333333).
std::string written_float(double v);

struct SceneFile {
  std::string name;  // as the scene gave it (messages)
  std::string path;  // the file opened or to be written
  bool reading = false;
  bool append = false;
  std::unique_ptr<SourceFile> source;  // reading: the text, which the tokens point into
  std::vector<Token> tokens;
  size_t next = 0;
  std::string text;  // writing: everything written so far
};

struct SceneFiles {
  static constexpr size_t kMaxReadBytes = 100'000'000;   // one data file
  static constexpr size_t kMaxWrittenBytes = 100'000'000;  // all writes of the scene
  std::map<int, SceneFile> open;  // by handle number (a handle's value)
  int next_handle = 0;
  size_t written = 0;
};

// Writes a closed file whole (append: after the file's present content). Throws SceneError
// at loc when it cannot.
void flush_scene_file(const SceneFile& f, const FileLoc& loc);

}  // namespace pss
