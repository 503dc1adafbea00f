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

}  // namespace overtop::app
