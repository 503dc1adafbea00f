// Issue 25's bad input: reflection_analysis gauges whose spacings make the Mansard & Funke fit
// singular at the peak period (all near multiples of half a wavelength) are refused by check with
// the reason; a usable spacing loads.
#include <gtest/gtest.h>

#include "app/preset/problem.h"
#include "tests/support/minimal_preset.h"

namespace overtop::app {
namespace {

nlohmann::json gauges(double x1, double x2, double x3) {
  return {{"waves", {{"type", "jonswap"}, {"height", 0.02}, {"period", 0.8}, {"depth", 0.3}, {"paddle_x", 0.3}}},
          {"probes",
           {{{"name", "g1"}, {"type", "wave_gauge"}, {"x", x1}},
            {{"name", "g2"}, {"type", "wave_gauge"}, {"x", x2}},
            {{"name", "g3"}, {"type", "wave_gauge"}, {"x", x3}}}},
          {"reflection_analysis", {{"gauges", {"g1", "g2", "g3"}}}}};
}

TEST(ReflectionGaugesCheck, SpacingsNearMultiplesOfHalfTheWavelengthAreRefused) {
  const LoadResult bad = test::load_patched(gauges(0.35, 0.36, 0.37));
  EXPECT_NE(format_problems(bad.problems)
                .find("cases/x.json: /reflection_analysis/gauges: expected three gauges whose spacings are not all "
                      "near multiples of half the peak wavelength, L/2 = "),
            std::string::npos)
      << format_problems(bad.problems);
  EXPECT_NE(format_problems(bad.problems).find("found spacings 0.01 m and 0.02 m"), std::string::npos);
  const LoadResult good = test::load_patched(gauges(0.35, 0.45, 0.6));
  EXPECT_TRUE(good.ok()) << format_problems(good.problems);
}

}  // namespace
}  // namespace overtop::app
