#include "tests/test_support.h"

#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <vector>

namespace pss::test {

namespace {

// Every temporary path handed out, removed when the test process ends.
struct TempFiles {
  std::mutex mutex;
  std::vector<std::string> paths;
  ~TempFiles() {
    std::error_code ec;
    for (const auto& p : paths) std::filesystem::remove(p, ec);
  }
};
TempFiles& temp_files() {
  static TempFiles files;
  return files;
}

}  // namespace

std::string source_path(const std::string& relative) { return std::string(PSSRAY_SOURCE_DIR) + "/" + relative; }

std::string temp_path(const std::string& name) {
  const std::string file = "pssray_test_" + std::to_string(::getpid()) + "_" + name;
  const std::string path = (std::filesystem::temp_directory_path() / file).string();
  TempFiles& files = temp_files();
  std::lock_guard<std::mutex> lock(files.mutex);
  files.paths.push_back(path);
  return path;
}

}  // namespace pss::test
