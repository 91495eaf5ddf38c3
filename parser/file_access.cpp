#include "parser/file_access.h"

namespace pss {

namespace fs = std::filesystem;

namespace {

// Absolute, with `..` and symbolic links resolved as far as the path exists. Empty when
// even that fails (e.g. a name too long).
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) return {};
  if (!r.has_filename() && r != r.root_path()) r = r.parent_path();  // "dir/" -> "dir"
  return r;
}

bool is_inside(const fs::path& p, const fs::path& root) {
  const fs::path rel = p.lexically_relative(root);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

FileAccess::FileAccess(const ParseOptions& options, const std::string& main_folder) {
  search_after_from_dir_ = options.include_paths;
  if (!options.default_include_path.empty()) search_after_from_dir_.push_back(options.default_include_path);
  search_after_from_dir_.push_back(".");
  std::vector<std::string> roots{main_folder, "."};
  roots.insert(roots.end(), options.include_paths.begin(), options.include_paths.end());
  if (!options.default_include_path.empty()) roots.push_back(options.default_include_path);
  roots.insert(roots.end(), options.allow_read.begin(), options.allow_read.end());
  for (const std::string& r : roots)
    if (fs::path c = resolved(r); !c.empty()) readable_roots_.push_back(c);
  for (const std::string& w : options.allow_write)
    if (fs::path c = resolved(w); !c.empty()) writable_roots_.push_back(c);
  // Debian links POV-Ray's fonts into its include folder (timrom.ttf -> /usr/share/fonts/...):
  // the files those links name, and only they, are readable too. The package placed the
  // links, not the scene.
  std::error_code ec;
  if (!options.default_include_path.empty())
    for (const fs::directory_entry& e : fs::directory_iterator(options.default_include_path, ec))
      if (e.is_symlink(ec))
        if (fs::path c = resolved(e.path()); !c.empty()) readable_roots_.push_back(c);
}

bool FileAccess::readable(const fs::path& canonical) const {
  for (const fs::path& root : readable_roots_)
    if (is_inside(canonical, root)) return true;
  return false;
}

FileLookup FileAccess::find(const std::string& name, const std::string& from_dir, const std::string& what) const {
  // The operating system would stop at a NUL: the name checked would not be the name opened.
  // (Nor is the name quoted: a NUL would cut the message short.)
  if (name.find('\0') != std::string::npos) return {{}, "cannot read " + what + ": its name contains a NUL byte"};
  const std::string quoted = what + " \"" + name + "\"";
  std::vector<fs::path> candidates;
  if (fs::path(name).is_absolute()) {
    candidates.emplace_back(name);
  } else {
    candidates.push_back(fs::path(from_dir) / name);
    for (const std::string& d : search_after_from_dir_) candidates.push_back(d == "." ? fs::path(name) : fs::path(d) / name);
  }
  bool refused = false;
  for (const fs::path& c : candidates) {
    const fs::path canonical = resolved(c);
    if (canonical.empty()) continue;
    if (!readable(canonical)) {
      refused = true;  // whether it exists is not looked at: the message must not tell
      continue;
    }
    std::error_code ec;
    if (fs::is_regular_file(canonical, ec)) return {c.string(), {}};
  }
  if (refused)
    return {{}, "cannot read " + quoted + ": it is outside the folders this scene may read (its own folder, the "
                "include folders and the working directory; --allow-read DIR adds one)"};
  return {{}, "cannot find " + quoted};
}

FileLookup FileAccess::writable(const std::string& name, const std::string& what) const {
  if (name.find('\0') != std::string::npos) return {{}, "cannot write " + what + ": its name contains a NUL byte"};
  const std::string quoted = what + " \"" + name + "\"";
  const fs::path canonical = resolved(name);
  bool inside = false;
  for (const fs::path& root : writable_roots_) inside = inside || (!canonical.empty() && is_inside(canonical, root));
  if (!inside)
    return {{}, "cannot write " + quoted + ": it is outside the folders this scene may write (none unless "
                "--allow-write DIR gives one)"};
  std::error_code ec;
  if (!fs::is_directory(canonical.parent_path(), ec)) return {{}, "cannot write " + quoted + ": no such folder"};
  if (fs::is_directory(canonical, ec)) return {{}, "cannot write " + quoted + ": it is a folder"};
  return {name, {}};
}

}  // namespace pss
