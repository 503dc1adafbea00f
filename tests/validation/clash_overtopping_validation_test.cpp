// CLASH tests 103-015 and 103-016 (smooth 1:3 slope, flat foreshore, laboratory scale; issue 25
// part 6): the mean overtopping discharge q of a JONSWAP run of about 100 waves against the
// measured q of tests/data/clash_smooth_1to3_103-015_103-016.csv. Tolerance, from the issue and
// fixed before any run: q within a factor 1.5 of the measurement, with at least 100 waves in the
// report's window. The incident Hm0, Tp and T_m-1,0 at the gauges are printed beside the table's
// (not asserted: the run reports what the paddle made). Each run is 155–200 s of simulated time
// with about 14 000 particles: 3–4 hours of both cores of this 2-core machine. The durations hold
// 105 waves at the incident T_m02 the 2 cm runs make (1.36 s for 103-015), not the target's.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "tests/coastal/reference_csv.h"
#include "tests/support/run_support.h"

using namespace overtop::test;

namespace {

void check_clash(const std::string& test_name, const std::string& preset) {
  double measured = 0.0, hm0 = 0.0, tp = 0.0, tm10 = 0.0;
  for (const CsvRow& r : read_reference_csv("clash_smooth_1to3_103-015_103-016.csv"))
    if (r.at("Name") == test_name) {
      measured = std::stod(r.at("q [m3/s per m]"));
      hm0 = std::stod(r.at("Hm0_toe [m]"));
      tp = std::stod(r.at("Tp_toe [s]"));
      tm10 = std::stod(r.at("Tm-1,0_toe [s]"));
    }
  ASSERT_GT(measured, 0.0) << test_name;
  const auto dir = run_preset(preset, {}, "validation_" + preset.substr(0, preset.find('.')));
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  ASSERT_TRUE(summary.contains("overtopping")) << summary.dump(2);
  const nlohmann::json& o = summary["overtopping"];
  const double q = o["mean_q_m3_per_s_per_m"].get<double>();
  std::printf("validation CLASH %s: q = %.3g +- %.2g m3/s per m over %d waves (N_ow = %d), measured %.3g (ratio %.2f); "
              "incident Hm0 %.4f m (table %.3f), Tp %.3f s (%.3f), T_m-1,0 %.3f s (%.3f); EurOtop q %.3g\n",
              test_name.c_str(), q, o["mean_q_standard_error_m3_per_s_per_m"].get<double>(), o["waves"].get<int>(),
              o["overtopping_waves"].get<int>(), measured, q / measured, o.value("incident_hm0_m", 0.0), hm0,
              o.value("incident_tp_s", 0.0), tp, o.value("incident_tm10_s", 0.0), tm10,
              o["eurotop"]["q_m3_per_s_per_m"].get<double>());
  EXPECT_GE(o["waves"].get<int>(), 100);
  EXPECT_LT(q, 1.5 * measured);
  EXPECT_GT(q, measured / 1.5);
}

}  // namespace

TEST(ClashValidation, Test103_015) { check_clash("103-015", "clash_103_015.json"); }
TEST(ClashValidation, Test103_016) { check_clash("103-016", "clash_103_016.json"); }
