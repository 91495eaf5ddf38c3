// Output faults: a missing or unwritable folder, a folder where the file should be, a full
// disk (a file-size limit, RLIMIT_FSIZE, stands in for it: no root mounts needed). Each is an
// error naming the file, exit 1, no temporary file, and an existing file left byte for byte.
#include <doctest/doctest.h>

#include <sys/stat.h>

#include <cstdlib>

#include "core/file_output.h"
#include "tests/app_process.h"
#include "tests/test_support.h"

using namespace pss::test;

namespace {

const std::string kSmall = source_path("tests/data/cli/small.pss");
const std::string kOld = "the previous file, which must survive\n";

PssrayRun run(const std::vector<std::string>& args, long file_size_limit = 0) {
  PssrayProcess p(args, with_file_size_limit(file_size_limit));
  const int code = p.finish();
  return {code, p.output()};
}

}  // namespace

TEST_CASE("app output: a missing folder is reported before the scene is read") {
  TempFolder dir("out_missing");
  const std::string out = dir / "no/such/folder/out.png";
  // The scene has a syntax error: the output error comes first, so it was checked first.
  const PssrayRun r = run({source_path("tests/data/cli/syntax_error.pss"), "-q", "-o", out});
  CHECK(r.code == 1);
  CHECK(r.output == "pssray: error: " + out + ": cannot write: No such file or directory\n");
  CHECK(dir.files().empty());
}

TEST_CASE("app output: a path under a regular file, a folder as the output, a bad --stats path") {
  TempFolder dir("out_paths");
  write_bytes(dir / "plain", kOld);
  PssrayRun r = run({kSmall, "-q", "-W", "8", "-H", "6", "-o", dir / "plain/out.png"});
  CHECK(r.code == 1);
  CHECK(r.output == "pssray: error: " + (dir / "plain/out.png") + ": cannot write: Not a directory\n");
  std::filesystem::create_directory(dir / "folder.png");
  r = run({kSmall, "-q", "-W", "8", "-H", "6", "-o", dir / "folder.png"});
  CHECK(r.code == 1);
  CHECK(r.output == "pssray: error: " + (dir / "folder.png") + ": cannot write: Is a directory\n");
  // A bad --stats path is found before rendering too: no image is written either.
  r = run({kSmall, "-q", "-W", "8", "-H", "6", "-o", dir / "out.png", "--stats", dir / "none/s.json"});
  CHECK(r.code == 1);
  CHECK(r.output == "pssray: error: " + (dir / "none/s.json") + ": cannot write: No such file or directory\n");
  CHECK(dir.files() == std::vector<std::string>{"folder.png", "plain"});
  CHECK(read_bytes(dir / "plain") == kOld);
}

TEST_CASE("app output: a read-only folder (immutable, since root ignores permissions)") {
  TempFolder dir("out_readonly");
  const std::string ro = dir / "ro";
  std::filesystem::create_directory(ro);
  write_bytes(ro + "/out.png", kOld);
  // As root, chmod does not stop writes; the immutable attribute does (ext4, xfs, btrfs).
  const bool root = geteuid() == 0;
  const bool made = root ? std::system(("chattr +i " + ro + " 2>/dev/null").c_str()) == 0 : chmod(ro.c_str(), 0555) == 0;
  if (!made) {
    MESSAGE("cannot make a read-only folder here (no chattr +i support): case skipped");
    return;
  }
  const PssrayRun r = run({kSmall, "-q", "-W", "8", "-H", "6", "-o", ro + "/out.png"});
  if (root) std::system(("chattr -i " + ro).c_str());
  else chmod(ro.c_str(), 0755);
  CHECK(r.code == 1);
  CHECK(r.output == "pssray: error: " + ro + "/out.png: cannot write: " +
                        (root ? "Operation not permitted" : "Permission denied") + "\n");
  CHECK(read_bytes(ro + "/out.png") == kOld);
  CHECK(std::distance(std::filesystem::directory_iterator(ro), {}) == 1);
}

TEST_CASE("app output: a full disk leaves the old PNG, EXR and statistics files untouched") {
  TempFolder dir("out_full");
  for (const std::string name : {"out.png", "out.exr"}) {
    CAPTURE(name);
    write_bytes(dir / name, kOld);
    // 64 x 48 encodes to more than 2 kB in either format; the limit allows 1000 bytes.
    const PssrayRun r = run({kSmall, "-q", "-W", "64", "-H", "48", "-o", dir / name}, 1000);
    CHECK(r.code == 1);
    CHECK(r.output == "pssray: error: " + (dir / name) + ": cannot write: File too large\n");
    CHECK(read_bytes(dir / name) == kOld);
  }
  // An 8 x 6 PNG (180 bytes) fits in 400 bytes, its statistics (about 850) do not.
  write_bytes(dir / "stats.json", kOld);
  const PssrayRun r = run({kSmall, "-q", "-W", "8", "-H", "6", "-o", dir / "small.png", "--stats", dir / "stats.json"}, 400);
  CHECK(r.code == 1);
  CHECK(r.output == "pssray: error: " + (dir / "stats.json") + ": cannot write: File too large\n");
  CHECK(read_bytes(dir / "stats.json") == kOld);
  CHECK(dir.files() == std::vector<std::string>{"out.exr", "out.png", "small.png", "stats.json"});
}

namespace {
void remove_and_exit(int) {
  pss::remove_pending_temporary();
  _exit(3);
}
}  // namespace

TEST_CASE("file_output: a signal during the write leaves no temporary file and the old file") {
  TempFolder dir("out_signal");
  const std::string out = dir / "big.bin";
  write_bytes(out, kOld);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    signal(SIGUSR1, remove_and_exit);
    const std::string bytes(size_t(256) << 20, 'x');  // long enough to be caught mid-write
    try {
      pss::write_file_whole(out, bytes);
    } catch (...) {
    }
    _exit(0);
  }
  // Signal as soon as the temporary file exists.
  const auto start = std::chrono::steady_clock::now();
  while (dir.files().size() < 2 && std::chrono::steady_clock::now() - start < std::chrono::seconds(30)) usleep(200);
  REQUIRE(dir.files().size() == 2);
  kill(pid, SIGUSR1);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);  // the handler ran before the write finished
  CHECK(dir.files() == std::vector<std::string>{"big.bin"});
  CHECK(read_bytes(out) == kOld);
}

TEST_CASE("file_output: a complete write replaces the old file; nothing else is left") {
  TempFolder dir("out_whole");
  write_bytes(dir / "f.txt", kOld);
  pss::write_file_whole(dir / "f.txt", "new content");
  CHECK(read_bytes(dir / "f.txt") == "new content");
  CHECK(dir.files() == std::vector<std::string>{"f.txt"});
  CHECK_THROWS_WITH(pss::write_file_whole(dir / "none/f.txt", "x"),
                    (dir / "none/f.txt" + ": cannot write: No such file or directory").c_str());
}
