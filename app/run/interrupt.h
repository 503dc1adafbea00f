#pragma once
// Ctrl-C: SIGINT/SIGTERM set a flag that the solver checks between steps, so that a run stops
// at a step boundary with complete CSVs and a finalised video. Installed before any thread
// starts, so every thread inherits the handler.
#include <atomic>

namespace overtop::app {

void install_interrupt_handler();
std::atomic<bool>& interrupt_flag();

/// The signal that set the flag (SIGINT or SIGTERM), 0 when none did; the exit code of an
/// interrupted run is 128 + it, as a shell reports a process that signal killed (130, 143).
int interrupt_signal();

/// While alive, SIGINT and SIGTERM end the process at once (their default action, which the
/// shell reports as 130 / 143): for work that writes nothing and has no step to stop at —
/// loading and checking presets, reading their data files, a `check` of many presets. The
/// flag's handler is back when it ends. A signal that came before it is acted on at once.
class ImmediateInterrupts {
 public:
  ImmediateInterrupts();
  ~ImmediateInterrupts();
  ImmediateInterrupts(const ImmediateInterrupts&) = delete;
  ImmediateInterrupts& operator=(const ImmediateInterrupts&) = delete;
};

}  // namespace overtop::app
