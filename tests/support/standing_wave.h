#pragma once
// The standing-wave measurements (tests/support/sloshing.h) on a run folder's gauge CSVs, for
// the validation test that runs the app's pipeline.
#include <string>
#include <utility>
#include <vector>

#include "tests/support/run_support.h"
#include "tests/support/sloshing.h"

namespace overtop::test {

inline SloshingRecord run_sloshing(std::vector<std::string> sets, const std::string& folder) {
  const auto dir = run_preset("standing_wave.json", std::move(sets), folder);
  return sloshing_record(read_csv(dir / "probes" / "left_gauge.csv"), read_csv(dir / "probes" / "right_gauge.csv"));
}

}  // namespace overtop::test
