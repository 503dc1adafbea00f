// The preset keys of issue 26 (waves that keep their height): surface_viscosity.ramp_lattice,
// turbulence.wall_damping / van_driest_a and solver.kernel_correction, read and checked.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/preset/preset_loader.h"
#include "tests/support/minimal_preset.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::load_patched;

std::string problems(const LoadResult& r) { return format_problems(r.problems); }

TEST(FidelityKeys, DefaultsAreOff) {
  const LoadResult r = load_patched(json::object());
  ASSERT_TRUE(r.ok()) << problems(r);
  EXPECT_FALSE(r.preset->spec.surface_viscosity.ramp_relative);
  EXPECT_EQ(r.preset->spec.turbulence.wall_damping, solver::WallDamping::None);
  EXPECT_FALSE(r.preset->spec.solver.kernel_correction.enabled);
  EXPECT_EQ(r.preset->resolved["turbulence"]["wall_damping"], "none");
  EXPECT_EQ(r.preset->resolved["solver"]["kernel_correction"]["min_determinant"], 0.4);
  EXPECT_FALSE(r.preset->resolved["surface_viscosity"].contains("ramp_lattice"));
}

TEST(FidelityKeys, AreRead) {
  const LoadResult r = load_patched(
      {{"surface_viscosity", {{"ramp_lattice", {-0.1, 0.6}}}},
       {"turbulence", {{"wall_damping", "van_driest"}, {"van_driest_a", 25}}},
       {"solver", {{"kernel_correction", {{"enabled", true}, {"min_determinant", 0.5}}}}}});
  ASSERT_TRUE(r.ok()) << problems(r);
  EXPECT_TRUE(r.preset->spec.surface_viscosity.ramp_relative);
  EXPECT_EQ(r.preset->spec.surface_viscosity.ramp_lattice_full, -0.1);
  EXPECT_EQ(r.preset->spec.surface_viscosity.ramp_lattice_none, 0.6);
  EXPECT_FALSE(r.preset->resolved["surface_viscosity"].contains("ramp"));
  EXPECT_EQ(r.preset->spec.turbulence.wall_damping, solver::WallDamping::VanDriest);
  EXPECT_EQ(r.preset->spec.turbulence.van_driest_a, 25.0);
  EXPECT_TRUE(r.preset->spec.solver.kernel_correction.enabled);
  EXPECT_EQ(r.preset->spec.solver.kernel_correction.min_determinant, 0.5);
}

TEST(FidelityKeys, NullRampLatticeIsTheAbsoluteRamp) {
  // How a run gets the absolute ramp back on a preset that sets ramp_lattice.
  const LoadResult r = load_patched({{"surface_viscosity", {{"ramp_lattice", {-0.2, 0.72}}}}});
  ASSERT_TRUE(r.ok()) << problems(r);
  std::ifstream in(fs::path(OVERTOP_SOURCE_DIR) / "tests/app/data/minimal.json");
  std::stringstream text;
  text << in.rdbuf();
  json doc = json::parse(text.str());
  doc["surface_viscosity"] = {{"ramp_lattice", {-0.2, 0.72}}};
  const LoadResult off = load_preset_text(doc.dump(2), "cases/x.json", {"surface_viscosity.ramp_lattice=null"});
  ASSERT_TRUE(off.ok()) << problems(off);
  EXPECT_FALSE(off.preset->spec.surface_viscosity.ramp_relative);
  EXPECT_EQ(off.preset->resolved["surface_viscosity"]["ramp"], json::array({0.75, 0.95}));
}

TEST(FidelityKeys, BadValuesNameTheirPath) {
  EXPECT_EQ(problems(load_patched({{"surface_viscosity", {{"ramp_lattice", {0.8, 0.2}}}}})),
            "cases/x.json: /surface_viscosity/ramp_lattice: expected [f_full, f_none] with -5 < f_full < f_none < 5 "
            "(0: top-row kernel sum, 1: bulk), found [0.8, 0.2]\n");
  EXPECT_EQ(problems(load_patched({{"surface_viscosity", {{"ramp", {0.7, 0.9}}, {"ramp_lattice", {0, 0.7}}}}})),
            "cases/x.json: /surface_viscosity/ramp_lattice: expected \"ramp\" or \"ramp_lattice\", not both, found both\n");
  EXPECT_EQ(problems(load_patched({{"turbulence", {{"wall_damping", "lilly"}}}})),
            "cases/x.json: /turbulence/wall_damping: expected one of \"none\", \"van_driest\", found \"lilly\"\n");
  EXPECT_EQ(problems(load_patched({{"turbulence", {{"van_driest_a", 0}}}})),
            "cases/x.json: /turbulence/van_driest_a: expected a number in (0, 1000], found 0\n");
  EXPECT_EQ(problems(load_patched({{"solver", {{"kernel_correction", {{"min_determinant", 2}}}}}})),
            "cases/x.json: /solver/kernel_correction/min_determinant: expected a number in [0, 1], found 2\n");
  EXPECT_EQ(problems(load_patched({{"solver", {{"scheme", "isph"}, {"kernel_correction", {{"enabled", true}}}}}})),
            "cases/x.json: /solver/kernel_correction/enabled: expected false with \"scheme\": \"isph\" (WCSPH only), "
            "found true\n");
}

}  // namespace
}  // namespace overtop::app
