// Which members `overtop compare` makes, and how it refuses bad requests — no simulation runs.
#include "app/compare/plan.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "solver/spec.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;

const fs::path kStillWater = fs::path(OVERTOP_SOURCE_DIR) / "cases/still_water.json";

CompareRequest request(std::vector<std::string> sets = {}) {
  CompareRequest r;
  r.preset_file = kStillWater;
  r.sets = std::move(sets);
  return r;
}

TEST(ComparePlan, DefaultIsSurfaceViscosityOffThenOn) {
  const ComparePlanResult result = plan_compare(request({"dr0=0.02"}));
  ASSERT_TRUE(result.ok()) << format_problems(result.problems);
  const ComparePlan& plan = *result.plan;
  EXPECT_EQ(plan.kind, CompareKind::SurfaceViscosityOnOff);
  EXPECT_FALSE(plan.is_sweep());
  ASSERT_EQ(plan.members.size(), 2u);
  EXPECT_EQ(plan.members[0].label, "surface viscosity off");
  EXPECT_EQ(plan.members[0].slug, "sv-off");
  EXPECT_FALSE(plan.members[0].preset.spec.surface_viscosity.enabled);
  EXPECT_TRUE(plan.members[1].preset.spec.surface_viscosity.enabled);
  // ν_S = C_S dr0 sqrt(g d) = 0.1 · 0.02 · sqrt(9.81 · 0.3) = 3.43e-3 m²/s
  EXPECT_EQ(plan.members[1].label, "surface viscosity on (ν_S = 3.43·10⁻³ m²/s)");
  // The user's --set reaches every member; members write no video of their own.
  for (const CompareMember& m : plan.members) {
    EXPECT_DOUBLE_EQ(m.preset.spec.dr0, 0.02);
    EXPECT_FALSE(m.preset.output.video);
    EXPECT_EQ(m.preset.resolved["output"]["video"], false);
  }
  EXPECT_TRUE(plan.base.output.video);
  EXPECT_EQ(plan.base.spec.name, "still_water");
}

TEST(ComparePlan, NuSweepGivesOneMemberPerValueWithNuInPlaceOfTheCoefficient) {
  CompareRequest r = request();
  r.nu_s = "0, 0.0005,2e-3";
  const ComparePlanResult result = plan_compare(r);
  ASSERT_TRUE(result.ok()) << format_problems(result.problems);
  const ComparePlan& plan = *result.plan;
  EXPECT_EQ(plan.kind, CompareKind::SurfaceViscositySweep);
  EXPECT_EQ(plan.swept_key, "surface_viscosity.nu");
  ASSERT_EQ(plan.members.size(), 3u);
  EXPECT_FALSE(plan.members[0].preset.spec.surface_viscosity.enabled);
  EXPECT_EQ(plan.members[0].slug, "nu_s-0");
  EXPECT_EQ(plan.members[1].slug, "nu_s-0.0005");
  EXPECT_EQ(plan.members[2].slug, "nu_s-2e-3");
  EXPECT_DOUBLE_EQ(*plan.members[2].swept_value, 0.002);
  for (int k : {1, 2}) {
    const solver::SurfaceViscositySpec& sv = plan.members[k].preset.spec.surface_viscosity;
    EXPECT_TRUE(sv.enabled);
    EXPECT_FALSE(sv.coefficient.has_value());
    EXPECT_DOUBLE_EQ(solver::resolved_surface_viscosity(plan.members[k].preset.spec), *plan.members[k].swept_value);
    EXPECT_DOUBLE_EQ(sv.reference_depth, 0.3);  // the rest of the block is the preset's
  }
  EXPECT_EQ(plan.members[1].label, "surface viscosity on (ν_S = 5·10⁻⁴ m²/s)");
}

TEST(ComparePlan, KeySweepSetsTheKeyInEachMember) {
  CompareRequest r = request();
  r.sweep = "solver.cfl=0.1,0.2";
  const ComparePlanResult result = plan_compare(r);
  ASSERT_TRUE(result.ok()) << format_problems(result.problems);
  ASSERT_EQ(result.plan->members.size(), 2u);
  EXPECT_EQ(result.plan->members[0].label, "solver.cfl = 0.1");
  EXPECT_EQ(result.plan->members[0].slug, "solver.cfl-0.1");
  EXPECT_DOUBLE_EQ(result.plan->members[1].preset.spec.solver.cfl, 0.2);
  EXPECT_EQ(result.plan->swept_key, "solver.cfl");
}

