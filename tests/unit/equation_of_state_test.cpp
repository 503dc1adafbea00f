// Tait equation of state and its inverse.
#include <gtest/gtest.h>

#include "solver/equation_of_state.h"

using namespace overtop::solver;

TEST(EquationOfState, TaitPressureAndInverse) {
  const EquationOfState eos(1000.0, 20.0);
  EXPECT_DOUBLE_EQ(eos.b(), 20.0 * 20.0 * 1000.0 / 7.0);
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  // 1 % compression: p = B (1.01^7 − 1).
  EXPECT_NEAR(eos.pressure(1010.0), eos.b() * (std::pow(1.01, 7.0) - 1.0), 1e-9);
  for (Real p : {-2000.0, 0.0, 500.0, 2943.0, 1e4}) EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-7);
  // Small compressions: dp/dρ = c0².
  EXPECT_NEAR((eos.pressure(1000.001) - eos.pressure(999.999)) / 0.002, 400.0, 1e-3);
}
