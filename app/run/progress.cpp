#include "app/run/progress.h"

#include <cstdio>
#include <unistd.h>

namespace overtop::app {

Progress::Progress(double duration, bool enabled)
    : duration_(duration), enabled_(enabled && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(double t, std::size_t particles, double dt) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(250) && t < duration_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = duration_ > 0.0 ? t / duration_ : 1.0;
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r  t = %.4f / %.4g s  %3.0f%%  ETA %4.0f s  %zu particles  dt %.2e s   ",
               t, duration_, 100.0 * fraction, eta, particles, dt);
  std::fflush(stderr);
}

void Progress::done() {
  if (enabled_) std::fputc('\n', stderr);
}

}  // namespace overtop::app