TEST(ComparePlan, RefusesBadRequestsWithEveryProblem) {
  CompareRequest r = request();
  r.nu_s = "0,abc,-1";
  ComparePlanResult result = plan_compare(r);
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(format_problems(result.problems),
            "--nu-s: expected surface viscosities ν_S >= 0 (m^2/s), comma-separated, found \"abc\"\n"
            "--nu-s: expected surface viscosities ν_S >= 0 (m^2/s), comma-separated, found \"-1\"\n");

  r.nu_s = "0.001";
  EXPECT_EQ(format_problems(plan_compare(r).problems), "--nu-s: expected at least two values to compare, found \"0.001\"\n");

  r.nu_s.reset();
  r.sweep = "duration=1,2";
  EXPECT_NE(format_problems(plan_compare(r).problems).find("--sweep: expected a key other than output.*"),
            std::string::npos);
  r.sweep = "solver.cfl";
  EXPECT_EQ(format_problems(plan_compare(r).problems), "--sweep: expected key.path=v1,v2,..., found \"solver.cfl\"\n");
  // A bad value is the loader's usual line, once, naming the flag it came from.
  r.sweep = "solver.cfl=0.2,-3";
  result = plan_compare(r);
  ASSERT_EQ(result.problems.size(), 1u) << format_problems(result.problems);
  EXPECT_EQ(format_problem(result.problems[0]), "--sweep: /solver/cfl: expected a number in (0, 1], found -3");
  r.sweep = "solver.cfl=1e400,0.2";
  result = plan_compare(r);
  ASSERT_EQ(result.problems.size(), 1u) << format_problems(result.problems);
  EXPECT_EQ(format_problem(result.problems[0]),
            "--sweep: /solver/cfl: expected a number within the range of a double (magnitude below 1.8e308), "
            "found 1e400 (out of range)");
  r.sweep = "solver.nosuch=1,2";
  result = plan_compare(r);
  ASSERT_EQ(result.problems.size(), 1u) << format_problems(result.problems);
  EXPECT_EQ(result.problems[0].file, "--sweep");
  EXPECT_EQ(result.problems[0].pointer, "/solver/nosuch");
  // The user's own --set keeps its name beside a sweep.
  CompareRequest both = request({"solver.h_over_dr0=9"});
  both.sweep = "solver.cfl=0.1,0.2";
  result = plan_compare(both);
  ASSERT_EQ(result.problems.size(), 1u) << format_problems(result.problems);
  EXPECT_EQ(format_problem(result.problems[0]), "--set: /solver/h_over_dr0: expected a number in [1, 3], found 9");
  // A bad --set is reported once, from the preset itself, before any member is made.
  result = plan_compare(request({"dr0=-1"}));
  EXPECT_EQ(result.problems.size(), 1u) << format_problems(result.problems);
}

TEST(ComparePlan, OffAndOnWithoutASurfaceViscosityNamesTheBlockNotASet) {
  CompareRequest r;
  r.preset_file = fs::path(OVERTOP_SOURCE_DIR) / "tests/app/data/minimal.json";
  const ComparePlanResult result = plan_compare(r);
  EXPECT_EQ(format_problems(result.problems),
            r.preset_file.string() +
                ": /surface_viscosity: expected a surface viscosity (\"nu\" in m^2/s or \"coefficient\") for "
                "compare's \"on\" member, or --nu-s v1,v2,... to give them, found neither\n");
  r.nu_s = "0,0.001";
  EXPECT_TRUE(plan_compare(r).ok()) << format_problems(plan_compare(r).problems);
}

TEST(ComparePlan, SplitsValuesOutsideBracketsAndQuotes) {
  EXPECT_EQ(split_values("1, 2 ,3"), (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(split_values("[0.7,0.9],[0.6,0.8]"), (std::vector<std::string>{"[0.7,0.9]", "[0.6,0.8]"}));
  EXPECT_EQ(split_values("\"a,b\",c"), (std::vector<std::string>{"\"a,b\"", "c"}));
}

TEST(ComparePlan, FormatsValuesForPeople) {
  EXPECT_EQ(format_value(0.0), "0");
  EXPECT_EQ(format_value(0.3), "0.3");
  EXPECT_EQ(format_value(0.0005), "5·10⁻⁴");
  EXPECT_EQ(format_value(1e-6), "10⁻⁶");
  EXPECT_EQ(format_value(0.00343), "3.43·10⁻³");
  EXPECT_EQ(format_value(0.0099996), "10⁻²");
  EXPECT_EQ(format_value(25000.0), "2.5·10⁴");
  EXPECT_EQ(folder_slug("output.range=[0, 1]"), "output.range__0__1_");
  EXPECT_EQ(folder_slug("..x"), "x");
}

TEST(ComparePlan, CrestHeightSweepRunsSurfaceViscosityOffAndOnForEachCrest) {
  CompareRequest r;
  r.preset_file = fs::path(OVERTOP_SOURCE_DIR) / "cases/sloping_seawall.json";
  r.sweep = "structure.crest_height=0.03,0.06";
  const ComparePlanResult result = plan_compare(r);
  ASSERT_TRUE(result.ok()) << format_problems(result.problems);
  const ComparePlan& plan = *result.plan;
  ASSERT_EQ(plan.members.size(), 4u);
  const double crests[] = {0.03, 0.03, 0.06, 0.06};
  for (std::size_t k = 0; k < 4; ++k) {
    const CompareMember& m = plan.members[k];
    const bool on = k % 2 == 1;
    ASSERT_TRUE(m.preset.spec.structure.has_value());
    EXPECT_DOUBLE_EQ(m.preset.spec.structure->crest_height, crests[k]) << m.label;
    EXPECT_EQ(m.preset.spec.surface_viscosity.enabled, on) << m.label;
    EXPECT_DOUBLE_EQ(*m.swept_value, crests[k]);
    EXPECT_NE(m.label.find(on ? "surface viscosity on" : "surface viscosity off"), std::string::npos) << m.label;
    EXPECT_NE(m.slug.find(on ? "sv-on" : "sv-off"), std::string::npos) << m.slug;
  }
}

}  // namespace
}  // namespace overtop::app
