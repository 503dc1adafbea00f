#pragma once
// The CI-sized sloping seawall: `sloping_seawall.json` with the paddle moved to x = 0.7 m at
// dr0 = 2 cm, for 5.3 s (steady window from 1 s ramp + 1.19 s travel to the toe + 2 periods =
// 4.19 s: one whole wave). The three wave gauges are there because the preset's
// reflection_analysis names them; `toe_gauge` adds one at x = 1.75 m before the toe.
//
// The preset runs at h = 2 dr0 with the kernel correction and the lattice surface-viscosity ramp
// (issue 25 part 5, as the other wave presets); this flume keeps the settings it had before,
// h = 1.3 dr0, no correction, the plain ramp, because CI is near its 25 minutes: at the preset's
// settings the two physics tests on it took 36 s each instead of 18 (one thread; they pass there
// too, docs/validation.md §1.2). Their tolerances were set at these settings and are not moved.
#include <string>
#include <vector>

namespace overtop::test {

inline std::vector<std::string> short_seawall_flume(bool toe_gauge) {
  const std::string toe = toe_gauge ? R"({"name": "toe", "type": "wave_gauge", "x": 1.75}, )" : "";
  return {
      "dr0=0.02",
      "waves.paddle_x=0.7",
      "domain.min=[0.45, -0.1]",
      R"(walls=[{"points": [[0.7, 0.0], [1.0, 0.0], [1.8, 0.08]]}])",
      R"(fluid=[{"polygon": [[0.7, 0.0], [1.0, 0.0], [1.8, 0.08], [2.16, 0.2], [0.7, 0.2]]}])",
      R"(probes=[{"name": "g1", "type": "wave_gauge", "x": 0.8}, {"name": "g2", "type": "wave_gauge", "x": 0.86}, )"
      R"({"name": "g3", "type": "wave_gauge", "x": 0.95}, )" + toe + R"({"name": "gate", "type": "overtopping_gate"}])",
      "duration=5.3",
      "reflection_analysis.from_t=3",
      "solver.h_over_dr0=1.3",
      "solver.kernel_correction.enabled=false",
      "surface_viscosity.ramp_lattice=null",
  };
}

}  // namespace overtop::test
