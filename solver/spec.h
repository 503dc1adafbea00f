#pragma once
// Plain description of a case: what the preset says, with defaults. No JSON here; app/ fills it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "types.h"

namespace overtop::solver {

struct Box {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();
};

// A wall is a polyline; particles are laid on it and on `layers` parallel copies on its
// right-hand side (walking from the first point to the last), which must face away from the fluid.
struct WallSpec {
  std::vector<Vec2> points;
  int layers = 0;  // 0: enough layers to fill the kernel support
};

// A block of fluid: a box or a closed polygon, filled on the dr0 lattice.
struct FluidSpec {
  std::optional<Box> box;
  std::vector<Vec2> polygon;
};

enum class SchemeKind { Wcsph, Isph };
enum class KernelKind { WendlandC2, CubicSpline };
enum class IntegratorKind { Symplectic, Verlet };
enum class ViscosityModel { LaminarSps, Artificial };
enum class PpeSource { DivergenceFree, DensityInvariant, Mixed };
enum class PpePreconditioner { IncompleteLut, Diagonal };
enum class FreeSurfacePressure { Extrapolated, AtParticle };
enum class TurbulenceModel { Sps, None };
enum class WallDamping { None, VanDriest };
enum class SurfaceCriterion { KernelSum, PositionDivergence };

struct DensityDiffusionSpec {
  bool enabled = true;
  Real delta = 0.1;
};

struct PpeSpec {
  PpeSource source = PpeSource::DivergenceFree;
  Real mix = 0.5;  // weight of the density-invariant source in the mixed form
  Real tolerance = 1e-6;
  int max_iterations = 1000;
  Real dirichlet_threshold = 0.88;  // λ below which ISPH imposes p = 0
  PpePreconditioner preconditioner = PpePreconditioner::Diagonal;  // of BiCGSTAB (measured: docs/performance.md)
  // Where p = 0 holds: dr0/2 outside the surface particle (extrapolated) or at the particle.
  FreeSurfacePressure free_surface = FreeSurfacePressure::Extrapolated;
};

struct ShiftingSpec {
  bool enabled = true;
  Real coefficient = 2.0;  // Lind et al. (2012) A in δr = -A h |u| dt ∇C
};

// Kernel gradient correction of WCSPH's pressure force (kernel_correction.h).
struct KernelCorrectionSpec {
  bool enabled = false;
  Real min_determinant = 0.4;  // det M at or below which L = I (blends to M⁻¹ over 0.2 above)
};

struct SolverSpec {
  SchemeKind scheme = SchemeKind::Wcsph;
  KernelKind kernel = KernelKind::WendlandC2;
  Real h_over_dr0 = 1.3;
  IntegratorKind integrator = IntegratorKind::Symplectic;
  int verlet_euler_every = 40;
  Real cfl = 0.2;
  Real c0 = 0.0;  // m/s; 0 means 10·sqrt(2 g H) with H the fluid's height span
  Real rho0 = kWaterDensity;
  DensityDiffusionSpec density_diffusion;
  ViscosityModel viscosity = ViscosityModel::LaminarSps;
  Real alpha = 0.01;  // Monaghan artificial viscosity
  Real nu_water = kWaterViscosity;
  PpeSpec ppe;
  ShiftingSpec shifting;
  KernelCorrectionSpec kernel_correction;
  Real dt_max = 1e-3;  // s
};

struct TurbulenceSpec {
  TurbulenceModel model = TurbulenceModel::Sps;
  Real cs = 0.1;
  // Damping of the Smagorinsky length near walls (issue 26; sps_turbulence.h).
  WallDamping wall_damping = WallDamping::None;
  Real van_driest_a = 26.0;  // A⁺ of Van Driest (1956)
};

struct SurfaceViscositySpec {
  bool enabled = false;
  std::optional<Real> nu;           // m²/s, given directly
  std::optional<Real> coefficient;  // C_S: ν_S = C_S · dr0 · sqrt(g d)
  Real reference_depth = 0.0;       // d, m
  SurfaceCriterion criterion = SurfaceCriterion::KernelSum;
  Real ramp_full = 0.75;  // λ at or below which the weight is 1
  Real ramp_none = 0.95;  // λ at or above which the weight is 0
  // The ramp relative to the lattice (issue 26): its ends as fractions f of the way from the
  // top-row kernel sum (f = 0) to the bulk one (f = 1) of the case's kernel and h/dr0
  // (lattice_kernel_sums.h), in place of ramp_full and ramp_none. The defaults give the ramp of
  // [0.75, 0.95] at Wendland C2, h = 1.3 dr0, where C_S = 0.1 was chosen.
  bool ramp_relative = false;
  Real ramp_lattice_full = -0.2;
  Real ramp_lattice_none = 0.72;
  Real divergence_threshold = 1.5;  // ∇·r below which a particle is on the surface
};

enum class ProbeType { SurgeFront, Pressure, WaveGauge, OvertoppingGate, Runup };

struct ProbeSpec {
  std::string name;
  ProbeType type = ProbeType::Pressure;
  Vec2 position = Vec2::Zero();  // pressure probe point; surge front: back wall foot
  Real x = 0.0;                  // wave gauge / gate abscissa
  Real direction = 1.0;          // surge front: +1 runs to +x, −1 to −x
};

// Piston wavemaker (DESIGN §2 Waves). The paddle is a vertical wall of moving particles whose
// face rests at x = paddle_x, from the bed (still level − depth) to paddle_top; the fluid lies on
// its +x side. The bed under its whole travel is laid by the case builder.
enum class WaveType { None, Regular, Solitary, Jonswap, File };
// How a JONSWAP sea is synthesised: deterministic amplitudes √(2 S Δf) (the record's Hm0 is the
// target exactly, but wave groups are under-represented in short records) or random amplitudes,
// Rayleigh distributed with E[a²] = 2 S Δf (Tucker, Challenor & Carter 1984), so that the sea's
// statistics vary from seed to seed as a real one does and an ensemble of seeds covers them.
enum class WaveSynthesis { Deterministic, RandomAmplitude };

struct WaveSpec {
  WaveType type = WaveType::None;
  Real height = 0.0;     // m: H (regular, solitary) or Hm0 (JONSWAP)
  Real period = 0.0;     // s: T (regular) or Tp (JONSWAP)
  Real depth = 0.0;      // m, still-water depth at the paddle
  Real ramp_time = -1.0; // s, cosine ramp-up of regular and JONSWAP motion; < 0: two periods
  bool absorption = false;         // active absorption from the elevation at the paddle
  Real absorption_drift_time = -1.0;  // s, leak time of the correction stroke; < 0: 10 periods
  Real paddle_x = 0.0;   // m, rest position of the paddle face
  Real paddle_top = 0.0; // m, top of the paddle; 0: the domain's top
  int paddle_layers = 0; // 0: as walls, enough to fill the kernel support
  Real start_time = 0.0; // s, the paddle rests until then
  // JONSWAP, first order: random phases from `seed`, amplitudes as `synthesis` says.
  Real gamma = 3.3;
  std::uint64_t seed = 1;
  WaveSynthesis synthesis = WaveSynthesis::Deterministic;
  int components = 100;
  Real f_min_over_fp = 0.5, f_max_over_fp = 3.0;
  // Paddle displacement from a time series (app/ reads the file): times ascending (s),
  // displacement of the face from its rest position (m).
  std::string file;
  std::vector<Real> file_time, file_displacement;
};

// Absorbing zone at the far end (DESIGN §2): fluid velocity is relaxed towards rest with a rate
// growing quadratically from 0 at from_x to `strength` at to_x (to_x < from_x damps towards −x).
struct DampingZoneSpec {
  bool enabled = false;
  Real from_x = 0.0, to_x = 0.0;  // m
  Real strength = 10.0;           // 1/s, relaxation rate at to_x
};

// Return pump (issue 25): water that has gone over the crest into the collection basin is put
// back into the flume, as a laboratory's pump returns it, so that the still water level holds
// while the structure overtops. Each step, fluid that has fallen into the basin (landward of the
// gate by a kernel support and a support below the crest) is moved, a particle at a time per
// slot dr0 wide, onto the free surface over [x_from, x_to] (ReturnPump).
struct ReturnPumpSpec {
  bool enabled = false;
  Real x_from = 0.0, x_to = 0.0;  // m; both 0: paddle_x + d/2 to paddle_x + 3d/2
};

// Incident/reflected separation (Mansard & Funke 1980) from three wave gauges, over
// [from_t, duration], written to summary.json.
struct ReflectionAnalysisSpec {
  std::vector<std::string> gauges;  // three wave-gauge probe names, empty: none
  Real from_t = 0.0;                // s
  Real depth = 0.0;                 // m, still depth at the gauges; 0: waves.depth
};

// A seawall (DESIGN §2 Walls, issue 11), laid by the case builder as one wall polyline: the
// seaward face from the bed at (toe_x, bed_level) up to the crest at still_water_level +
// crest_height (vertical, or at cot(alpha) = slope), a crest of crest_width, the landward drop to
// basin_floor and a collection basin of basin_length ending in a wall up to the domain's top.
// When a preset wall ends at the toe, the structure continues that polyline, so the corner at the
// toe is layered like any other corner (with that wall's layers; else the default layers).
// Sweeping crest_height moves the crest and nothing else.
enum class StructureKind { VerticalWall, SlopingWall };

struct StructureSpec {
  StructureKind kind = StructureKind::VerticalWall;  // preset "type": "vertical" | "sloping"
  Real toe_x = 0.0;              // m, x of the structure's toe
  Real crest_height = 0.0;       // m above still water level (Rc): the key sweeps vary
  Real slope = 0.0;              // cot(alpha) of the seaward face (3 for 1:3); 0 for vertical
  Real crest_width = 0.0;        // m, horizontal crest before the landward drop
  Real still_water_level = 0.0;  // m, y of still water
  Real bed_level = 0.0;          // m, y of the bed at the toe (where the seaward face starts)
  Real basin_floor = 0.0;        // m, y of the collection basin's floor
  Real basin_length = 0.0;       // m, horizontal length of the basin behind the landward drop
};

struct OpenSides {
  bool left = false, right = false, top = false, bottom = false;
};

struct CaseSpec {
  std::string name;
  std::string description;
  Real dr0 = 0.01;
  Real duration = 1.0;
  Vec2 gravity = Vec2(0.0, -9.81);
  Box domain;
  OpenSides open_sides;
  std::vector<WallSpec> walls;
  std::vector<FluidSpec> fluid;
  SolverSpec solver;
  TurbulenceSpec turbulence;
  SurfaceViscositySpec surface_viscosity;
  std::vector<ProbeSpec> probes;
  WaveSpec waves;
  DampingZoneSpec damping_zone;
  ReflectionAnalysisSpec reflection;
  std::optional<StructureSpec> structure;
  ReturnPumpSpec return_pump;
  // Initial free-surface deflection for sloshing tests: η(x) = amplitude·cos(k (x − x0)).
  Real initial_wave_amplitude = 0.0;
  Real initial_wave_length = 0.0;
  Real initial_wave_x0 = 0.0;
  Real noise_window_start = 0.0;  // s, start of the time-averaging window of the noise metrics
};

// ν_S in m²/s from whichever form the preset used; 0 when surface viscosity is off.
Real resolved_surface_viscosity(const CaseSpec& spec);
// Height span of all fluid blocks (m); sets default sound speed and colour ranges.
Real fluid_height(const CaseSpec& spec);
// c0 as the solver will use it.
Real resolved_sound_speed(const CaseSpec& spec);

}  // namespace overtop::solver
