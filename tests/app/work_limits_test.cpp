// Limits on the work a preset may ask for (issue 27 part 2), each refused before anything runs
// with its estimate in the message: a tiny dt_max or a huge viscosity (too many time steps), a
// huge Poisson iteration cap, a self-intersecting fluid polygon whose signed area cancels (the
// particle estimate must count what the fill makes), a sliver polygon with a vast bounding box.
#include <gtest/gtest.h>

#include <climits>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>

#include <fmt/format.h>

#include "app/preset/preset_loader.h"
#include "tests/support/minimal_preset.h"
#include "solver/case_builder.h"
#include "solver/spec_check.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::load_patched;

std::string problems(const json& patch) { return format_problems(load_patched(patch).problems); }

void expect_has(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "missing: " << part << "\nin: " << text;
}

}  // namespace

// One bad value repeated over a long polyline (the reader's "[x, y]" and check()'s "a point
// different from the one before"): a few lines, then a count, and no time quadratic in the points
// (20000 took 80 s when each check() problem was compared with every reader problem).
TEST(WorkLimits, TheSameProblemAtManyPointsIsShownOnceAndCounted) {
  for (std::size_t n : {std::size_t{8}, std::size_t{2000}, std::size_t{20000}}) {
    json nulls = json::array(), repeats = json::array();
    for (std::size_t i = 0; i < n; ++i) {
      nulls.push_back({nullptr, 1.0});
      repeats.push_back({0.1, 0.1});
    }
    for (const json& points : {nulls, repeats}) {
      const LoadResult r = load_patched({{"walls", json::array({{{"points", points}}})}});
      ASSERT_FALSE(r.ok());
      const std::string text = format_problems(r.problems);
      EXPECT_LE(r.problems.size(), 8u) << text;
      expect_has(text, "cases/x.json: /walls/0/points: expected ");
      expect_has(text, fmt::format("found the same at {} more elements of this array (the first 5 are above)",
                                   points == nulls ? n - 5 : n - 6));
    }
  }
  // Problems at different arrays, or different problems, are each shown.
  const std::string two = problems(json::parse(R"({"walls": [{"points": [[null, 1], [0, 0], [null, 2]]},
                                                              {"points": [[0, 0], [null, 3]]}]})"));
  expect_has(two, "/walls/0/points/0: expected [x, y]");
  expect_has(two, "/walls/0/points/2: expected [x, y]");
  expect_has(two, "/walls/1/points/1: expected [x, y]");
}

// minimal.json runs 0.1 s: 1e8 steps allow dt_max down to 1e-9 s.
TEST(WorkLimits, TinyDtMaxIsRefusedWithTheStepCount) {
  for (double dt_max : {5e-10, 1e-12, 1e-300}) {
    const std::string p = problems({{"solver", {{"dt_max", dt_max}}}});
    expect_has(p, "cases/x.json: /solver/dt_max: expected a number >= duration / 1e+08 = 1e-09 s (at most 1e+08 time "
                  "steps), found " + fmt::format("{}", dt_max) + " s (" + fmt::format("{:.3g}", 0.1 / dt_max) +
                  " steps for 0.1 s)");
  }
  for (double dt_max : {1e-9, 1e-6, 1e-3}) EXPECT_TRUE(load_patched({{"solver", {{"dt_max", dt_max}}}}).ok()) << dt_max;
}

// The viscous condition 0.125 h²/ν with h = 1.3 dr0 = 0.013 m: ν above 21125 m²/s needs more than
// 1e8 steps in 0.1 s. Blamed on the key that set it.
TEST(WorkLimits, HugeViscosityIsRefusedWithTheStepCount) {
  for (double nu : {3e4, 1e10, 1e300}) {
    expect_has(problems({{"solver", {{"nu_water", nu}}}}),
               "cases/x.json: /solver/nu_water: expected a viscosity of at most 2.11e+04 m^2/s (the viscous time step "
               "0.125 h^2/nu, h = 0.013 m, allows at most 1e+08 steps in 0.1 s), found " + fmt::format("{:g}", nu));
    expect_has(problems({{"surface_viscosity", {{"enabled", true}, {"nu", nu}}}}),
               "cases/x.json: /surface_viscosity/nu: expected a viscosity of at most 2.11e+04 m^2/s");
  }
  // C_S · dr0 · sqrt(g d) = 1e9 · 0.01 · sqrt(9.81 · 0.3) ≈ 1.7e7 m²/s.
  expect_has(problems({{"surface_viscosity", {{"enabled", true}, {"coefficient", 1e9}, {"reference_depth", 0.3}}}}),
             "cases/x.json: /surface_viscosity/coefficient: expected a viscosity of at most 2.11e+04 m^2/s");
  for (double nu : {1e-6, 1.0, 2e4}) EXPECT_TRUE(load_patched({{"solver", {{"nu_water", nu}}}}).ok()) << nu;
}

