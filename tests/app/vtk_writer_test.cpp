// VtkSeriesWriter: a hand-made three-instant series is read back with VTK's own XML reader
// (tests/app/vtk_check.py, python3-vtk9), plus the .pvd-after-every-write and error paths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/io/vtk_writer.h"

namespace {

using overtop::app::VtkSeriesWriter;
using overtop::solver::Field;
using overtop::solver::ParticleKind;
using overtop::solver::Snapshot;

constexpr std::size_t kParticles = 5;
constexpr std::size_t kKnown = 2;  // the particle whose values the script checks

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(OVERTOP_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Instant k of a small series: values depend on the particle and on k, so a file mix-up shows.
Snapshot make_snapshot(int k, double time) {
  Snapshot s;
  s.time = time;
  s.step = 10 * k;
  s.dr0 = 0.01f;
  s.rho0 = 1000.0f;
  s.resize(kParticles);
  for (auto& f : s.fields) f.clear();  // only some fields are filled, the rest must be skipped
  s.field(Field::Pressure).resize(kParticles);
  s.field(Field::DensityError).resize(kParticles);
  s.field(Field::Speed).resize(kParticles);
  s.field(Field::KernelSum).resize(kParticles);
  const ParticleKind kinds[kParticles] = {ParticleKind::Fluid, ParticleKind::Fluid,
                                          ParticleKind::Wall, ParticleKind::Wall,
                                          ParticleKind::Paddle};
  for (std::size_t i = 0; i < kParticles; ++i) {
    s.x[i] = 0.1f * i + 0.01f * k;
    s.y[i] = 0.2f * i;
    s.vx[i] = 1.0f * i + k;
    s.vy[i] = -0.5f * i;
    s.id[i] = static_cast<std::int32_t>(100 + i);
    s.kind[i] = kinds[i];
    s.field(Field::Pressure)[i] = 1000.0f * i + k;
    s.field(Field::DensityError)[i] = 0.001f * i;
    s.field(Field::Speed)[i] = std::hypot(s.vx[i], s.vy[i]);
    s.field(Field::KernelSum)[i] = 0.5f + 0.1f * k;
  }
  return s;
}

// The interpreter that can import vtk: Debian's python3-vtk9 lives in /usr/bin/python3, which a
// pyenv or venv python3 earlier on PATH does not see.
std::string python_with_vtk() {
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    const std::string probe = std::string(python) + " -c 'import vtk' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return python;
  }
  return "";
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(VtkSeriesWriter, WritesSeriesThatVtkReads) {
  const std::string python = python_with_vtk();
  if (python.empty()) GTEST_SKIP() << "python3 with vtk (python3-vtk9) not found";

  const auto dir = fresh_dir("vtk_series");
  const double times[] = {0.0, 0.0125, 0.025000000001};
  nlohmann::json expected;
  expected["points"] = kParticles;
  {
    VtkSeriesWriter writer(dir);
    for (int k = 0; k < 3; ++k) {
      const Snapshot s = make_snapshot(k, times[k]);
      writer.write(s);
      expected["times"].push_back(times[k]);
      expected["particles"].push_back({
          {"id", s.id[kKnown]},
          {"position", {s.x[kKnown], s.y[kKnown], 0.0}},
          {"velocity", {s.vx[kKnown], s.vy[kKnown], 0.0}},
          {"pressure", s.field(Field::Pressure)[kKnown]},
          {"density", s.rho0 * (1.0 + s.field(Field::DensityError)[kKnown])},
          {"speed", s.field(Field::Speed)[kKnown]},
          {"kind", static_cast<int>(s.kind[kKnown])},
      });
    }
    writer.finish();
    EXPECT_EQ(writer.files_written(), 3);
  }
  std::ofstream(dir / "expected.json") << expected.dump(2);

  const std::string script = std::string(OVERTOP_SOURCE_DIR) + "/tests/app/vtk_check.py";
  const std::string command = python + " '" + script + "' '" + dir.string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

// An interrupted run never calls finish(); its .pvd must still list every file written.
TEST(VtkSeriesWriter, CollectionIsCompleteAfterEachWrite) {
  const auto dir = fresh_dir("vtk_no_finish");
  VtkSeriesWriter writer(dir);
  writer.write(make_snapshot(0, 0.0));
  writer.write(make_snapshot(1, 0.5));
  const std::string pvd = read_text(dir / "particles.pvd");
  EXPECT_NE(pvd.find("timestep=\"0\" group=\"\" part=\"0\" file=\"vtk/particles_000000.vtp\""),
            std::string::npos)
      << pvd;
  EXPECT_NE(pvd.find("timestep=\"0.5\" group=\"\" part=\"0\" file=\"vtk/particles_000001.vtp\""),
            std::string::npos)
      << pvd;
  EXPECT_TRUE(std::filesystem::exists(dir / "vtk" / "particles_000001.vtp"));
  EXPECT_FALSE(std::filesystem::exists(dir / "particles.pvd.tmp"));
}

TEST(VtkSeriesWriter, UnwritableFolderThrowsWithPath) {
  const auto dir = fresh_dir("vtk_blocked");
  const auto blocker = dir / "not_a_folder";
  std::ofstream(blocker) << "x";
  try {
    VtkSeriesWriter writer(blocker / "run");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((blocker / "run" / "vtk").string()), std::string::npos)
        << e.what();
  }
}

TEST(VtkSeriesWriter, RejectsFieldOfWrongLength) {
  const auto dir = fresh_dir("vtk_bad_field");
  VtkSeriesWriter writer(dir);
  Snapshot s = make_snapshot(0, 0.0);
  s.field(Field::KernelSum).resize(kParticles - 1);
  EXPECT_THROW(writer.write(s), std::invalid_argument);
  EXPECT_EQ(writer.files_written(), 0);
}

}  // namespace
