// Geometry and physics checks (solver::check) as the user sees them through the preset loader,
// plus check() on a hand-made CaseSpec, which needs no JSON.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "app/preset/preset_loader.h"
#include "tests/support/minimal_preset.h"
#include "solver/spec_check.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::load_patched;

std::string problems(const json& patch) { return format_problems(load_patched(patch).problems); }

TEST(PresetCheck, FluidOutsideDomain) {
  EXPECT_EQ(problems({{"fluid", {{{"box", {{"min", {0, 0}}, {"max", {0.2, 0.5}}}}}}}}),
            "cases/x.json: /fluid/0/box: expected a box inside the domain [-0.05, -0.05] to [0.65, 0.45] (m), "
            "found [0, 0] to [0.2, 0.5]\n");
  EXPECT_EQ(problems({{"fluid", {{{"polygon", {{0.1, 0}, {0.3, 0}, {0.3, 0.5}}}}}}}),
            "cases/x.json: /fluid/0/polygon/2: expected a point inside the domain [-0.05, -0.05] to "
            "[0.65, 0.45] (m), found [0.3, 0.5]\n");
}

TEST(PresetCheck, FluidOverlappingWall) {
  // A block reaching into the left wall's particle layers (lattice points 7 mm deep behind it).
  EXPECT_EQ(problems({{"fluid", {{{"box", {{"min", {-0.012, 0}}, {"max", {0.2, 0.3}}}}}}}}),
            "cases/x.json: /fluid/0/box: expected fluid on the open side of the walls (lattice points within "
            "dr0/2 = 0.005 m of a wall are left out; none may lie among a wall's particle layers), found the "
            "fluid point [-0.007, 0.005] among the wall's particles, 0.007 m on its right-hand side (a wall "
            "lays its layers on the right, walking from its first point to its last: reverse its points?) "
            "(wall 0, segment 0)\n");
}

TEST(PresetCheck, RunupProbeNeedsASlopingStructure) {
  // A run must not silently go without a probe the preset asks for: a run-up gauge has no face
  // to watch without a sloping structure. An overtopping gate at a given x needs nothing else.
  EXPECT_EQ(problems({{"probes", {{{"name", "r"}, {"type", "runup"}}}}}),
            "cases/x.json: /probes/0/type: expected a \"runup\" probe only with a sloping structure "
            "(structure.type \"sloping\"), found no structure\n");
  EXPECT_EQ(problems({{"probes", {{{"name", "q"}, {"type", "overtopping_gate"}, {"x", 0.3}}}}}), "");
}

TEST(PresetCheck, LatticePointsWithinHalfASpacingOfAWallAreLeftOut) {
  // Since the case builder drops lattice points closer than dr0/2 to a wall (issue 10: a fluid
  // polygon drawn along a slope), a box ending 2 mm past the left wall line is accepted; and a
  // polygon whose lower edge is a 1:3 slope wall.
  EXPECT_TRUE(load_patched({{"fluid", {{{"box", {{"min", {-0.002, 0}}, {"max", {0.2, 0.3}}}}}}}}).ok());
  EXPECT_TRUE(load_patched({{"walls", {{{"points", {{0, 0.4}, {0, 0}, {0.6, 0.2}, {0.6, 0.4}}}}}},
                            {"fluid", {{{"polygon", {{0, 0}, {0.6, 0.2}, {0.6, 0.3}, {0, 0.3}}}}}}})
                  .ok());
}

TEST(PresetCheck, FluidOnTheWallParticleSide) {
  // The tank drawn the other way round puts its wall layers inside the water.
  EXPECT_EQ(problems({{"walls", {{{"points", {{0.6, 0.4}, {0.6, 0}, {0, 0}, {0, 0.4}}}}}}}),
            "cases/x.json: /fluid/0/box: expected fluid on the open side of the walls (lattice points within "
            "dr0/2 = 0.005 m of a wall are left out; none may lie among a wall's particle layers), found the "
            "fluid point [0.005, 0.005] among the wall's particles, "
            "0.005 m on its right-hand side (a wall lays its layers on the right, walking from its first "
            "point to its last: reverse its points?) (wall 0, segment 1)\n");
}

TEST(PresetCheck, FluidTouchingWallsIsFine) {
  // The minimal preset's column stands in the tank's corner, touching two walls.
  EXPECT_TRUE(load_patched(json::object()).ok());
  // A polygon along the bed, ending on the right wall.
  EXPECT_TRUE(load_patched({{"fluid", {{{"polygon", {{0, 0}, {0.6, 0}, {0.6, 0.1}, {0, 0.2}}}}}}}).ok());
}

