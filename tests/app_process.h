// Runs the pssray binary as a child process for the app tests, where popen is not enough: to
// send it a signal, to give it a pseudo-terminal (it then shows its progress line, the sign
// that rendering has begun), or to run it under a file-size limit (a full disk without root).
#pragma once

#include <doctest/doctest.h>

#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pss::test {

struct SpawnOptions {
  bool terminal = false;     // stdout and stderr on a pseudo-terminal, else on a pipe
  long file_size_limit = 0;  // RLIMIT_FSIZE in bytes (0: none)
  std::string cwd;           // working directory (empty: the test's)
};
inline SpawnOptions on_terminal() {
  SpawnOptions so;
  so.terminal = true;
  return so;
}
inline SpawnOptions with_file_size_limit(long bytes) {
  SpawnOptions so;
  so.file_size_limit = bytes;
  return so;
}
inline SpawnOptions in_folder(const std::string& cwd) {
  SpawnOptions so;
  so.cwd = cwd;
  return so;
}

class PssrayProcess {
 public:
  PssrayProcess(const std::vector<std::string>& args, const SpawnOptions& so = {}) {
    std::vector<std::string> argv_s{PSSRAY_BINARY};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    int pipe_fds[2] = {-1, -1};
    if (so.terminal) {
      pid_ = forkpty(&fd_, nullptr, nullptr, nullptr);
    } else {
      REQUIRE(pipe(pipe_fds) == 0);
      pid_ = fork();
    }
    REQUIRE(pid_ >= 0);
    if (pid_ == 0) {
      if (!so.terminal) {
        dup2(pipe_fds[1], STDOUT_FILENO);
        dup2(pipe_fds[1], STDERR_FILENO);
        close(pipe_fds[0]);
        close(pipe_fds[1]);
      }
      if (so.file_size_limit > 0) {
        const rlimit lim{rlim_t(so.file_size_limit), rlim_t(so.file_size_limit)};
        setrlimit(RLIMIT_FSIZE, &lim);
      }
      if (!so.cwd.empty() && chdir(so.cwd.c_str()) != 0) _exit(126);
      execv(argv[0], argv.data());
      _exit(127);
    }
    if (!so.terminal) {
      close(pipe_fds[1]);
      fd_ = pipe_fds[0];
    }
  }
  ~PssrayProcess() {
    if (!waited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) close(fd_);
  }
  PssrayProcess(const PssrayProcess&) = delete;
  PssrayProcess& operator=(const PssrayProcess&) = delete;

  pid_t pid() const { return pid_; }
  const std::string& output() const { return output_; }

  // Reads output until it contains text (true) or the process closes it or time runs out.
  bool read_until(const std::string& text, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (output_.find(text) == std::string::npos) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      if (left.count() <= 0 || !read_some(int(left.count()))) return false;
    }
    return true;
  }

  // Reads to the end and waits; returns the exit code, or 1000 + the signal that killed it.
  int finish() {
    while (read_some(60000)) {
    }
    int status = 0;
    waitpid(pid_, &status, 0);
    waited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
  }

  // True once pssray (not the forked test before its exec, which has doctest's handlers)
  // has installed its handler for sig: the SigCgt mask in /proc.
  bool catches(int sig) const {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/" + std::to_string(pid_) + "/exe", ec);
    if (ec || exe != std::filesystem::canonical(PSSRAY_BINARY)) return false;
    std::ifstream f("/proc/" + std::to_string(pid_) + "/status");
    std::string line;
    while (std::getline(f, line))
      if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1;
    return false;
  }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  bool waited_ = false;
  std::string output_;

  bool read_some(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return false;
    char buf[4096];
    const ssize_t n = read(fd_, buf, sizeof buf);  // a closed terminal gives EIO: the end
    if (n <= 0) return false;
    output_.append(buf, size_t(n));
    return true;
  }
};

// A fresh empty folder under the system temporary folder, removed at the end of the scope.
// A finished pssray run: its exit code and everything it printed.
struct PssrayRun {
  int code;
  std::string output;
};

class TempFolder {
 public:
  explicit TempFolder(const std::string& name) {
    path_ = std::filesystem::temp_directory_path() / ("pssray_" + name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }
  // The names of the files in it, sorted.
  std::vector<std::string> files() const {
    std::vector<std::string> v;
    for (const auto& e : std::filesystem::directory_iterator(path_)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }

 private:
  std::filesystem::path path_;
};

inline std::string read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f << bytes;
  REQUIRE(f.good());
}

}  // namespace pss::test
