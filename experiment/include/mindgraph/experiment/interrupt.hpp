#pragma once
// SIGINT / SIGTERM for long runs: the first signal only sets a flag, which the run protocol
// reads at episode boundaries (it then writes a checkpoint and the outputs so far, and the
// command exits with 128 + the signal number, as shells report it: 130 for SIGINT, 143 for
// SIGTERM). A second signal of the same kind ends the process at once (the default
// action), for a run that does not stop soon enough. docs/robustness.md.
#include <atomic>

namespace mindgraph::experiment {

/// Installs the handlers (idempotent) and returns the flag they set.
const std::atomic<bool>& install_interrupt_handlers();

/// The flag the handlers set (false until a signal arrives), without installing them.
const std::atomic<bool>& interrupt_flag();

/// The signal that set the flag (SIGINT or SIGTERM), 0 when none arrived.
int interrupt_signal();

/// The exit code of a command stopped by a signal: 128 + the signal number (130 for SIGINT,
/// 143 for SIGTERM); 3 when the run is incomplete for another reason.
int interrupted_exit_code();

/// Tests: clears the flag (the handlers stay installed).
void reset_interrupt_flag();

}  // namespace mindgraph::experiment
