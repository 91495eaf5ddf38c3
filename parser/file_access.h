// Which files a scene may read, and the search for include and data files. Like POV-Ray's
// I/O restrictions, and enforced whoever runs it (root too): a scene reads only files under
// its own folder, the include folders (+L and POV-Ray's), the working directory and the
// folders ParseOptions::allow_read adds. Paths are compared after resolving `..` and
// symbolic links, so neither leads out (except the links POV-Ray's own include folder holds,
// Debian's fonts). A file outside is never opened, and the refusal is
// the same whether it exists or not: neither its content nor its existence shows in a message.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "parser/load_scene.h"

namespace pss {

struct FileLookup {
  std::string path;   // the file to open (as found, not canonical: messages show it)
  std::string error;  // when path is empty: why, e.g. `cannot find include file "a.inc"`
};

class FileAccess {
 public:
  FileAccess() = default;  // reads nothing
  // main_folder: the folder of the scene file.
  FileAccess(const ParseOptions& options, const std::string& main_folder);

  // Searches `name` in from_dir (the including file's folder), the +L folders, POV-Ray's
  // include folder, then the working directory; an absolute name only as itself. Only regular
  // files inside the readable folders count. `what` names the file in errors ("include file").
  FileLookup find(const std::string& name, const std::string& from_dir, const std::string& what) const;
  // A file the scene language may write (#fopen write / append): `name` relative to the
  // working directory, as POV-Ray opens it, and only under a ParseOptions::allow_write folder
  // (none by default). The folder must exist; the file is not looked at.
  FileLookup writable(const std::string& name, const std::string& what) const;

 private:
  std::vector<std::string> search_after_from_dir_;
  std::vector<std::filesystem::path> readable_roots_;  // canonical
  std::vector<std::filesystem::path> writable_roots_;  // canonical
  bool readable(const std::filesystem::path& canonical) const;
};

}  // namespace pss
