#pragma once
// Ctrl-C: SIGINT/SIGTERM set a flag that the solver checks between steps, so that a run stops
// at a step boundary with complete CSVs and a finalised video. Installed before any thread
// starts, so every thread inherits the handler.
#include <atomic>

namespace overtop::app {

void install_interrupt_handler();
std::atomic<bool>& interrupt_flag();

}  // namespace overtop::app
