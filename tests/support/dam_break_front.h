#pragma once
// The Martin & Moyce front checks (tests/support/surge_front.h) on a run folder's
// probes/front.csv, for the validation tests that run the app's pipeline.
#include <filesystem>

#include "tests/support/run_support.h"
#include "tests/support/surge_front.h"

namespace overtop::test {

inline Front read_front(const std::filesystem::path& run_dir) {
  if (run_dir.empty() || !std::filesystem::exists(run_dir / "probes" / "front.csv")) return {};
  return front_from(read_csv(run_dir / "probes" / "front.csv"));
}

}  // namespace overtop::test
