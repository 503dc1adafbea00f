// Particles: a start-of-step array the integrator does not keep is freed and stays empty through
// everything that resizes, reorders or removes particles, and through a restart.
#include <gtest/gtest.h>

#include <string>

#include "solver/particles.h"

namespace overtop::solver {
namespace {

Particles three_particles(StartOfStepArrays kept) {
  Particles p;
  p.keep_start_of_step(kept);
  for (int i = 0; i < 3; ++i)
    p.add(Vec2(0.1 * i, 0.0), Vec2(i, 0.0), 1000.0 + i, 0.1, ParticleKind::Fluid);
  return p;
}

std::string saved(const Particles& p) {
  StateWriter w;
  p.save_state(w);
  return w.bytes();
}

Particles restored(const std::string& bytes, StartOfStepArrays kept) {
  Particles p;
  p.keep_start_of_step(kept);
  StateReader r(bytes);
  p.restore_state(r);
  return p;
}

TEST(Particles, AStartOfStepArrayNotKeptStaysEmpty) {
  Particles p = three_particles({.position = false, .density = true});
  EXPECT_TRUE(p.position0.empty());
  EXPECT_EQ(p.density0.size(), 3u);
  EXPECT_EQ(p.velocity0.size(), 3u);

  p.permute({2, 0, 1});
  EXPECT_EQ(p.id, (std::vector<Index>{2, 0, 1}));
  EXPECT_EQ(p.density0, (std::vector<Real>{1002.0, 1000.0, 1001.0}));
  p.remove_if({0, 1, 0});
  EXPECT_EQ(p.id, (std::vector<Index>{2, 1}));
  p.resize(5);
  EXPECT_EQ(p.size(), 5u);
  EXPECT_EQ(p.density0.size(), 5u);
  EXPECT_TRUE(p.position0.empty());
}

TEST(Particles, ARestartFreesWhatTheSchemeDoesNotKeepWhateverTheFileHolds) {
  // Written by a run that kept every array, read by one that keeps no start-of-step density.
  const Particles full = three_particles({});
  const Particles p = restored(saved(full), {.position = true, .density = false});
  EXPECT_EQ(p.size(), 3u);
  EXPECT_EQ(p.position0, full.position0);
  EXPECT_TRUE(p.density0.empty());

  // And back: a file with the array freed restores into the same kind of run.
  const Particles q = restored(saved(p), {.position = true, .density = false});
  EXPECT_EQ(q.density, p.density);
  EXPECT_TRUE(q.density0.empty());

  // A kept array missing from the file is refused.
  EXPECT_THROW(restored(saved(p), {}), RestartError);
}

}  // namespace
}  // namespace overtop::solver
