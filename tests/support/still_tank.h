#pragma once
// The solver-core issue's still-tank checks on a finished still_water run, shared by the CI-sized
// physics test and the finer validation one, from the bed_pressure probe's series and the flow
// diagnostics however they were obtained (in memory, or a run folder's CSVs). Tolerances from that
// issue, fixed before any result: probe pressure within 2 % of ρg(η̄ − y_p) over t = 1.5–2 s, max
// speed after 1.5 s below 2 % of sqrt(gH), fluid volume within 0.5 %, no particle lost.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/support/table.h"

namespace overtop::test {

inline void expect_still_tank(const Table& probe, const Table& diag) {
  // Mean free-surface level: the water's volume over the tank's width (0.6 m), which is what the
  // particles' volumes add up to.
  const double level = mean_over(diag, "fluid_volume [m^2]", 1.5, 2.0) / 0.6;
  const double expected = 1000.0 * 9.81 * (level - 0.05);
  const double measured = mean_over(probe, "pressure [Pa]", 1.5, 2.0);
  double max_speed = 0.0;
  for (std::size_t i = 0; i < diag.rows(); ++i)
    if (diag["t [s]"][i] >= 1.5) max_speed = std::max(max_speed, diag["max_speed [m/s]"][i]);
  std::printf("still water: level %.5f m, probe %.2f Pa, rho g (eta - y) %.2f Pa, max speed after 1.5 s %.4f m/s\n",
              level, measured, expected, max_speed);
  EXPECT_NEAR(measured, expected, 0.02 * expected);
  EXPECT_LT(max_speed, 0.02 * std::sqrt(9.81 * 0.3));

  const double v0 = diag["fluid_volume [m^2]"].front(), v1 = diag["fluid_volume [m^2]"].back();
  EXPECT_NEAR(v1, v0, 0.005 * v0);
  EXPECT_EQ(diag["particles [-]"].front(), diag["particles [-]"].back());
  EXPECT_EQ(diag["removed [-]"].back(), 0.0);
}

}  // namespace overtop::test