TEST(PresetCheck, FluidNotAWholeNumberOfRowsRunsWithAWarning) {
  // 0.3 m at dr0 = 0.007 is 42.86 rows: 42 rows fill 0.294 m. The box's 0.2 m width is 28.57
  // columns; a polygon's width is not checked (it often ends on a slope).
  LoadResult r = load_patched({{"dr0", 0.007}});
  ASSERT_TRUE(r.ok()) << format_problems(r.problems);
  EXPECT_EQ(format_warnings(r.warnings),
            "warning: cases/x.json: /fluid/0/box: expected a height that is a whole number of dr0 = 0.007 m "
            "(blocks fill whole rows), found 0.3 m, 42.8571 rows: the fluid fills 0.294 m, 0.006 m short, so the "
            "water starts that much below its still level and wave gauges read that much low; dr0 = 0.0069767 or "
            "0.0071428 fills it\n"
            "warning: cases/x.json: /fluid/0/box: expected a width that is a whole number of dr0 = 0.007 m "
            "(blocks fill whole columns), found 0.2 m, 28.5714 columns: the fluid fills 0.196 m, 0.004 m short; "
            "dr0 = 0.0068965 or 0.0071428 fills it\n");
  // The dr0 it suggests fills both sides (rounded up, 0.007143 filled one row less), and a shortfall
  // under a thousandth of a row is not worth a warning.
  LoadResult suggested = load_patched({{"dr0", 0.0071428}});
  ASSERT_TRUE(suggested.ok()) << format_problems(suggested.problems);
  EXPECT_EQ(format_warnings(suggested.warnings), "");
  LoadResult polygon = load_patched({{"dr0", 0.007}, {"fluid", {{{"polygon", {{0, 0}, {0.2, 0}, {0.2, 0.294}, {0, 0.294}}}}}}});
  ASSERT_TRUE(polygon.ok()) << format_problems(polygon.problems);
  EXPECT_EQ(format_warnings(polygon.warnings), "");
  EXPECT_EQ(format_warnings(load_patched({}).warnings), "");
}

TEST(PresetCheck, ProbeOutsideDomain) {
  EXPECT_EQ(problems({{"probes", {{{"name", "p"}, {"type", "pressure"}, {"position", {1, 0.1}}}}}}),
            "cases/x.json: /probes/0/position: expected a point inside the domain [-0.05, -0.05] to "
            "[0.65, 0.45] (m), found [1, 0.1]\n");
  EXPECT_EQ(problems({{"probes", {{{"name", "g"}, {"type", "wave_gauge"}, {"x", -1}}}}}),
            "cases/x.json: /probes/0/x: expected an x inside the domain [-0.05, 0.65] (m), found -1\n");
}

TEST(PresetCheck, ProbeNamesAreUnique) {
  json probe = {{"name", "p"}, {"type", "pressure"}, {"position", {0.1, 0.1}}};
  EXPECT_EQ(problems({{"probes", {probe, probe}}}),
            "cases/x.json: /probes/1/name: expected a name no earlier probe uses, found \"p\" (also probe 0)\n");
}

TEST(PresetCheck, SoundSpeedBelowTenTimesFlowSpeed) {
  // H = 0.3 m: sqrt(2 g H) = 2.43 m/s.
  EXPECT_EQ(problems({{"solver", {{"c0", 5}}}}),
            "cases/x.json: /solver/c0: expected 0 (automatic) or at least 10 sqrt(2 g H) = 24.3 m/s "
            "(H = 0.3 m), found 5\n");
  EXPECT_TRUE(load_patched({{"solver", {{"c0", 25}}}}).ok());
  EXPECT_TRUE(load_patched({{"solver", {{"c0", 0}}}}).ok());
}

TEST(PresetCheck, OutOfRangeSolverValues) {
  EXPECT_EQ(problems({{"solver", {{"h_over_dr0", 4}, {"cfl", 0}, {"density_diffusion", {{"delta", 2}}}}}}),
            "cases/x.json: /solver/h_over_dr0: expected a number in [1, 3], found 4\n"
            "cases/x.json: /solver/cfl: expected a number in (0, 1], found 0\n"
            "cases/x.json: /solver/density_diffusion/delta: expected a number in [0, 1], found 2\n");
}

