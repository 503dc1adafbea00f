// The enum name tables: every value of each enum has exactly one entry and every name is
// distinct, so name_of never falls back to the first entry and a preset word means one thing.
#include "solver/enum_names.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace overtop::solver {
namespace {

// `count`: the enum's number of values, from its last enumerator.
template <class E, std::size_t N>
void expect_one_entry_per_value(const std::array<EnumName<E>, N>& table, int count, const char* what) {
  EXPECT_EQ(static_cast<int>(N), count) << what;
  std::set<int> values;
  std::set<std::string> names;
  for (const EnumName<E>& e : table) {
    values.insert(static_cast<int>(e.value));
    names.insert(std::string(e.name));
    EXPECT_EQ(name_of(table, e.value), e.name) << what;
  }
  EXPECT_EQ(values.size(), N) << what;
  EXPECT_EQ(names.size(), N) << what;
  for (int v = 0; v < count; ++v) EXPECT_TRUE(values.count(v)) << what << " misses value " << v;
}

TEST(EnumNames, EachValueHasOneNameAndNamesAreDistinct) {
  expect_one_entry_per_value(kSchemeNames, static_cast<int>(SchemeKind::Isph) + 1, "scheme");
  expect_one_entry_per_value(kKernelNames, static_cast<int>(KernelKind::CubicSpline) + 1, "kernel");
  expect_one_entry_per_value(kIntegratorNames, static_cast<int>(IntegratorKind::Verlet) + 1, "integrator");
  expect_one_entry_per_value(kViscosityNames, static_cast<int>(ViscosityModel::Artificial) + 1, "viscosity");
  expect_one_entry_per_value(kPpeSourceNames, static_cast<int>(PpeSource::Mixed) + 1, "ppe source");
  expect_one_entry_per_value(kPreconditionerNames, static_cast<int>(PpePreconditioner::Diagonal) + 1, "precond");
  expect_one_entry_per_value(kFreeSurfacePressureNames, static_cast<int>(FreeSurfacePressure::AtParticle) + 1,
                             "free surface");
  expect_one_entry_per_value(kTurbulenceNames, static_cast<int>(TurbulenceModel::None) + 1, "turbulence");
  expect_one_entry_per_value(kSurfaceCriterionNames, static_cast<int>(SurfaceCriterion::PositionDivergence) + 1,
                             "criterion");
  expect_one_entry_per_value(kWaveTypeNames, static_cast<int>(WaveType::File) + 1, "waves");
  expect_one_entry_per_value(kProbeTypeNames, static_cast<int>(ProbeType::Runup) + 1, "probe");
  expect_one_entry_per_value(kStructureNames, static_cast<int>(StructureKind::SlopingWall) + 1, "structure");
}

TEST(EnumNames, LabelFallsBackToTheName) {
  EXPECT_EQ(label_of(kSchemeNames, SchemeKind::Isph), "ISPH");
  EXPECT_EQ(name_of(kSchemeNames, SchemeKind::Isph), "isph");
  EXPECT_EQ(label_of(kKernelNames, KernelKind::CubicSpline), "cubic_spline");
}

}  // namespace
}  // namespace overtop::solver
