#pragma once
// What the renderer needs of one output instant: plain float32 arrays, no solver types inside,
// so that render/ can be tested with hand-made snapshots and a snapshot can be reused from a pool.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace overtop::solver {

enum class ParticleKind : std::uint8_t { Fluid = 0, Wall = 1, Paddle = 2 };

// Per-particle fields a frame can be coloured by. Keep in step with field_name().
enum class Field : std::uint8_t {
  Pressure,            // Pa
  Speed,               // |u|, m/s
  DensityError,        // (ρ − ρ0)/ρ0, -
  EffectiveViscosity,  // ν_E, m²/s
  TurbulentViscosity,  // ν_T, m²/s
  SurfaceViscosity,    // w_i ν_S, m²/s
  Ksps,                // SPS turbulent kinetic energy, m²/s²
  SurfaceFlag,         // surface weight w_i in [0, 1]
  Vorticity,           // ω_z, 1/s
  KernelSum,           // λ_i, -
  Count
};
inline constexpr int kFieldCount = static_cast<int>(Field::Count);

const char* field_name(Field f);  // preset spelling: "pressure", "velocity", ...
const char* field_unit(Field f);  // "Pa", "m/s", ...

struct ProbeReading {
  std::string name;
  std::string label;  // e.g. "front x"
  std::string unit;   // e.g. "m"
  double value = 0.0;
};

struct Snapshot {
  double time = 0.0;  // s, the time of the step that produced it
  std::int64_t step = 0;
  float dr0 = 0.0f;
  float rho0 = 1000.0f;
  std::array<float, 2> domain_min{0.0f, 0.0f};
  std::array<float, 2> domain_max{1.0f, 1.0f};

  // One entry per particle (fluid, wall and paddle alike).
  std::vector<float> x, y;
  std::vector<float> vx, vy;  // m/s
  std::vector<std::int32_t> id;  // stable particle id (creation order)
  std::vector<ParticleKind> kind;
  std::array<std::vector<float>, kFieldCount> fields;

  // Wall polylines as given in the preset (moving walls at their current position).
  std::vector<std::vector<std::array<float, 2>>> walls;
  std::vector<ProbeReading> probes;

  std::size_t size() const { return x.size(); }
  const std::vector<float>& field(Field f) const { return fields[static_cast<int>(f)]; }
  std::vector<float>& field(Field f) { return fields[static_cast<int>(f)]; }
  // Resize every array to n particles (keeps capacity, so pooled snapshots do not reallocate).
  void resize(std::size_t n);
};

}  // namespace overtop::solver
