#include "app/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <cstring>

#include "core/file_output.h"

namespace pss {

namespace {

std::atomic<bool> render_running{false};
std::atomic<bool> stop_requested{false};
std::atomic<int> caught_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "used in a signal handler");

// Async-signal-safe only: atomics, unlink (inside remove_pending_temporary), write, _exit.
void on_signal(int sig) {
  caught_signal.store(sig);
  if (render_running.load()) {
    stop_requested.store(true);
    return;
  }
  remove_pending_temporary();
  const char* msg = sig == SIGINT ? "pssray: interrupted by SIGINT; stopped, nothing (more) written\n"
                                  : "pssray: interrupted by SIGTERM; stopped, nothing (more) written\n";
  const ssize_t ignored = ::write(STDERR_FILENO, msg, std::strlen(msg));
  (void)ignored;
  ::_exit(128 + sig);
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa{};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGXFSZ, SIG_IGN);
}

InterruptibleRender::InterruptibleRender() { render_running.store(true); }
InterruptibleRender::~InterruptibleRender() { render_running.store(false); }

const std::atomic<bool>& interrupt_flag() { return stop_requested; }
int interrupt_signal() { return stop_requested.load() ? caught_signal.load() : 0; }

const char* signal_name(int sig) {
  return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
}

}  // namespace pss
