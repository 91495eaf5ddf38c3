// SIGINT and SIGTERM. While the render runs, a signal only asks it to stop (the render polls
// the flag and returns what it finished, which main writes as a partial image). At any other
// time (reading the scene, setting up shapes, writing a file) the handler removes the
// temporary output file being written, if any, and ends the process at once with 128 + the
// signal number: nothing is written and an existing output file is untouched. The parser
// needs no cancellation points that way, and setup of a large point set stops promptly.
#pragma once

#include <atomic>

namespace pss {

// Installs the handlers; also ignores SIGXFSZ, so that a file-size limit makes write()
// fail with EFBIG (reported as an output error) rather than kill the process.
void install_interrupt_handlers();

// While one exists, a signal sets interrupt_flag() instead of ending the process.
struct InterruptibleRender {
  InterruptibleRender();
  ~InterruptibleRender();
  InterruptibleRender(const InterruptibleRender&) = delete;
  InterruptibleRender& operator=(const InterruptibleRender&) = delete;
};

const std::atomic<bool>& interrupt_flag();
int interrupt_signal();  // the signal that set the flag (0: none)
const char* signal_name(int signal);

}  // namespace pss
