#pragma once
// The still-tank checks (tests/support/still_tank.h) on a run folder's bed_pressure.csv and
// diagnostics.csv, for the validation test that runs the app's pipeline.
#include <filesystem>

#include "tests/support/run_support.h"
#include "tests/support/still_tank.h"

namespace overtop::test {

inline void expect_still_tank(const std::filesystem::path& dir) {
  expect_still_tank(read_csv(dir / "probes" / "bed_pressure.csv"), read_csv(dir / "diagnostics.csv"));
}

}  // namespace overtop::test
