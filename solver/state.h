#pragma once
// Everything a run's evolving state is: particles, clock, counters.
#include <cstdint>
#include <vector>

#include "particles.h"

namespace overtop::solver {

struct State {
  Particles particles;
  Real time = 0.0;
  std::int64_t step = 0;
  Real last_dt = 0.0;
  std::int64_t removed = 0;  // fluid particles that left through an open side
  std::size_t fluid_count() const {
    std::size_t n = 0;
    for (ParticleKind k : particles.kind) n += is_fluid(k);
    return n;
  }
};

}  // namespace overtop::solver
