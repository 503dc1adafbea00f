// Fluid out of the domain: through an open side it is removed and counted; through a closed side
// it fails the run, but only once it is more than half a spacing past the side (fluid may touch
// a wall drawn on it).
#include "solver/integrity_check.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <string>

#include "solver/case_builder.h"

using namespace overtop::solver;

namespace {

CaseSpec block_in_a_box(bool open_top) {
  CaseSpec c;
  c.dr0 = 0.01;
  c.domain = Box{Vec2(0, 0), Vec2(1, 1)};
  c.fluid.push_back(FluidSpec{std::nullopt, {Vec2(0.1, 0.1), Vec2(0.3, 0.1), Vec2(0.3, 0.3), Vec2(0.1, 0.3)}});
  c.open_sides.top = open_top;
  return c;
}

// The case's particles after a step of 1e-4 s.
State stepped_state(const CaseSpec& c) {
  State s = build_initial_state(c);
  s.last_dt = 1e-4;
  return s;
}

}  // namespace

TEST(IntegrityCheck, FluidPastAnOpenTopIsRemovedAndCounted) {
  const CaseSpec c = block_in_a_box(true);
  State s = stepped_state(c);
  const std::size_t n = s.particles.size();
  ASSERT_GT(n, 2u);
  ASSERT_TRUE(is_fluid(s.particles.kind[0]));
  const IntegrityCheck check(c, 1e-4);
  s.particles.position[0] = Vec2(0.5, 1.0 + 1e-6);
  EXPECT_TRUE(check.check(s).ok());
  EXPECT_EQ(s.particles.size(), n - 1);
  EXPECT_EQ(s.removed, 1);
  // The others stay.
  EXPECT_TRUE(check.check(s).ok());
  EXPECT_EQ(s.particles.size(), n - 1);
}

TEST(IntegrityCheck, FluidPastAClosedTopFailsTheRunOnlyBeyondHalfASpacing) {
  const CaseSpec c = block_in_a_box(false);
  State s = stepped_state(c);
  const std::size_t n = s.particles.size();
  const IntegrityCheck check(c, 1e-4);
  s.particles.position[0] = Vec2(0.5, 1.0 + 0.4 * c.dr0);
  EXPECT_TRUE(check.check(s).ok());
  EXPECT_EQ(s.particles.size(), n);
  s.particles.position[0] = Vec2(0.5, 1.0 + 0.6 * c.dr0);
  const StepReport r = check.check(s);
  EXPECT_EQ(r.status, StepStatus::LeftDomain);
  EXPECT_NE(r.message.find("closed side"), std::string::npos) << r.message;
  EXPECT_EQ(s.removed, 0);
}

// The check looks at the particles in parallel: with several faults it still reports the first
// particle's, as a serial loop would, on any thread count, and removes nothing that step.
TEST(IntegrityCheck, ReportsTheLowestFaultyParticleWhateverTheThreadCount) {
  const CaseSpec c = block_in_a_box(true);
  State s = stepped_state(c);
  const std::size_t n = s.particles.size();
  ASSERT_GT(n, 300u);
  const IntegrityCheck check(c, 1e-4);
  s.particles.position[10] = Vec2(0.5, 1.0 + 1e-6);  // leaving through the open top
  s.particles.velocity[40][1] = std::nan("");
  s.particles.density[n - 1] = -1.0;
  const int before = omp_get_max_threads();
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    const StepReport r = check.check(s);
    EXPECT_EQ(r.status, StepStatus::NonFinite) << threads;
    EXPECT_NE(r.message.find("velocity is not finite"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("particle " + std::to_string(s.particles.id[40])), std::string::npos) << r.message;
    EXPECT_EQ(s.particles.size(), n);
  }
  omp_set_num_threads(before);
  s.particles.velocity[40][1] = 0.0;
  EXPECT_EQ(check.check(s).status, StepStatus::NonFinite);  // the density, last
  s.particles.density[n - 1] = 1000.0;
  EXPECT_TRUE(check.check(s).ok());
  EXPECT_EQ(s.particles.size(), n - 1);
}
