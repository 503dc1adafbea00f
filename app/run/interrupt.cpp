#include "app/run/interrupt.h"

#include <csignal>

namespace overtop::app {

namespace {
std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};  // lock-free, so safe to store from a handler
extern "C" void on_signal(int signal) {
  g_signal.store(signal);
  g_interrupted.store(true);
}
}  // namespace

void install_interrupt_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

std::atomic<bool>& interrupt_flag() { return g_interrupted; }

ImmediateInterrupts::ImmediateInterrupts() {
  struct sigaction sa {};
  sa.sa_handler = SIG_DFL;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  if (const int s = g_signal.load()) raise(s);
}

ImmediateInterrupts::~ImmediateInterrupts() { install_interrupt_handler(); }

int interrupt_signal() { return g_signal.load(); }

}  // namespace overtop::app
