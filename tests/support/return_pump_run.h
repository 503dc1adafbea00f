#pragma once
// The return pump's test case (issue 25 part 2): the CI-sized sloping seawall of
// tests/physics/overtopping_gate_basin_test.cpp with the crest at still water, pump on or off.
#include <string>
#include <vector>

namespace overtop::test {

inline std::vector<std::string> return_pump_short_flume(bool pump) {
  return {
      "dr0=0.02",
      "waves.paddle_x=0.7",
      "domain.min=[0.45, -0.1]",
      R"(walls=[{"points": [[0.7, 0.0], [1.0, 0.0], [1.8, 0.08]]}])",
      R"(fluid=[{"polygon": [[0.7, 0.0], [1.0, 0.0], [1.8, 0.08], [2.16, 0.2], [0.7, 0.2]]}])",
      R"(probes=[{"name": "g1", "type": "wave_gauge", "x": 0.8}, {"name": "g2", "type": "wave_gauge", "x": 0.86},
                 {"name": "g3", "type": "wave_gauge", "x": 0.95}, {"name": "toe", "type": "wave_gauge", "x": 1.75},
                 {"name": "gate", "type": "overtopping_gate"}])",
      "duration=5.3",
      "reflection_analysis.from_t=3",
      "structure.crest_height=0",
      // The return zone on the short flume's flat bed, clear of the absorber's gauge.
      "return_pump.x=[0.82, 0.98]",
      std::string("return_pump.enabled=") + (pump ? "true" : "false"),
  };
}

// Mean of v over the samples at t >= from.
inline double mean_from(const std::vector<double>& t, const std::vector<double>& v, double from) {
  double s = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from) s += v[i], ++n;
  return n ? s / n : 0.0;
}

}  // namespace overtop::test