TEST(WorkLimits, HugePoissonIterationCapIsRefusedWithTheTimeItWouldTake) {
  for (long long n : {1000001LL, 1000000000LL, static_cast<long long>(INT_MAX)}) {
    const std::string p = problems({{"solver", {{"scheme", "isph"}, {"ppe", {{"max_iterations", n}}}}}});
    expect_has(p, "cases/x.json: /solver/ppe/max_iterations: expected an integer in [1, 1e+06] (BiCGSTAB iterations "
                  "per step; converged solves take tens to hundreds), found " + std::to_string(n) +
                  " (a step that does not converge would take about ");
  }
  EXPECT_TRUE(load_patched({{"solver", {{"scheme", "isph"}, {"ppe", {{"max_iterations", 1000000}}}}}}).ok());
}

// The estimate against what the fill really makes, for outlines whose signed area cancels in
// part (bow ties, a zigzag, a pentagram whose even-odd fill leaves its centre empty) and simple
// ones. Within 2 %: the estimate takes the fill's own rows, so only the row ends differ.
TEST(WorkLimits, ParticleEstimateCountsWhatTheFillMakes) {
  const std::vector<std::vector<solver::Vec2>> outlines{
      {{0, 0}, {0.4, 0.3}, {0.4, 0}, {0, 0.1}},            // bow tie, lobes 0.005 and 0.045 m²
      {{0, 0}, {0.4, 0.3}, {0.4, 0}, {0, 0.29}},           // nearly symmetric: signed area 0.002 m²
      {{0, 0}, {0.5, 0.3}, {0.1, 0.3}, {0.5, 0}, {0.3, 0.4}, {0.1, 0}},  // zigzag crossing itself
      {{0.3, 0.4}, {0.12, 0.0}, {0.58, 0.25}, {0.02, 0.25}, {0.48, 0.0}},  // pentagram
      {{0, 0}, {0.5, 0}, {0.5, 0.3}, {0.25, 0.1}, {0, 0.3}},             // simple, concave
  };
  for (std::size_t k = 0; k < outlines.size(); ++k) {
    solver::CaseSpec spec;
    spec.dr0 = 0.002;
    spec.domain = {solver::Vec2(-0.1, -0.1), solver::Vec2(0.7, 0.5)};
    spec.fluid.push_back({std::nullopt, outlines[k]});
    std::size_t filled = 0;
    for (const auto& block : solver::fluid_points_by_block(spec)) filled += block.size();
    ASSERT_GT(filled, 1000u) << k;
    const double estimate = solver::estimated_particle_count(spec);
    EXPECT_NEAR(estimate / static_cast<double>(filled), 1.0, 0.02) << "outline " << k << ": " << estimate << " vs " << filled;
  }
}

// Through the loader: at dr0 = 1e-4 m the nearly symmetric bow tie fills about 5.9e6 lattice
// points (its signed area would say 2e5), the symmetric one 1.2e7 (signed area 0, which was
// refused as "an area of 0" though the fill takes both lobes): both over the 5e6 limit.
TEST(WorkLimits, SelfIntersectingPolygonOverTheParticleLimitIsRefused) {
  for (const json& polygon : {json{{0, 0}, {0.4, 0.3}, {0.4, 0}, {0, 0.29}},
                              json{{0, 0}, {0.6, 0.4}, {0, 0.4}, {0.6, 0}}}) {  // signed area 0
    const std::string p = problems({{"dr0", 1e-4}, {"fluid", {{{"polygon", polygon}}}}});
    expect_has(p, "cases/x.json: /dr0: expected a spacing giving at most 5e+06 particles");
  }
}

TEST(WorkLimits, SliverPolygonWithAVastBoundingBoxIsRefused) {
  for (double dr0 : {2e-5, 1e-5}) {
    const std::string p =
        problems({{"dr0", dr0}, {"fluid", {{{"polygon", {{0, 0}, {0.6, 0.4}, {0.6, 0.3999}}}}}}});
    expect_has(p, "cases/x.json: /fluid/0/polygon: expected a polygon whose bounding box holds at most 1e+08 "
                  "lattice points at dr0 = " + fmt::format("{}", dr0) + " m");
  }
}

}  // namespace overtop::app

namespace overtop::app {

// Computed coordinates and distances in messages read without rounding noise
// (0.007000000000000001, 0.020999999999999998 before), for several spacings.
TEST(MessageNumbers, ComputedCoordinatesCarryNoRoundingNoise) {
  for (const auto& [lo, dr0, expected] : {std::tuple{-0.0105, 0.007, "[-0.007, 0.0035] among the wall's particles, 0.007 m"},
                                          std::tuple{-0.0315, 0.021, "[-0.021, 0.0105] among the wall's particles, 0.021 m"},
                                          std::tuple{-0.0165, 0.011, "[-0.011, 0.0055] among the wall's particles, 0.011 m"}}) {
    const std::string p = problems({{"dr0", dr0}, {"fluid", {{{"box", {{"min", {lo, 0.0}}, {"max", {0.2, 0.3}}}}}}}});
    expect_has(p, expected);
    EXPECT_EQ(p.find("0000000"), std::string::npos) << p;
    EXPECT_EQ(p.find("9999999"), std::string::npos) << p;
  }
}

}  // namespace overtop::app
