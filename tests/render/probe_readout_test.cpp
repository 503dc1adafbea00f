// Probe read-outs name their probe and say what each number is, in its unit.
#include "render/probe_readout.h"

#include <gtest/gtest.h>

namespace overtop::render {
namespace {

TEST(ProbeReadout, EachProbeIsNamedWithItsSymbolsAndUnits) {
  const std::vector<solver::ProbeReading> readings{
      {"g1", "eta", "m", 0.0123},        {"g1", "surface_y", "m", 0.2123},
      {"toe", "eta", "m", -0.004},       {"toe", "surface_y", "m", 0.196},
      {"face_pressure", "pressure", "Pa", 812.4},
      {"gate", "volume", "m3/m", 1.25e-4}, {"gate", "discharge", "m2/s", 3.1e-5}};
  const std::vector<std::string> items = probe_readouts(readings);
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(items[0], "g1: η = 0.0123 m");
  EXPECT_EQ(items[1], "toe: η = -0.004 m");
  EXPECT_EQ(items[2], "face_pressure: p = 812 Pa");
  EXPECT_EQ(items[3], "gate: V = 0.000125 m³/m, q = 3.1e-05 m²/s");
}

TEST(ProbeReadout, UnknownLabelsAndUnitsAreKept) {
  EXPECT_EQ(probe_readouts({{"surge", "front x", "m", 0.8}}), std::vector<std::string>{"surge: front x = 0.8 m"});
  EXPECT_EQ(typeset_unit("m^2/s^2"), "m²/s²");
  EXPECT_EQ(typeset_unit("1/s"), "1/s");
  EXPECT_EQ(typeset_unit("Pa"), "Pa");
}

// The dam break's surge-front probe is named "front": its column's symbol "front x" is not
// said twice ("front: front x = 0.438 m" was what frames showed).
TEST(ProbeReadout, ASymbolRepeatingTheProbeNameSaysItOnce) {
  EXPECT_EQ(probe_readouts({{"front", "front_x", "m", 0.438}, {"front", "column_height", "m", 0.12}}),
            std::vector<std::string>{"front: x = 0.438 m, column h = 0.12 m"});
  EXPECT_EQ(probe_readouts({{"front", "front x", "m", 0.8}}), std::vector<std::string>{"front: x = 0.8 m"});
  EXPECT_EQ(probe_readouts({{"frontal", "front_x", "m", 0.8}}), std::vector<std::string>{"frontal: front x = 0.8 m"});
}

}  // namespace
}  // namespace overtop::render
