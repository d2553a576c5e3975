#include "mindgraph/experiment/interrupt.hpp"

#include <signal.h>

namespace mindgraph::experiment {
namespace {
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

extern "C" void on_signal(int sig) {
  if (g_stop.load()) {
    // Second signal: do what the signal would have done without a handler.
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, nullptr);
    raise(sig);
    return;
  }
  g_signal.store(sig);
  g_stop.store(true);
}
}  // namespace

const std::atomic<bool>& install_interrupt_handlers() {
  static const bool installed = [] {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;  // blocking I/O resumes; the flag is read at episode ends
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    return true;
  }();
  (void)installed;
  return g_stop;
}

const std::atomic<bool>& interrupt_flag() { return g_stop; }

int interrupt_signal() { return g_signal.load(); }

int interrupted_exit_code() {
  const int sig = g_signal.load();
  return sig != 0 ? 128 + sig : 3;
}

void reset_interrupt_flag() {
  g_signal.store(0);
  g_stop.store(false);
}

}  // namespace mindgraph::experiment