TEST(PresetCheck, SurfaceViscosityNeedsExactlyOneValue) {
  EXPECT_EQ(problems({{"surface_viscosity", {{"enabled", true}}}}),
            "cases/x.json: /surface_viscosity: expected \"nu\" (m^2/s) or \"coefficient\" when enabled, found neither\n");
  EXPECT_EQ(problems({{"surface_viscosity", {{"enabled", true}, {"nu", 1e-3}, {"coefficient", 0.1},
                                             {"reference_depth", 0.3}}}}),
            "cases/x.json: /surface_viscosity: expected \"nu\" or \"coefficient\", not both, found both\n");
  EXPECT_EQ(problems({{"surface_viscosity", {{"enabled", true}, {"coefficient", 0.1}}}}),
            "cases/x.json: /surface_viscosity/reference_depth: expected a number > 0 (m) when \"coefficient\" "
            "is given, found 0\n");
  EXPECT_TRUE(load_patched({{"surface_viscosity", {{"enabled", true}, {"nu", 1e-3}}}}).ok());
}

TEST(PresetCheck, ShapesNeedEnoughPoints) {
  EXPECT_EQ(problems({{"walls", {{{"points", {{0, 0}}}}}}}),
            "cases/x.json: /walls/0/points: expected at least 2 points [[x, y], ...], found 1 point\n");
  EXPECT_EQ(problems({{"fluid", {{{"polygon", {{0.1, 0.1}, {0.2, 0.1}}}}}}}),
            "cases/x.json: /fluid/0/polygon: expected at least 3 points [[x, y], ...], found 2 points\n");
  EXPECT_EQ(problems({{"fluid", {{{"box", {{"min", {0.2, 0}}, {"max", {0.1, 0.3}}}}}}}}),
            "cases/x.json: /fluid/0/box: expected min < max in x and y (m), found min [0.2, 0], max [0.1, 0.3]\n");
  EXPECT_EQ(problems({{"fluid", {json::object()}}}),
            "cases/x.json: /fluid/0: expected either \"box\" or \"polygon\", found neither\n");
}

TEST(SpecCheck, HandMadeSpecNeedsNoJson) {
  solver::CaseSpec spec;
  spec.domain = {solver::Vec2(0, 0), solver::Vec2(1, 1)};
  spec.fluid.push_back({solver::Box{solver::Vec2(0, 0), solver::Vec2(0.5, 0.5)}, {}});
  EXPECT_TRUE(solver::check(spec).empty());
  EXPECT_NEAR(solver::estimated_particle_count(spec), 0.25 / (0.01 * 0.01), 1e-6);

  spec.duration = -1;
  std::vector<solver::SpecProblem> found = solver::check(spec);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].path, "/duration");
  EXPECT_EQ(found[0].expected, "a number > 0 (s)");
  EXPECT_EQ(found[0].found, "-1");
}

TEST(PresetCheck, FluidBlocksThatHoldNothingOrOverlapAreRefused) {
  const json base = {{"box", {{"min", {0, 0}}, {"max", {0.2, 0.3}}}}};
  auto with = [&](const json& second) { return problems({{"fluid", json::array({base, second})}}); };
  // Smaller than one cell; thinner than a cell; cut away by the initial wave's trough is not
  // tried here. Each names its block.
  const std::string empty = "cases/x.json: /fluid/1/box: expected a block holding at least one particle at dr0 = "
                            "0.01 m (lattice points (i + 1/2) dr0 inside it, dr0/2 clear of every wall), found none ";
  EXPECT_EQ(with({{"box", {{"min", {0.3, 0.2}}, {"max", {0.304, 0.204}}}}}), empty + "(it spans 0.004 x 0.004 m)\n");
  EXPECT_EQ(with({{"box", {{"min", {0.3, 0.0}}, {"max", {0.5, 0.008}}}}}), empty + "(it spans 0.2 x 0.008 m)\n");
  EXPECT_EQ(with({{"polygon", {{0.3, 0.1}, {0.5, 0.1}, {0.5, 0.104}}}}),
            "cases/x.json: /fluid/1/polygon: expected a block holding at least one particle at dr0 = 0.01 m (lattice "
            "points (i + 1/2) dr0 inside it, dr0/2 clear of every wall), found none (it spans 0.2 x 0.004 m)\n");
  // On the same lattice points, shifted by less than dr0/2, a polygon over a box.
  const std::string overlap = "cases/x.json: /fluid/1/box: expected a block that does not overlap /fluid/0 "
                              "(particles closer than dr0/2 to another's double the water's mass there), found the "
                              "particle ";
  EXPECT_EQ(with({{"box", {{"min", {0.1, 0}}, {"max", {0.3, 0.2}}}}}).rfind(overlap, 0), 0u);
  EXPECT_EQ(with({{"box", {{"min", {0.192, 0.1}}, {"max", {0.3, 0.2}}}}}).rfind(overlap, 0), 0u);
  EXPECT_EQ(with({{"polygon", {{0.15, 0.0}, {0.3, 0.0}, {0.3, 0.2}}}}).find("/fluid/1/polygon: expected a block that "
                                                                           "does not overlap /fluid/0"),
            14u);
  // Side by side, sharing an edge, is fine.
  EXPECT_EQ(with({{"box", {{"min", {0.2, 0}}, {"max", {0.3, 0.2}}}}}), "");
}

