// Output files written whole or not at all: the bytes go to a temporary file in the target's
// folder, every step is checked (write, fsync, close), and the file is renamed over the
// target only when complete. On any failure the temporary file is removed and an existing
// file at the target is left untouched.
#pragma once

#include <string>
#include <string_view>

namespace pss {

// Throws std::runtime_error "<path>: cannot write: <reason>".
void write_file_whole(const std::string& path, std::string_view bytes);

// Creates and removes the temporary file write_file_whole would use, so a missing or
// unwritable folder is reported before a long render rather than after it. Throws like
// write_file_whole; also when path is a folder.
void check_writable(const std::string& path);

// Async-signal-safe: removes the temporary file being written at this moment, if any. For a
// signal handler that ends the process.
void remove_pending_temporary() noexcept;

}  // namespace pss
