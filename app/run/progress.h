#pragma once
// One progress line on stderr, rewritten in place, only on a terminal and without --quiet.
#include <chrono>
#include <cstddef>

namespace overtop::app {

class Progress {
 public:
  Progress(double duration, bool enabled);
  void update(double t, std::size_t particles, double dt);
  void done();

 private:
  double duration_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace overtop::app
