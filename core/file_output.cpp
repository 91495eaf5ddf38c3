#include "core/file_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace pss {

namespace {

// The temporary file being written, for remove_pending_temporary(). A fixed buffer because
// a signal handler may read it; it is changed only while pending_set is false.
char pending_name[4096];
std::atomic<bool> pending_set{false};
static_assert(std::atomic<bool>::is_always_lock_free, "read by a signal handler");

[[noreturn]] void fail(const std::string& path, const char* reason) {
  throw std::runtime_error(path + ": cannot write: " + reason);
}

// Registers and creates the temporary file next to path; returns its descriptor.
int create_temporary(const std::string& path) {
  const std::string tmp = path + ".tmp" + std::to_string(static_cast<long>(::getpid()));
  if (tmp.size() >= sizeof pending_name) fail(path, std::strerror(ENAMETOOLONG));
  std::memcpy(pending_name, tmp.c_str(), tmp.size() + 1);
  // O_EXCL | O_NOFOLLOW: never write through a file or link someone else put there. A stale
  // temporary of an earlier process with our pid is removed once and the create retried.
  // Registered before it exists, so no signal can come between creation and registration.
  pending_set.store(true);
  const int flags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  int fd = ::open(pending_name, flags, 0666);
  if (fd < 0 && errno == EEXIST && ::unlink(pending_name) == 0) fd = ::open(pending_name, flags, 0666);
  if (fd < 0) {
    const int error = errno;
    pending_set.store(false);
    fail(path, std::strerror(error));
  }
  return fd;
}

// Closes (if fd >= 0) and removes the temporary file, then throws with errno's reason.
[[noreturn]] void abandon(int fd, const std::string& path, int error) {
  if (fd >= 0) ::close(fd);
  ::unlink(pending_name);
  pending_set.store(false);
  fail(path, std::strerror(error));
}

void write_all(int fd, const std::string& path, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) abandon(fd, path, n < 0 ? errno : EIO);
    bytes.remove_prefix(size_t(n));
  }
}

}  // namespace

void write_file_whole(const std::string& path, std::string_view bytes) {
  const int fd = create_temporary(path);
  write_all(fd, path, bytes);
  if (::fsync(fd) != 0) abandon(fd, path, errno);
  if (::close(fd) != 0) abandon(-1, path, errno);
  if (::rename(pending_name, path.c_str()) != 0) abandon(-1, path, errno);
  pending_set.store(false);
}

void check_writable(const std::string& path) {
  struct stat st{};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) fail(path, std::strerror(EISDIR));
  const int fd = create_temporary(path);
  ::close(fd);
  ::unlink(pending_name);
  pending_set.store(false);
}

void remove_pending_temporary() noexcept {
  if (pending_set.load()) ::unlink(pending_name);
}

}  // namespace pss
