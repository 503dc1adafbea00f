#pragma once
// Hand-made snapshots for render tests: no solver, every value known.
#include <cmath>

#include "solver/snapshot.h"

namespace overtop::render::testing {

inline constexpr float kTestG = 9.81f;
inline constexpr float kTestDepth = 0.4f;  // H of the block, m

// A 1.6 m × 0.6 m tank: a 40 × 20 block of fluid (dr0 = 0.02 m) at hydrostatic pressure
// ρ0 g (H − y) with a speed growing to the right, five free droplets, two layers of wall
// particles on the bed and the right wall, a two-layer paddle on the left, the wall
// polylines and two probes.
inline solver::Snapshot tank_snapshot(float speed_scale = 1.0f) {
  solver::Snapshot s;
  s.time = 0.25;
  s.step = 1234;
  s.dr0 = 0.02f;
  s.rho0 = 1000.0f;
  s.domain_min = {-0.06f, -0.06f};
  s.domain_max = {1.66f, 0.62f};
  const float d = s.dr0;
  auto add = [&](float x, float y, solver::ParticleKind kind, float p, float speed) {
    const std::size_t i = s.size();
    s.resize(i + 1);
    s.x[i] = x;
    s.y[i] = y;
    s.vx[i] = speed;
    s.vy[i] = 0.0f;
    s.id[i] = static_cast<std::int32_t>(i);
    s.kind[i] = kind;
    s.field(solver::Field::Pressure)[i] = p;
    s.field(solver::Field::Speed)[i] = speed;
    s.field(solver::Field::Vorticity)[i] = speed_scale * (x - 0.4f) * 40.0f;
    s.field(solver::Field::KernelSum)[i] = 1.0f;
  };
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 40; ++i) {
      const float x = (i + 0.5f) * d, y = (j + 0.5f) * d;
      add(x, y, solver::ParticleKind::Fluid, s.rho0 * kTestG * (kTestDepth - y), speed_scale * 2.8f * x / 0.8f);
    }
  for (int k = 0; k < 5; ++k)
    add(0.95f + 0.07f * k, 0.3f + 0.04f * k, solver::ParticleKind::Fluid, 0.0f, speed_scale * 2.5f);
  for (int layer = 0; layer < 2; ++layer) {
    const float off = (layer + 0.5f) * d;
    for (int i = 0; i < 80; ++i) add((i + 0.5f) * d, -off, solver::ParticleKind::Wall, 0.0f, 0.0f);
    for (int j = -2; j < 30; ++j) add(1.6f + off, (j + 0.5f) * d, solver::ParticleKind::Wall, 0.0f, 0.0f);
    for (int j = -2; j < 25; ++j) add(-off, (j + 0.5f) * d, solver::ParticleKind::Paddle, 0.0f, 0.0f);
  }
  s.walls = {{{0.0f, 0.0f}, {1.6f, 0.0f}, {1.6f, 0.6f}}, {{0.0f, 0.0f}, {0.0f, 0.5f}}};
  s.probes = {{"gauge_1", "η(x = 0.4 m)", "m", 0.0123}, {"front", "front x", "m", 0.8}};
  return s;
}

}  // namespace overtop::render::testing
