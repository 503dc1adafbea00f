#include "spec_check.h"

#include "case_builder.h"
#include "coastal/linear_wave_theory.h"
#include "geometry.h"
#include "piston_paddle.h"
#include "probes/wave_gauge.h"
#include "structure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>
#include <utility>

namespace overtop::solver {
namespace {

// Built with += : "[" + std::string&& trips GCC 12's -Wrestrict false positive (bug 105329).
// 12 significant digits: a computed coordinate (a lattice point lo + (i + ½) dr0) reads 0.105,
// not its rounding noise 0.10500000000000001, and any value a preset gives reads as written.
std::string point(const Vec2& p) {
  std::string text = "[";
  text += fmt::format("{:.12g}", p.x());
  text += ", ";
  text += fmt::format("{:.12g}", p.y());
  return text + "]";
}
std::string box_text(const Box& b) { return point(b.min) + " to " + point(b.max); }

std::string count_text(std::size_t n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "/" + std::to_string(i);
}


// Area the lattice fill of a polygon covers (the even-odd rule of inside_polygon), by scanlines:
// each row's crossings, sorted, pair into inside intervals. A self-intersecting outline's signed
// area cancels (a bow tie reads 0) while the fill takes both lobes, so the particle estimate must
// not use it. Rows are the fill's own (y = lo + (j + ½) dr0), at most kRows of them evenly
// spaced beyond: a few per mille off for a huge block, exact in the rows it samples.
Real filled_polygon_area(const std::vector<Vec2>& poly, Real dr0) {
  constexpr long long kRows = 4096;
  if (poly.size() < 3 || !(dr0 > 0.0)) return 0.0;
  Real lo = poly.front().y(), hi = lo;
  for (const Vec2& p : poly) {
    lo = std::min(lo, p.y());
    hi = std::max(hi, p.y());
  }
  const double height = hi - lo;
  if (!(height > 0.0) || !std::isfinite(height)) return 0.0;
  const double lattice_rows = std::floor(height / dr0);
  const long long rows = static_cast<long long>(std::clamp(lattice_rows, 1.0, static_cast<double>(kRows)));
  const double row_height = lattice_rows <= kRows ? dr0 : height / static_cast<double>(rows);
  std::vector<Real> xs;
  double area = 0.0;
  for (long long j = 0; j < rows; ++j) {
    const Real y = lo + (static_cast<Real>(j) + 0.5) * row_height;
    xs.clear();
    for (std::size_t i = 0, k = poly.size() - 1; i < poly.size(); k = i++) {
      const Vec2& a = poly[i];
      const Vec2& b = poly[k];
      if ((a.y() > y) != (b.y() > y)) xs.push_back((b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x());
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) area += (xs[i + 1] - xs[i]) * row_height;
  }
  return area;
}

Real polyline_length(const std::vector<Vec2>& points) {
  Real length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

Real distance_to_outline(const Vec2& p, const std::vector<Vec2>& poly) {
  Real d = distance_to_polyline(p, poly);
  return std::min(d, distance_to_segment(p, poly.back(), poly.front()));
}

// A fluid block as a polygon (a box is its four corners), with the pointer of its key.
struct Block {
  std::vector<Vec2> outline;
  bool is_box = false;
  std::string path;
};

bool valid_block(const FluidSpec& f) {
  if (f.box.has_value() == !f.polygon.empty()) return false;  // exactly one of the two
  if (f.box) return (f.box->min.array() < f.box->max.array()).all();
  // The filled area, not the signed one, which a bow tie's two lobes cancel.
  return f.polygon.size() >= 3 && filled_polygon_area(f.polygon, std::numeric_limits<Real>::min()) > 0.0;
}

Block to_block(const FluidSpec& f, const std::string& path) {
  if (f.box) {
    const Vec2& lo = f.box->min;
    const Vec2& hi = f.box->max;
    return {{lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())}, true, path + "/box"};
  }
  return {f.polygon, false, path + "/polygon"};
}

struct Bounds {
  Vec2 lo, hi;
};

Bounds bounds(const std::vector<Vec2>& points) {
  Bounds b{points.front(), points.front()};
  for (const Vec2& p : points) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

// Why fluid lattice points (as fill_fluid lays them) clash with the wall segment ab, or nothing.
// The case builder drops lattice points closer than dr0/2 to a wall line or just past it, so a
// polygon drawn along a slope, or a box ending a hair past a wall, is fine; what is refused is a
// point at least dr0/2 deep on the segment's right-hand side, inside the band where layer_wall
// puts `layers` rows of wall particles (the block reaches into the wall), or the segment running
// through the block's interior (the block crosses the wall). Only the lattice window around the
// segment is visited.
std::optional<std::string> wall_hit(const Block& block, const Vec2& a, const Vec2& b, Real dr0,
                                    int layers) {
  // Cell-centred filling puts the first point dr0/2 inside a block edge that lies on a wall;
  // the tolerance keeps that touching case from failing on rounding.
  const Real clearance = 0.5 * dr0 * (1.0 - 1e-6);
  const Real band = layers * dr0 + clearance;
  const Real length = (b - a).norm();
  const Vec2 along = (b - a) / length;
  const Vec2 right(along.y(), -along.x());
  Bounds box = bounds(block.outline);
  const long long nx = whole_cells(box.hi.x() - box.lo.x(), dr0);
  const long long ny = whole_cells(box.hi.y() - box.lo.y(), dr0);
  const Vec2 lo = a.cwiseMin(b).array() - band;
  const Vec2 hi = a.cwiseMax(b).array() + band;
  auto first = [dr0](Real from, Real origin) {
    return std::max<long long>(0, static_cast<long long>(std::floor((from - origin) / dr0 - 0.5)));
  };
  for (long long j = first(lo.y(), box.lo.y()); j < ny; ++j) {
    const Real y = box.lo.y() + (static_cast<Real>(j) + 0.5) * dr0;
    if (y > hi.y()) break;
    for (long long i = first(lo.x(), box.lo.x()); i < nx; ++i) {
      const Real x = box.lo.x() + (static_cast<Real>(i) + 0.5) * dr0;
      if (x > hi.x()) break;
      const Vec2 p(x, y);
      if (!block.is_box && !inside_polygon(p, block.outline)) continue;
      const Real t = (p - a).dot(along);
      const Real side = (p - a).dot(right);
      if (t >= 0.0 && t <= length && side >= clearance && side < band)
        return "the fluid point " + point(p) + " among the wall's particles, " + fmt::format("{:.12g}", side) +
               " m on its right-hand side (a wall lays its layers on the right, walking from its"
               " first point to its last: reverse its points?)";
    }
  }
  const int samples = static_cast<int>(std::ceil(length / (0.25 * dr0)));
  for (int k = 0; k <= samples; ++k) {
    const Vec2 p = a + (b - a) * (static_cast<Real>(k) / samples);
    if (inside_polygon(p, block.outline) && distance_to_outline(p, block.outline) > 0.25 * dr0)
      return "a wall crossing it at " + point(p);
  }
  return std::nullopt;
}

// Points by lattice cell of size dr0, to find in O(1) whether a new point lies closer than dr0/2
// to one already added (and whose it is): two particles that close double the mass there.
class PointIndex {
 public:
  explicit PointIndex(Real dr0) : dr0_(dr0) {}
  void add(const Vec2& p, std::size_t owner) { cells_[cell(p)].push_back({p, owner}); }
  std::optional<std::size_t> owner_near(const Vec2& p) const {
    const auto [cx, cy] = cell(p);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find({cx + dx, cy + dy});
        if (it == cells_.end()) continue;
        for (const auto& [q, owner] : it->second)
          if ((q - p).norm() < 0.5 * dr0_ * (1.0 - 1e-9)) return owner;
      }
    return std::nullopt;
  }

 private:
  using Cell = std::pair<long long, long long>;
  struct CellHash {
    std::size_t operator()(const Cell& c) const {
      return std::hash<long long>()(c.first) ^ (std::hash<long long>()(c.second) * 0x9E3779B97F4A7C15ull);
    }
  };
  Cell cell(const Vec2& p) const {
    return {static_cast<long long>(std::floor(p.x() / dr0_)), static_cast<long long>(std::floor(p.y() / dr0_))};
  }
  Real dr0_;
  std::unordered_map<Cell, std::vector<std::pair<Vec2, std::size_t>>, CellHash> cells_;
};

class Checker {
 public:
  explicit Checker(const CaseSpec& spec) : spec_(spec) {}

  std::vector<SpecProblem> run() {
    check_scalars();
    check_solver();
    check_surface_viscosity();
    bool domain_ok = check_domain();
    bool walls_ok = check_walls(domain_ok);
    bool fluid_ok = check_fluid(domain_ok);
    bool count_ok = check_particle_count();
    bool structure_ok = check_structure(domain_ok);
    if (walls_ok && fluid_ok && count_ok && structure_ok && spec_.dr0 > 0.0) {
      check_fluid_clear_of_walls();
      check_fluid_particles();
      check_stacked_walls();
    }
    check_probes(domain_ok);
    check_waves(domain_ok);
    check_damping_zone(domain_ok);
    check_return_pump();
    check_reflection();
    return std::move(problems_);
  }

 private:
  void add(std::string path, std::string expected, std::string found) {
    problems_.push_back({std::move(path), std::move(expected), std::move(found)});
  }
  void need(bool ok, const char* path, const char* expected, Real found) {
    if (!ok) add(path, expected, fmt::format("{}", found));
  }

  void check_scalars() {
    need(spec_.dr0 > 0.0, "/dr0", "a number > 0 (m)", spec_.dr0);
    need(spec_.duration > 0.0, "/duration", "a number > 0 (s)", spec_.duration);
    if (!(spec_.gravity.norm() <= kMaxGravity))
      add("/gravity", "[gx, gy] (m/s^2) of magnitude at most " + fmt::format("{:g}", kMaxGravity) + " (Earth: 9.81)",
          point(spec_.gravity));
    need(spec_.noise_window_start >= 0.0 && spec_.noise_window_start <= std::max(spec_.duration, 0.0),
         "/metrics/noise_window_start", "a number in [0, duration] (s)", spec_.noise_window_start);
    if (spec_.initial_wave_amplitude != 0.0)
      need(spec_.initial_wave_length > 0.0, "/initial_wave/length",
           "a number > 0 (m) when the amplitude is not 0", spec_.initial_wave_length);
    need(spec_.turbulence.cs >= 0.0 && spec_.turbulence.cs <= 1.0, "/turbulence/cs",
         "a number in [0, 1]", spec_.turbulence.cs);
    need(spec_.turbulence.van_driest_a > 0.0 && spec_.turbulence.van_driest_a <= 1000.0,
         "/turbulence/van_driest_a", "a number in (0, 1000]", spec_.turbulence.van_driest_a);
  }

  void check_solver() {
    const SolverSpec& s = spec_.solver;
    need(s.h_over_dr0 >= 1.0 && s.h_over_dr0 <= 3.0, "/solver/h_over_dr0", "a number in [1, 3]", s.h_over_dr0);
    need(s.cfl > 0.0 && s.cfl <= 1.0, "/solver/cfl", "a number in (0, 1]", s.cfl);
    need(s.rho0 >= kMinDensity && s.rho0 <= kMaxDensity, "/solver/rho0",
         "a liquid's density in [1, 1e+05] (kg/m^3; water 1000)", s.rho0);
    need(s.nu_water >= 0.0, "/solver/nu_water", "a number >= 0 (m^2/s)", s.nu_water);
    need(s.dt_max > 0.0, "/solver/dt_max", "a number > 0 (s)", s.dt_max);
    need(s.verlet_euler_every >= 1, "/solver/verlet_euler_every", "an integer >= 1", s.verlet_euler_every);
    need(s.alpha >= 0.0 && s.alpha <= 1.0, "/solver/alpha", "a number in [0, 1]", s.alpha);
    need(s.density_diffusion.delta >= 0.0 && s.density_diffusion.delta <= 1.0,
         "/solver/density_diffusion/delta", "a number in [0, 1]", s.density_diffusion.delta);
    need(s.ppe.tolerance > 0.0 && s.ppe.tolerance < 1.0, "/solver/ppe/tolerance", "a number in (0, 1)",
         s.ppe.tolerance);
    need(s.ppe.max_iterations >= 1, "/solver/ppe/max_iterations", "an integer >= 1", s.ppe.max_iterations);
    if (s.ppe.max_iterations > kMaxPoissonIterations) {
      const double particles = estimated_particle_count(spec_);
      add("/solver/ppe/max_iterations",
          fmt::format("an integer in [1, {:g}] (BiCGSTAB iterations per step; converged solves take tens to hundreds)",
                      static_cast<double>(kMaxPoissonIterations)),
          fmt::format("{} (a step that does not converge would take about {:.3g} s at {:.3g} particles)",
                      s.ppe.max_iterations,
                      s.ppe.max_iterations * particles * kPoissonSecondsPerParticleIteration, particles));
    }
    check_step_count();
    need(s.ppe.dirichlet_threshold > 0.0 && s.ppe.dirichlet_threshold <= 1.1,
         "/solver/ppe/dirichlet_threshold", "a kernel sum in (0, 1.1]", s.ppe.dirichlet_threshold);
    need(s.ppe.mix >= 0.0 && s.ppe.mix <= 1.0, "/solver/ppe/mix", "a number in [0, 1]", s.ppe.mix);
    need(s.shifting.coefficient >= 0.0, "/solver/shifting/coefficient", "a number >= 0",
         s.shifting.coefficient);
    need(s.kernel_correction.min_determinant >= 0.0 && s.kernel_correction.min_determinant <= 1.0,
         "/solver/kernel_correction/min_determinant", "a number in [0, 1]", s.kernel_correction.min_determinant);
    if (s.kernel_correction.enabled && s.scheme == SchemeKind::Isph)
      add("/solver/kernel_correction/enabled", "false with \"scheme\": \"isph\" (WCSPH only)", "true");
    check_sound_speed();
  }

  // The caps a preset puts on dt: dt_max itself, and the viscous condition 0.125 h²/ν_max with
  // ν_max at least ν_w + ν_S (DESIGN §2). Either forces at least duration / dt steps.
  void check_step_count() {
    const SolverSpec& s = spec_.solver;
    if (!(spec_.duration > 0.0) || !(spec_.dr0 > 0.0) || !(s.dt_max > 0.0)) return;
    // Only caps below the default dt_max are to blame: past that, a step count this large comes
    // from the duration, which the output-instant limit refuses on its own.
    const double default_dt_max = SolverSpec{}.dt_max;
    const double by_dt_max = spec_.duration / s.dt_max;
    if (by_dt_max > kMaxSteps && s.dt_max < default_dt_max)
      add("/solver/dt_max",
          fmt::format("a number >= duration / {:g} = {:.3g} s (at most {:g} time steps)", kMaxSteps,
                      spec_.duration / kMaxSteps, kMaxSteps),
          fmt::format("{} s ({:.3g} steps for {} s)", s.dt_max, by_dt_max, spec_.duration));
    const double h = s.h_over_dr0 * spec_.dr0;
    const double nu_s = spec_.surface_viscosity.enabled ? resolved_surface_viscosity(spec_) : 0.0;
    const double nu = s.nu_water + (std::isfinite(nu_s) ? nu_s : 0.0);
    if (!(nu > 0.0) || !std::isfinite(nu)) return;
    const double dt_viscous = 0.125 * h * h / nu;
    const double by_viscosity = spec_.duration / dt_viscous;
    if (by_viscosity > kMaxSteps && dt_viscous < default_dt_max) {
      const double nu_max = kMaxSteps * 0.125 * h * h / spec_.duration;
      const bool surface = nu_s > s.nu_water;
      const char* path = !surface ? "/solver/nu_water"
                         : spec_.surface_viscosity.nu ? "/surface_viscosity/nu"
                                                      : "/surface_viscosity/coefficient";
      add(path,
          fmt::format("a viscosity of at most {:.3g} m^2/s (the viscous time step 0.125 h^2/nu, h = {:g} m, "
                      "allows at most {:g} steps in {} s)",
                      nu_max, h, kMaxSteps, spec_.duration),
          fmt::format("{:g} m^2/s{} (dt = {:.3g} s, {:.3g} steps)", nu, surface ? " (nu_w + nu_S)" : "", dt_viscous,
                      by_viscosity));
    }
  }

  // WCSPH keeps density errors near 1 % only if c0 >= 10 U (Monaghan 1994); the dam-break
  // estimate U = sqrt(2 g H) bounds the speed a column of height H can reach.
  void check_sound_speed() {
    Real c0 = spec_.solver.c0;
    if (c0 < 0.0) {
      add("/solver/c0", "0 (automatic) or a number > 0 (m/s)", fmt::format("{}", c0));
      return;
    }
    // Past this the time step (h / c0) is below a nanosecond for any dr0 a preset uses, and c0²
    // in the Tait stiffness overflows long before 1e154: the run would not move.
    if (c0 > kMaxSoundSpeed) {
      add("/solver/c0",
          "0 (automatic) or at most " + fmt::format("{:g}", kMaxSoundSpeed) +
              " m/s (WCSPH takes about 10 times the fastest flow; water's real sound speed is 1500 m/s)",
          fmt::format("{}", c0));
      return;
    }
    if (c0 == 0.0) {
      // The automatic c0 = 10 sqrt(2 g H) is 0 without gravity: the equation of state would
      // give no pressure at all and the first step would blow up.
      if (!(resolved_sound_speed(spec_) > 0.0))
        add("/solver/c0",
            "a sound speed > 0 (m/s): with gravity " + point(spec_.gravity) +
                " the automatic one, 10 sqrt(2 |g| H), is 0",
            "0 (automatic)");
      return;
    }
    Real height = fluid_height(spec_);
    Real speed = std::sqrt(2.0 * spec_.gravity.norm() * std::max(height, 0.0));
    if (c0 < 10.0 * speed)
      add("/solver/c0",
          "0 (automatic) or at least 10 sqrt(2 g H) = " + fmt::format("{:.3g}", 10.0 * speed) + " m/s (H = " +
              fmt::format("{:.3g}", height) + " m)",
          fmt::format("{}", c0));
  }

  void check_surface_viscosity() {
    const SurfaceViscositySpec& sv = spec_.surface_viscosity;
    if (sv.nu && sv.coefficient)
      add("/surface_viscosity", "\"nu\" or \"coefficient\", not both", "both");
    else if (sv.enabled && !sv.nu && !sv.coefficient)
      add("/surface_viscosity", "\"nu\" (m^2/s) or \"coefficient\" when enabled", "neither");
    if (sv.nu) need(*sv.nu >= 0.0, "/surface_viscosity/nu", "a number >= 0 (m^2/s)", *sv.nu);
    if (sv.coefficient) {
      need(*sv.coefficient >= 0.0, "/surface_viscosity/coefficient", "a number >= 0", *sv.coefficient);
      need(sv.reference_depth > 0.0, "/surface_viscosity/reference_depth",
           "a number > 0 (m) when \"coefficient\" is given", sv.reference_depth);
    }
    if (!(sv.ramp_full >= 0.0 && sv.ramp_full < sv.ramp_none))
      add("/surface_viscosity/ramp", "[lambda_full, lambda_none] with 0 <= lambda_full < lambda_none",
          point(Vec2(sv.ramp_full, sv.ramp_none)));
    if (sv.ramp_relative && !(sv.ramp_lattice_full < sv.ramp_lattice_none && sv.ramp_lattice_full > -5.0 &&
                              sv.ramp_lattice_none < 5.0))
      add("/surface_viscosity/ramp_lattice",
          "[f_full, f_none] with -5 < f_full < f_none < 5 (0: top-row kernel sum, 1: bulk)",
          point(Vec2(sv.ramp_lattice_full, sv.ramp_lattice_none)));
    need(sv.divergence_threshold > 0.0 && sv.divergence_threshold <= 2.0,
         "/surface_viscosity/divergence_threshold", "a number in (0, 2]", sv.divergence_threshold);
  }

  bool check_domain() {
    // The renderer and the snapshots hold positions as float32 (overflow past 3.4e38 m): a
    // domain past kMaxCoordinate is a typo and would crash drawing rather than run.
    if (!(spec_.domain.min.cwiseAbs().maxCoeff() <= kMaxCoordinate && spec_.domain.max.cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
      add("/domain", "min and max within +-" + fmt::format("{:g}", kMaxCoordinate) + " m",
          "min " + point(spec_.domain.min) + ", max " + point(spec_.domain.max));
      return false;
    }
    if ((spec_.domain.min.array() < spec_.domain.max.array()).all()) return true;
    add("/domain", "min < max in x and y (m)",
        "min " + point(spec_.domain.min) + ", max " + point(spec_.domain.max));
    return false;
  }

  bool inside_domain(const Vec2& p) const {
    // Blocks usually end exactly on the domain edge; allow for rounding there.
    Real slack = 1e-9 * (spec_.domain.max - spec_.domain.min).norm();
    return (p.array() >= spec_.domain.min.array() - slack).all() &&
           (p.array() <= spec_.domain.max.array() + slack).all();
  }

  bool check_walls(bool domain_ok) {
    bool ok = true;
    for (std::size_t w = 0; w < spec_.walls.size(); ++w) {
      const WallSpec& wall = spec_.walls[w];
      std::string path = index_path("/walls", w);
      if (wall.points.size() < 2) {
        add(path + "/points", "at least 2 points [[x, y], ...]", count_text(wall.points.size(), "point"));
        ok = false;
      }
      for (std::size_t k = 1; k < wall.points.size(); ++k) {
        if (wall.points[k] == wall.points[k - 1]) {
          add(index_path(path + "/points", k), "a point different from the one before", point(wall.points[k]));
          ok = false;
        }
      }
      if (wall.layers < 0) {
        add(path + "/layers", "an integer >= 0 (0: enough to fill the kernel support)",
            std::to_string(wall.layers));
        ok = false;
      }
      if (ok && domain_ok && spec_.dr0 > 0.0 && !wall_reaches_domain(wall)) {
        add(path + "/points", "a wall that reaches the domain " + box_text(spec_.domain) + " (m), within its layers' thickness",
            "a polyline lying wholly outside it, " + point(wall.points.front()) + " … " + point(wall.points.back()));
        ok = false;
      }
    }
    return ok;
  }

  // A wall nowhere near the fluid is a slip of units or sign: it would be built, cost particles
  // and hold nothing. Its layers may lie outside (the solver puts them there), so the domain
  // is grown by their thickness.
  bool wall_reaches_domain(const WallSpec& wall) const {
    const int layers = wall.layers > 0 ? wall.layers : default_wall_layers(spec_);
    const Vec2 grow = Vec2::Constant((layers + 1) * spec_.dr0);
    const Vec2 lo = spec_.domain.min - grow, hi = spec_.domain.max + grow;
    for (std::size_t k = 0; k + 1 < wall.points.size(); ++k)
      if (segment_meets_box(wall.points[k], wall.points[k + 1], lo, hi)) return true;
    return false;
  }

  bool check_fluid(bool domain_ok) {
    if (spec_.fluid.empty()) {
      add("/fluid", "at least one fluid block", "none");
      return false;
    }
    bool ok = true;
    for (std::size_t i = 0; i < spec_.fluid.size(); ++i) {
      const FluidSpec& f = spec_.fluid[i];
      std::string path = index_path("/fluid", i);
      if (f.box && !f.polygon.empty()) {
        add(path, "either \"box\" or \"polygon\"", "both");
      } else if (!f.box && f.polygon.empty()) {
        add(path, "either \"box\" or \"polygon\"", "neither");
      } else if (f.box && !valid_block(f)) {
        add(path + "/box", "min < max in x and y (m)", "min " + point(f.box->min) + ", max " + point(f.box->max));
      } else if (!f.box && f.polygon.size() < 3) {
        add(path + "/polygon", "at least 3 points [[x, y], ...]", count_text(f.polygon.size(), "point"));
      } else if (!f.box && !valid_block(f)) {
        add(path + "/polygon", "a polygon with an area > 0", "an area of 0");
      }
      if (!valid_block(f)) {
        ok = false;
        continue;
      }
      if (!domain_ok) continue;
      const std::string domain = box_text(spec_.domain);
      if (f.box) {
        if (!inside_domain(f.box->min) || !inside_domain(f.box->max)) {
          add(path + "/box", "a box inside the domain " + domain + " (m)", box_text(*f.box));
          ok = false;
        }
        continue;
      }
      for (std::size_t k = 0; k < f.polygon.size(); ++k) {
        if (!inside_domain(f.polygon[k])) {
          add(index_path(path + "/polygon", k), "a point inside the domain " + domain + " (m)",
              point(f.polygon[k]));
          ok = false;
          break;
        }
      }
    }
    return ok;
  }

  bool check_particle_count() {
    if (!(spec_.dr0 > 0.0)) return false;
    // The fill tests every lattice point of a polygon's bounding box: a thin diagonal sliver
    // holds few particles but may span a vast box.
    bool box_ok = true;
    for (std::size_t i = 0; i < spec_.fluid.size(); ++i) {
      const FluidSpec& f = spec_.fluid[i];
      if (f.polygon.size() < 3) continue;
      const Bounds b = bounds(f.polygon);
      const double points = std::floor((b.hi.x() - b.lo.x()) / spec_.dr0) * std::floor((b.hi.y() - b.lo.y()) / spec_.dr0);
      if (points > kMaxFillTests) {
        add(index_path("/fluid", i) + "/polygon",
            fmt::format("a polygon whose bounding box holds at most {:.3g} lattice points at dr0 = {} m (each is "
                        "tested when the block is filled)",
                        kMaxFillTests, spec_.dr0),
            fmt::format("a box of {} to {} ({:.3g} points)", point(b.lo), point(b.hi), points));
        box_ok = false;
      }
    }
    if (!box_ok) return false;
    double count = estimated_particle_count(spec_);
    if (count <= kMaxParticles) return true;
    add("/dr0",
        "a spacing giving at most " + fmt::format("{:.3g}", kMaxParticles) + " particles (" +
            fmt::format("{:.3g}", kMaxParticles * kBytesPerParticle / 1e9) + " GB at " + fmt::format("{:.3g}", kBytesPerParticle) +
            " B each)",
        fmt::format("{}", spec_.dr0) + " (about " + fmt::format("{:.3g}", count) + " particles, " +
            fmt::format("{:.3g}", count * kBytesPerParticle / 1e9) + " GB)");
    return false;
  }

  void check_fluid_clear_of_walls() {
    std::vector<WallSpec> walls = case_walls(spec_);
    const int host = structure_host_wall(spec_);
    const WallSpec paddle = paddle_wall(spec_);
    if (!paddle.points.empty()) walls.push_back(paddle);
    for (std::size_t i = 0; i < spec_.fluid.size(); ++i) {
      Block block = to_block(spec_.fluid[i], index_path("/fluid", i));
      std::optional<std::string> hit;
      for (std::size_t w = 0; w < walls.size() && !hit; ++w) {
        const std::vector<Vec2>& pts = walls[w].points;
        for (std::size_t k = 1; k < pts.size() && !hit; ++k) {
          const int layers = walls[w].layers > 0 ? walls[w].layers : default_wall_layers(spec_);
          hit = wall_hit(block, pts[k - 1], pts[k], spec_.dr0, layers);
          if (!hit) continue;
          const bool preset_segment = w < spec_.walls.size() && k < spec_.walls[w].points.size();
          if (preset_segment)
            *hit += " (wall " + std::to_string(w) + ", segment " + std::to_string(k - 1) + ")";
          else if (spec_.structure && (static_cast<int>(w) == host || (host < 0 && w == spec_.walls.size())))
            *hit += " (the structure's wall)";
          else
            *hit += " (the paddle at waves.paddle_x)";
        }
      }
      if (hit)
        add(block.path,
            "fluid on the open side of the walls (lattice points within dr0/2 = " + fmt::format("{}", 0.5 * spec_.dr0) +
                " m of a wall are left out; none may lie among a wall's particle layers)",
            *hit);
    }
  }

  // The seawall must stand inside the domain, rise from the bed through the still water, and
  // be thick enough that the layers of its seaward face and of its landward drop do not cross
  // (a fluid particle in the basin would then lie inside the face's band).
  // As the case builder lays them: a block that holds no particle would run as if it were not
  // there, and two blocks over the same lattice points would give the water there double mass.
  void check_fluid_particles() {
    const std::vector<std::vector<Vec2>> blocks = fluid_points_by_block(spec_);
    auto extent = [&](const std::vector<Vec2>& points) {
      Bounds b = bounds(points);
      b.lo.array() -= 0.5 * spec_.dr0;
      b.hi.array() += 0.5 * spec_.dr0;
      return b;
    };
    auto inside = [](const Vec2& x, const Bounds& b) {
      return (x.array() >= b.lo.array()).all() && (x.array() <= b.hi.array()).all();
    };
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      const Block block = to_block(spec_.fluid[i], index_path("/fluid", i));
      if (blocks[i].empty()) {
        const Bounds b = bounds(block.outline);
        add(block.path,
            "a block holding at least one particle at dr0 = " + fmt::format("{}", spec_.dr0) +
                " m (lattice points (i + 1/2) dr0 inside it, dr0/2 clear of every wall)",
            "none (it spans " + fmt::format("{:.4g}", b.hi.x() - b.lo.x()) + " x " +
                fmt::format("{:.4g}", b.hi.y() - b.lo.y()) + " m)");
        continue;
      }
      // Only where the two blocks' extents meet are points indexed: one block (most cases) or
      // blocks side by side cost no index at all.
      const Bounds mine = extent(blocks[i]);
      for (std::size_t j = 0; j < i; ++j) {
        if (blocks[j].empty()) continue;
        const Bounds theirs = extent(blocks[j]);
        const Bounds common{mine.lo.cwiseMax(theirs.lo), mine.hi.cwiseMin(theirs.hi)};
        if (!(common.lo.array() <= common.hi.array()).all()) continue;
        PointIndex earlier(spec_.dr0);
        for (const Vec2& x : blocks[j])
          if (inside(x, common)) earlier.add(x, j);
        const auto clash = std::find_if(blocks[i].begin(), blocks[i].end(),
                                        [&](const Vec2& x) { return inside(x, common) && earlier.owner_near(x); });
        if (clash == blocks[i].end()) continue;
        add(block.path,
            "a block that does not overlap /fluid/" + std::to_string(j) +
                " (particles closer than dr0/2 to another's double the water's mass there)",
            "the particle " + point(*clash) + " on one of that block's");
        break;
      }
    }
  }

  // A wall laid twice (or along another for more than its corner) stacks particle layers: the
  // doubled wall is heavier and pushes the fluid off harder. Corners where two walls meet share
  // at most layers² particles.
  void check_stacked_walls() {
    PointIndex earlier(spec_.dr0);
    for (std::size_t w = 0; w < spec_.walls.size(); ++w) {
      const WallSpec& wall = spec_.walls[w];
      const int layers = wall.layers > 0 ? wall.layers : default_wall_layers(spec_);
      const std::vector<Vec2> points = layer_wall(wall.points, layers, spec_.dr0);
      std::map<std::size_t, std::size_t> shared;  // earlier wall → particles shared with it
      for (const Vec2& x : points)
        if (const std::optional<std::size_t> j = earlier.owner_near(x)) ++shared[*j];
      for (const auto& [j, n] : shared)
        if (n > static_cast<std::size_t>(2 * layers * layers)) {
          add(index_path("/walls", w) + "/points",
              "a wall that does not lie along /walls/" + std::to_string(j) +
                  " (its particle layers would stack on that wall's)",
              std::to_string(n) + " of its " + std::to_string(points.size()) + " particles within dr0/2 of that wall's");
          break;
        }
      for (const Vec2& x : points) earlier.add(x, w);
    }
  }

  bool check_structure(bool domain_ok) {
    if (!spec_.structure) return true;
    const StructureSpec& s = *spec_.structure;
    const std::size_t before = problems_.size();
    if (s.kind == StructureKind::VerticalWall)
      need(s.slope == 0.0, "/structure/slope", "0 (or absent) for a vertical wall", s.slope);
    else
      need(s.slope > 0.0 && s.slope <= 100.0, "/structure/slope", "cot(alpha) in (0, 100] for a sloping wall (3 for 1:3)",
           s.slope);
    need(s.crest_height >= 0.0, "/structure/crest_height", "a number >= 0 (m above still water)", s.crest_height);
    const Real fluid_top = still_water_level(spec_);
    if (std::abs(s.still_water_level - fluid_top) > 0.5 * spec_.dr0)
      add("/structure/still_water_level",
          "the still level of the fluid blocks (the top of the highest, " + fmt::format("{}", fluid_top) + " m) within dr0/2",
          fmt::format("{}", s.still_water_level));
    need(s.bed_level < s.still_water_level, "/structure/bed_level",
         "a bed below the still water level (m)", s.bed_level);
    const Real thickness = default_wall_layers(spec_) * spec_.dr0;
    const int host = structure_host_wall(spec_);
    const Real layers = host >= 0 && spec_.walls[static_cast<std::size_t>(host)].layers > 0
                            ? spec_.walls[static_cast<std::size_t>(host)].layers * spec_.dr0
                            : thickness;
    need(s.crest_width >= layers, "/structure/crest_width",
         ("a number >= the wall's thickness " + fmt::format("{:.3g}", layers) + " m (layers x dr0)").c_str(), s.crest_width);
    need(s.basin_floor < crest_level(s), "/structure/basin_floor", "a floor below the crest (m)", s.basin_floor);
    need(s.basin_length >= 2.0 * layers, "/structure/basin_length",
         ("a number >= twice the wall's thickness, " + fmt::format("{:.3g}", 2.0 * layers) + " m").c_str(), s.basin_length);
    if (problems_.size() != before || !domain_ok) return problems_.size() == before;
    const Box& d = spec_.domain;
    if (s.toe_x < d.min.x() || s.toe_x > d.max.x())
      add("/structure/toe_x", "an x inside the domain [" + fmt::format("{}", d.min.x()) + ", " + fmt::format("{}", d.max.x()) + "] (m)",
          fmt::format("{}", s.toe_x));
    if (basin_end_x(s) + layers > d.max.x() + 1e-9)
      add("/structure/basin_length",
          "a basin whose far wall and its layers end inside the domain (x <= " + fmt::format("{}", d.max.x()) + " m)",
          fmt::format("{}", s.basin_length) + " (far wall at x = " + fmt::format("{:.3g}", basin_end_x(s)) + " m)");
    if (!(crest_level(s) < d.max.y()))
      add("/structure/crest_height", "a crest below the domain's top " + fmt::format("{}", d.max.y()) + " m",
          fmt::format("{}", s.crest_height) + " (crest at y = " + fmt::format("{:.3g}", crest_level(s)) + " m)");
    if (s.basin_floor - layers < d.min.y() - 1e-9)
      add("/structure/basin_floor", "a floor whose layers lie inside the domain (y >= " + fmt::format("{:.3g}", d.min.y() + layers) + " m)",
          fmt::format("{}", s.basin_floor));
    if (s.bed_level - layers < d.min.y() - 1e-9)
      add("/structure/bed_level", "a bed whose layers lie inside the domain (y >= " + fmt::format("{:.3g}", d.min.y() + layers) + " m)",
          fmt::format("{}", s.bed_level));
    return problems_.size() == before;
  }

  void check_waves(bool domain_ok) {
    const WaveSpec& w = spec_.waves;
    if (w.type == WaveType::None) return;
    const Real g = spec_.gravity.norm();
    const bool needs_height = w.type != WaveType::File;
    const bool needs_period = w.type == WaveType::Regular || w.type == WaveType::Jonswap;
    need(w.depth > 0.0, "/waves/depth", "a number > 0 (m), the still depth at the paddle", w.depth);
    if (needs_height) need(w.height > 0.0, "/waves/height", "a number > 0 (m)", w.height);
    if (needs_period) need(w.period > 0.0, "/waves/period", "a number > 0 (s)", w.period);
    need(w.start_time >= 0.0, "/waves/start_time", "a number >= 0 (s)", w.start_time);
    need(w.ramp_time >= 0.0 || w.ramp_time == -1.0, "/waves/ramp_time",
         "a number >= 0 (s), or -1 for two periods", w.ramp_time);
    need(w.paddle_layers >= 0, "/waves/paddle_layers", "an integer >= 0 (0: as walls)", w.paddle_layers);
    if (w.absorption && w.type == WaveType::File)
      add("/waves/absorption", "false for \"file\" waves (absorption needs the target elevation)", "true");
    if (w.type == WaveType::Jonswap) {
      need(w.gamma >= 1.0 && w.gamma <= 20.0, "/waves/gamma", "a peak enhancement in [1, 20]", w.gamma);
      need(w.components >= 1 && w.components <= 5000, "/waves/components", "an integer in [1, 5000]",
           w.components);
      if (!(w.f_min_over_fp > 0.0 && w.f_min_over_fp < 1.0 && w.f_max_over_fp > 1.0 && w.f_max_over_fp <= 10.0))
        add("/waves/frequency_range", "[f_min/fp, f_max/fp] with 0 < f_min/fp < 1 < f_max/fp <= 10",
            point(Vec2(w.f_min_over_fp, w.f_max_over_fp)));
    }
    if (w.type == WaveType::File) {
      bool ascending = w.file_time.size() >= 2 && w.file_time.size() == w.file_displacement.size();
      for (std::size_t i = 1; ascending && i < w.file_time.size(); ++i) ascending = w.file_time[i] > w.file_time[i - 1];
      if (!ascending)
        add("/waves/file", "a time series of at least 2 rows with times strictly ascending",
            count_text(w.file_time.size(), "row"));
    }
    if (!(w.depth > 0.0) || (needs_height && !(w.height > 0.0)) || (needs_period && !(w.period > 0.0))) return;
    // Waves the paddle cannot make: Miche's limit H/L = 0.142 tanh(kd) for regular waves, the
    // highest solitary wave H/d ≈ 0.78 (McCowan 1894).
    if (w.type == WaveType::Regular) {
      const Real L = coastal::wavelength(w.period, w.depth, g);
      const Real limit = 0.142 * std::tanh(2.0 * kPi * w.depth / L) * L;
      if (w.height > limit)
        add("/waves/height", "a height below Miche's breaking limit 0.142 L tanh(kd) = " + fmt::format("{:.3g}", limit) +
                                 " m (L = " + fmt::format("{:.3g}", L) + " m)",
            fmt::format("{}", w.height));
    }
    if (w.type == WaveType::Solitary && w.height > 0.78 * w.depth)
      add("/waves/height", "a solitary wave height <= 0.78 depth = " + fmt::format("{:.3g}", 0.78 * w.depth) + " m", fmt::format("{}", w.height));
    if (!domain_ok || !(spec_.dr0 > 0.0)) return;
    const Real still = still_water_level(spec_);
    const Real bed = still - w.depth;
    const PaddleTravel travel = paddle_travel(w, g);
    const int layers = w.paddle_layers > 0 ? w.paddle_layers : default_wall_layers(spec_);
    const Real back = w.paddle_x - travel.back - (layers + 1) * spec_.dr0;
    if (back < spec_.domain.min.x() || w.paddle_x + travel.forward > spec_.domain.max.x())
      add("/waves/paddle_x",
          "a paddle whose travel and " + std::to_string(layers) + " particle layers stay inside the domain (from " +
              fmt::format("{:.3g}", travel.back) + " m back to " + fmt::format("{:.3g}", travel.forward) + " m forward)",
          fmt::format("{}", w.paddle_x) + " (reaches " + fmt::format("{:.3g}", back) + " m)");
    if (bed - layers * spec_.dr0 < spec_.domain.min.y() - 1e-9)
      add("/waves/depth",
          "a depth whose bed (still level " + fmt::format("{:.3g}", still) + " m − depth) with its layers lies inside the domain",
          fmt::format("{}", w.depth));
    const Real top = w.paddle_top > 0.0 ? w.paddle_top : spec_.domain.max.y();
    if (!(top > still) || top > spec_.domain.max.y() + 1e-9)
      add("/waves/paddle_top", "0 (the domain's top) or a height above the still level " + fmt::format("{:.3g}", still) +
                                   " m, inside the domain",
          fmt::format("{}", w.paddle_top));
  }

  void check_damping_zone(bool domain_ok) {
    const DampingZoneSpec& z = spec_.damping_zone;
    if (!z.enabled) return;
    need(z.strength > 0.0, "/damping_zone/strength", "a number > 0 (1/s)", z.strength);
    if (z.from_x == z.to_x)
      add("/damping_zone", "from_x different from to_x (m)", "both " + fmt::format("{}", z.from_x));
    if (!domain_ok) return;
    for (auto [key, x] : {std::pair<const char*, Real>{"/damping_zone/from_x", z.from_x}, {"/damping_zone/to_x", z.to_x}})
      if (x < spec_.domain.min.x() || x > spec_.domain.max.x())
        add(key, "an x inside the domain [" + fmt::format("{}", spec_.domain.min.x()) + ", " + fmt::format("{}", spec_.domain.max.x()) + "] (m)",
            fmt::format("{}", x));
  }

  // The return pump's zone must lie in the water between the paddle and the structure's toe,
  // where what lands there joins the flume's water (not on the beach, the crest or the basin).
  void check_return_pump() {
    const ReturnPumpSpec& pump = spec_.return_pump;
    if (!pump.enabled || !spec_.structure || (pump.x_from == 0.0 && pump.x_to == 0.0)) return;
    const Real lo = spec_.waves.type != WaveType::None ? spec_.waves.paddle_x : spec_.domain.min.x();
    const Real hi = spec_.structure->toe_x;
    if (pump.x_from < lo || pump.x_to > hi || !(pump.x_from < pump.x_to))
      add("/return_pump/x",
          fmt::format("[from, to] within the water between the paddle (x = {}) and the structure's toe (x = {}) (m)", lo, hi),
          fmt::format("[{}, {}]", pump.x_from, pump.x_to));
  }

  void check_reflection() {
    const ReflectionAnalysisSpec& r = spec_.reflection;
    if (r.gauges.empty()) return;
    if (r.gauges.size() != 3) {
      add("/reflection_analysis/gauges", "three wave-gauge names", count_text(r.gauges.size(), "name"));
      return;
    }
    std::vector<Real> xs;
    for (const std::string& name : r.gauges)
      for (const ProbeSpec& p : spec_.probes)
        if (p.name == name && p.type == ProbeType::WaveGauge) xs.push_back(p.x);
    if (xs.size() != 3 || xs[0] == xs[1] || xs[1] == xs[2] || xs[0] == xs[2]) {
      add("/reflection_analysis/gauges", "three wave gauges at different x", count_text(xs.size(), "gauge"));
    } else if (spec_.waves.period > 0.0) {
      // Mansard & Funke's least-squares fit is singular when every spacing is near a multiple of
      // half the wavelength (9 − |Σ e^{2ik x_p}|² → 0): refused at the peak period, with the same
      // bound the separation uses to skip a frequency (coastal/reflection_analysis.cpp).
      const Real depth = r.depth > 0.0 ? r.depth : spec_.waves.depth;
      const Real k = coastal::wave_number(2.0 * kPi / spec_.waves.period, depth, spec_.gravity.norm());
      if (k > 0.0) {
        Real re = 0.0, im = 0.0;
        for (Real x : xs) {
          re += std::cos(2.0 * k * (x - xs[0]));
          im += std::sin(2.0 * k * (x - xs[0]));
        }
        if (9.0 - (re * re + im * im) < 0.9)
          add("/reflection_analysis/gauges",
              "three gauges whose spacings are not all near multiples of half the peak wavelength, L/2 = " +
                  fmt::format("{:.3g}", kPi / k) + " m (the incident/reflected separation is singular there)",
              "spacings " + fmt::format("{:.3g}", xs[1] - xs[0]) + " m and " + fmt::format("{:.3g}", xs[2] - xs[0]) + " m");
      }
    }
    need(r.from_t >= 0.0 && r.from_t < spec_.duration, "/reflection_analysis/from_t",
         "a time in [0, duration) (s)", r.from_t);
    if (!(r.depth > 0.0) && !(spec_.waves.depth > 0.0))
      add("/reflection_analysis/depth", "a number > 0 (m) when the case has no waves.depth", fmt::format("{}", r.depth));
  }

  void check_probes(bool domain_ok) {
    const std::string domain = box_text(spec_.domain);
    for (std::size_t i = 0; i < spec_.probes.size(); ++i) {
      const ProbeSpec& probe = spec_.probes[i];
      std::string path = index_path("/probes", i);
      if (probe.name.empty()) add(path + "/name", "a non-empty name", "\"\"");
      for (std::size_t j = 0; j < i; ++j) {
        if (!probe.name.empty() && spec_.probes[j].name == probe.name) {
          add(path + "/name", "a name no earlier probe uses", "\"" + probe.name + "\" (also probe " +
                                                                  std::to_string(j) + ")");
          break;
        }
      }
      switch (probe.type) {
        case ProbeType::Pressure:
        case ProbeType::SurgeFront:
          if (domain_ok && !inside_domain(probe.position))
            add(path + "/position", "a point inside the domain " + domain + " (m)", point(probe.position));
          break;
        case ProbeType::Runup:
          if (!spec_.structure || spec_.structure->kind != StructureKind::SlopingWall)
            add(path + "/type", "a \"runup\" probe only with a sloping structure (structure.type \"sloping\")",
                spec_.structure ? "a vertical structure" : "no structure");
          break;
        case ProbeType::OvertoppingGate:
        case ProbeType::WaveGauge:
          if (domain_ok && !inside_domain(Vec2(probe.x, spec_.domain.min.y())))
            add(path + "/x",
                "an x inside the domain [" + fmt::format("{}", spec_.domain.min.x()) + ", " + fmt::format("{}", spec_.domain.max.x()) +
                    "] (m)",
                fmt::format("{}", probe.x));
          break;
      }
      if (probe.type == ProbeType::SurgeFront && probe.direction != 1.0 && probe.direction != -1.0)
        add(path + "/direction", "1 (front runs to +x) or -1 (to -x)", fmt::format("{}", probe.direction));
    }
  }

  const CaseSpec& spec_;
  std::vector<SpecProblem> problems_;
};

}  // namespace

double estimated_particle_count(const CaseSpec& spec) {
  if (!(spec.dr0 > 0.0)) return 0.0;
  double area = 0.0;
  for (const FluidSpec& f : spec.fluid) {
    if (f.box) area += (f.box->max - f.box->min).cwiseMax(0.0).prod();
    else if (f.polygon.size() >= 3) area += filled_polygon_area(f.polygon, spec.dr0);
  }
  double wall_particles = 0.0;
  for (const WallSpec& w : case_walls(spec)) {
    double layers = w.layers > 0 ? w.layers : default_wall_layers(spec);
    wall_particles += (polyline_length(w.points) / spec.dr0 + 1.0) * layers;
  }
  const WallSpec paddle = paddle_wall(spec);
  if (!paddle.points.empty()) {
    const double layers = paddle.layers > 0 ? paddle.layers : default_wall_layers(spec);
    wall_particles += (polyline_length(paddle.points) / spec.dr0 + 1.0) * layers;
  }
  return area / (spec.dr0 * spec.dr0) + wall_particles;
}

std::vector<SpecProblem> check(const CaseSpec& spec) { return Checker(spec).run(); }

namespace {
// A shortfall below a thousandth of a row is no water level a gauge can see; below it a dr0
// typed to a few digits (0.01466666 for 0.44 m / 30) would warn about a fifth of a micrometre.
constexpr Real kFillTolerance = 1e-3;

// The shortest decimal dr0 that fills `length` with exactly `cells` rows, within the tolerance:
// length/cells is rounded down, since rounded up (0.007143 for 0.3 m / 42) it fills a row less.
std::string filling_dr0(Real length, long long cells) {
  const Real exact = length / static_cast<Real>(cells);
  for (int digits = 4; digits <= 12; ++digits) {
    const Real scale = std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(exact))));
    const Real d = std::floor(exact * scale) / scale;
    if (whole_cells(length, d) == cells && length - static_cast<Real>(cells) * d <= kFillTolerance * d)
      return fmt::format("{:.{}g}", d, digits);
  }
  return fmt::format("{}", exact);
}
}  // namespace

