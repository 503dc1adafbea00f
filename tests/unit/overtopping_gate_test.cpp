// Overtopping gate on hand-made states: particles moved across the gate give their net volume
// (m/ρ, per unit width), over-and-back gives zero, a particle removed after crossing still
// counts, and the storage order (the cell sort) does not matter.
#include "solver/probes/overtopping_gate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "solver/sph_context.h"

using namespace overtop::solver;

namespace {

constexpr Real kGate = 1.0;

// n fluid particles seaward of the gate (x = 0.5 + 0.01 i) with volumes m/ρ = 1e-4·(1 + i/100),
// and a wall particle on the gate line, which must never count.
State seaward_state(int n) {
  State s;
  for (int i = 0; i < n; ++i)
    s.particles.add(Vec2(0.5 + 0.01 * i, 0.1), Vec2::Zero(), 1000.0, 0.1 * (1.0 + i / 100.0), ParticleKind::Fluid);
  s.particles.add(Vec2(kGate + 0.001, 0.0), Vec2::Zero(), 1000.0, 0.1, ParticleKind::Wall);
  return s;
}

Real volume_of(const State& s, int i) { return s.particles.mass[i] / s.particles.density[i]; }

}  // namespace

TEST(OvertoppingGate, CountsTheNetVolumeMovedLandward) {
  State s = seaward_state(10);
  OvertoppingGate gate("gate", kGate);
  gate.observe(s);
  EXPECT_EQ(gate.volume(), 0.0);
  // Particles 2, 5 and 7 go over; the wall particle moves too and must not count.
  for (int i : {2, 5, 7}) s.particles.position[i][0] = kGate + 0.2;
  s.particles.position[10][0] = kGate + 0.5;
  gate.observe(s);
  const Real expected = volume_of(s, 2) + volume_of(s, 5) + volume_of(s, 7);
  EXPECT_NEAR(gate.volume(), expected, 1e-15);
  s.time = 0.5;
  const std::vector<Real> row = gate.sample(s, make_context(CaseSpec{}));
  ASSERT_EQ(row.size(), 2u);
  EXPECT_NEAR(row[0], expected, 1e-15);
  EXPECT_NEAR(row[1], expected / 0.5, 1e-13);  // mean discharge over the interval since t = 0
  // Sitting still landward: nothing more, and the next interval's discharge is zero.
  gate.observe(s);
  s.time = 1.0;
  EXPECT_NEAR(gate.sample(s, make_context(CaseSpec{}))[1], 0.0, 1e-15);
}

TEST(OvertoppingGate, OverAndBackCountsZeroEvenIfTheDensityChanged) {
  State s = seaward_state(4);
  OvertoppingGate gate("gate", kGate);
  gate.observe(s);
  s.particles.position[1][0] = kGate + 0.01;
  gate.observe(s);
  EXPECT_GT(gate.volume(), 0.0);
  s.particles.density[1] = 1010.0;  // compressed while over
  s.particles.position[1][0] = kGate - 0.01;
  gate.observe(s);
  EXPECT_EQ(gate.volume(), 0.0);
  // Fluid that starts landward and visits the sea side comes back to zero as well.
  s.particles.add(Vec2(kGate + 0.3, 0.1), Vec2::Zero(), 1000.0, 0.1, ParticleKind::Fluid);
  OvertoppingGate second("gate2", kGate);
  second.observe(s);
  s.particles.position[s.particles.size() - 1][0] = kGate - 0.3;
  second.observe(s);
  EXPECT_NEAR(second.volume(), -1e-4, 1e-15);
  s.particles.position[s.particles.size() - 1][0] = kGate + 0.3;
  second.observe(s);
  EXPECT_EQ(second.volume(), 0.0);
}

TEST(OvertoppingGate, ParticleRemovedAfterCrossingStillCounts) {
  State s = seaward_state(5);
  OvertoppingGate gate("gate", kGate);
  gate.observe(s);
  s.particles.position[3][0] = kGate + 0.1;
  gate.observe(s);
  const Real crossed = volume_of(s, 3);
  std::vector<char> flag(s.particles.size(), 0);
  flag[3] = 1;  // leaves through an open side
  s.particles.remove_if(flag);
  gate.observe(s);
  EXPECT_NEAR(gate.volume(), crossed, 1e-15);
}

TEST(OvertoppingGate, StorageOrderDoesNotChangeTheSum) {
  // The same crossings seen with the particles in two different orders (as after two different
  // cell sorts) give the same bits: credits are held and summed by particle id.
  State a = seaward_state(200);
  State b = a;
  std::vector<Index> order(b.particles.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  b.particles.permute(order);
  OvertoppingGate ga("a", kGate), gb("b", kGate);
  ga.observe(a);
  gb.observe(b);
  for (State* s : {&a, &b})
    for (std::size_t i = 0; i < s->particles.size(); ++i)
      if (s->particles.id[i] % 3 == 0 && s->particles.kind[i] == ParticleKind::Fluid) s->particles.position[i][0] += 1.0;
  ga.observe(a);
  gb.observe(b);
  EXPECT_GT(ga.volume(), 0.0);
  EXPECT_EQ(ga.volume(), gb.volume());
}
