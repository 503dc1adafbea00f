#pragma once
// The return pump's test case (issue 25 part 2): the CI-sized sloping seawall of
// tests/support/short_seawall_flume.h (with a toe gauge) and the crest at still water, pump on or off.
#include <string>
#include <vector>

#include "tests/support/short_seawall_flume.h"

namespace overtop::test {

inline std::vector<std::string> return_pump_short_flume(bool pump) {
  std::vector<std::string> sets = short_seawall_flume(/*toe_gauge=*/true);
  sets.push_back("structure.crest_height=0");
  // The return zone on the short flume's flat bed, clear of the absorber's gauge.
  sets.push_back("return_pump.x=[0.82, 0.98]");
  sets.push_back(std::string("return_pump.enabled=") + (pump ? "true" : "false"));
  return sets;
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