std::vector<SpecProblem> fill_warnings(const CaseSpec& spec) {
  std::vector<SpecProblem> warnings;
  const Real dr0 = spec.dr0;
  auto side = [&](Real length, const std::string& path, const char* what, const char* rows, const char* effect) {
    const long long cells = whole_cells(length, dr0);
    const Real shortfall = length - static_cast<Real>(cells) * dr0;
    if (shortfall <= kFillTolerance * dr0 || cells < 1) return;
    warnings.push_back(
        {path, std::string("a ") + what + " that is a whole number of dr0 = " + fmt::format("{}", dr0) + " m (blocks fill whole " +
                   rows + ")",
         fmt::format("{}", length) + " m, " + fmt::format("{:.6g}", length / dr0) + " " + rows + ": the fluid fills " + fmt::format("{:.4g}", cells * dr0) + " m, " +
             fmt::format("{:.4g}", shortfall) + " m short" + effect + "; dr0 = " + filling_dr0(length, cells + 1) + " or " +
             filling_dr0(length, cells) + " fills it"});
  };
  for (std::size_t i = 0; i < spec.fluid.size(); ++i) {
    const FluidSpec& f = spec.fluid[i];
    const std::string path = index_path("/fluid", i) + (f.box ? "/box" : "/polygon");
    const Bounds b = f.box ? Bounds{f.box->min, f.box->max} : bounds(f.polygon);
    side(b.hi.y() - b.lo.y(), path, "height", "rows",
         ", so the water starts that much below its still level and wave gauges read that much low");
    // A polygon's width often ends on a slope, where the short column is cut away anyway.
    if (f.box) side(b.hi.x() - b.lo.x(), path, "width", "columns", "");
  }
  return warnings;
}

}  // namespace overtop::solver