TEST(PresetCheck, AWallWhollyOutsideTheDomainIsRefused) {
  const json tank = {{"points", {{0, 0.4}, {0, 0}, {0.6, 0}, {0.6, 0.4}}}};
  // A bed written in centimetres: 100 times too far.
  EXPECT_EQ(problems({{"walls", json::array({tank, {{"points", {{0, 30}, {60, 30}}}}})}}),
            "cases/x.json: /walls/1/points: expected a wall that reaches the domain [-0.05, -0.05] to [0.65, 0.45] "
            "(m), within its layers' thickness, found a polyline lying wholly outside it, [0, 30] … [60, 30]\n");
  // Crossing the domain with no point inside it, and lying just outside its edge (where the solver
  // puts wall layers), are walls that reach it.
  EXPECT_EQ(problems({{"walls", json::array({tank, {{"points", {{-1, 0.42}, {2, 0.42}}}}})}}), "");
  EXPECT_EQ(problems({{"walls", json::array({tank, {{"points", {{0.67, 0}, {0.67, 0.4}}}}})}}), "");
}

TEST(PresetCheck, AWallLaidOverAnotherIsRefusedButWallsMeetingAtACornerAreNot) {
  const json tank = {{"points", {{0, 0.4}, {0, 0}, {0.6, 0}, {0.6, 0.4}}}};
  EXPECT_EQ(problems({{"walls", json::array({tank, tank})}}),
            "cases/x.json: /walls/1/points: expected a wall that does not lie along /walls/0 (its particle layers "
            "would stack on that wall's), found 438 of its 438 particles within dr0/2 of that wall's\n");
  // Along part of the bed only.
  EXPECT_NE(problems({{"walls", json::array({tank, {{"points", {{0.1, 0}, {0.5, 0}}}}})}}).find("/walls/1/points"),
            std::string::npos);
  // The same tank as three walls meeting at its corners.
  EXPECT_EQ(problems({{"walls", json::array({{{"points", {{0, 0.4}, {0, 0}}}},
                                             {{"points", {{0, 0}, {0.6, 0}}}},
                                             {{"points", {{0.6, 0}, {0.6, 0.4}}}}})}}),
            "");
}

TEST(PresetCheck, InputThatWouldBlowUpAtTheFirstStepIsRefused) {
  // No gravity and the automatic sound speed: c0 = 0, no pressure at all.
  EXPECT_EQ(problems({{"gravity", {0, 0}}}),
            "cases/x.json: /solver/c0: expected a sound speed > 0 (m/s): with gravity [0, 0] the automatic one, 10 "
            "sqrt(2 |g| H), is 0, found 0 (automatic)\n");
  EXPECT_TRUE(load_patched({{"gravity", {0, 0}}, {"solver", {{"c0", 20}}}}).ok());
  EXPECT_EQ(problems({{"solver", {{"c0", 1e200}}}}),
            "cases/x.json: /solver/c0: expected 0 (automatic) or at most 100000 m/s (WCSPH takes about 10 times the "
            "fastest flow; water's real sound speed is 1500 m/s), found 1e+200\n");
  for (double rho0 : {1e-9, 0.5, 1e7, 1e300})
    EXPECT_EQ(problems({{"solver", {{"rho0", rho0}}}}),
              "cases/x.json: /solver/rho0: expected a liquid's density in [1, 1e+05] (kg/m^3; water 1000), found " +
                  fmt::format("{}", rho0) + "\n");
  EXPECT_EQ(problems({{"gravity", {0, -1e300}}}),
            "cases/x.json: /gravity: expected [gx, gy] (m/s^2) of magnitude at most 1000 (Earth: 9.81), found [0, "
            "-1e+300]\n");
}

TEST(PresetCheck, ADomainPastAThousandKilometresIsRefused) {
  for (double far : {2e6, 1e40, 1e300})
    EXPECT_EQ(problems({{"domain", {{"min", {-0.05, -0.05}}, {"max", {far, 0.45}}}}}),
              "cases/x.json: /domain: expected min and max within +-1e+06 m, found min [-0.05, -0.05], max [" +
                  fmt::format("{}", far) + ", 0.45]\n");
  EXPECT_TRUE(load_patched({{"domain", {{"min", {-0.05, -0.05}}, {"max", {1000.0, 0.45}}}}}).ok());
}

}  // namespace
}  // namespace overtop::app
