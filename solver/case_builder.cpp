#include "case_builder.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "equation_of_state.h"
#include "geometry.h"
#include "piston_paddle.h"
#include "structure.h"

namespace overtop::solver {

int default_wall_layers(const CaseSpec& spec) {
  return static_cast<int>(std::ceil(2.0 * spec.solver.h_over_dr0 - 1e-9));
}

std::vector<WallBand> wall_bands(const std::vector<WallSpec>& walls, const CaseSpec& spec) {
  std::vector<WallBand> bands;
  for (const WallSpec& w : walls) {
    const int layers = w.layers > 0 ? w.layers : default_wall_layers(spec);
    for (std::size_t s = 0; s + 1 < w.points.size(); ++s) {
      const Vec2 a = w.points[s], b = w.points[s + 1];
      const Real len = (b - a).norm();
      if (len <= 0.0) continue;
      const Vec2 t = (b - a) / len;
      bands.push_back({a, t, Vec2(t[1], -t[0]), len, layers * spec.dr0});
    }
  }
  return bands;
}

namespace {

// Initial free surface of a sloshing test: η(x) = A cos(k (x − x0)).
Real initial_elevation(const CaseSpec& spec, Real x) {
  if (spec.initial_wave_amplitude == 0.0 || spec.initial_wave_length <= 0.0) return 0.0;
  const Real k = 2.0 * kPi / spec.initial_wave_length;
  return spec.initial_wave_amplitude * std::cos(k * (x - spec.initial_wave_x0));
}

// A lattice point stays unless it lies closer than dr0/2 to a wall line or on a wall's particle
// side within its layers. So a fluid polygon may be drawn along a slope (or a box may end a hair
// past a wall) and the points that would sit on or among the wall particles are simply left out;
// spec_check refuses blocks that reach deeper into a wall than that.
bool clear_of_walls(const Vec2& x, const std::vector<WallBand>& bands, Real dr0) {
  const Real clearance = 0.5 * dr0 * (1.0 - 1e-6);
  for (const WallBand& w : bands) {
    const Real along = (x - w.a).dot(w.t);
    const Real side = (x - w.a).dot(w.n);
    const Real clamped = std::clamp(along, 0.0, w.length);
    if ((x - (w.a + clamped * w.t)).norm() < clearance) return false;
    if (along >= 0.0 && along <= w.length && side > 0.0 && side < w.thickness + clearance) return false;
  }
  return true;
}

// The paddle's particles (kind Paddle: walls that Simulation moves), `layers` columns behind the
// face from the bed up to its top, and the bed under the face's whole backward travel, which the
// preset's bed need not cover: its particles closer than dr0/2 to an existing wall particle are
// left out, so a bed that does reach under the paddle is not doubled.
void add_paddle(const CaseSpec& spec, const WallSpec& paddle, Particles& p) {
  const Real dr0 = spec.dr0, rho0 = spec.solver.rho0;
  const int layers = paddle.layers > 0 ? paddle.layers : default_wall_layers(spec);
  const Real face = paddle.points[0][0], top = paddle.points[0][1], bed = paddle.points[1][1];
  const int rows = std::max(1, static_cast<int>(std::lround((top - bed) / dr0)));
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < rows; ++j)
      p.add(Vec2(face - (k + 0.5) * dr0, bed + (j + 0.5) * dr0), Vec2::Zero(), rho0, rho0 * dr0 * dr0,
            ParticleKind::Paddle);

  const PaddleTravel travel = paddle_travel(spec.waves, spec.gravity.norm());
  const Real from = face - travel.back - (layers + 1) * dr0;
  const int columns = static_cast<int>(std::ceil((face - from) / dr0));
  std::vector<Vec2> existing;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::Wall && std::abs(p.position[i][1] - bed) < (layers + 1) * dr0 &&
        p.position[i][0] > from - dr0 && p.position[i][0] < face + dr0)
      existing.push_back(p.position[i]);
  for (int k = 0; k < layers; ++k)
    for (int i = 0; i < columns; ++i) {
      const Vec2 x(face - (i + 0.5) * dr0, bed - (k + 0.5) * dr0);
      bool taken = false;
      for (const Vec2& e : existing) taken = taken || (e - x).norm() < 0.5 * dr0;
      if (!taken) p.add(x, Vec2::Zero(), rho0, rho0 * dr0 * dr0, ParticleKind::Wall);
    }
}

}  // namespace

std::vector<std::vector<Vec2>> fluid_points_by_block(const CaseSpec& spec) {
  std::vector<WallSpec> all_walls = case_walls(spec);
  const WallSpec paddle = paddle_wall(spec);
  if (!paddle.points.empty()) all_walls.push_back(paddle);
  const std::vector<WallBand> bands = wall_bands(all_walls, spec);

  std::vector<std::vector<Vec2>> blocks;
  for (const FluidSpec& block : spec.fluid) {
    FluidSpec b = block;
    Real top = 0.0;
    if (b.box) {
      top = b.box->max[1];
      b.box->max[1] += std::abs(spec.initial_wave_amplitude);
    }
    auto keep = [&](const Vec2& x) {
      return (!b.box || x[1] < top + initial_elevation(spec, x[0])) && clear_of_walls(x, bands, spec.dr0);
    };
    blocks.push_back(fill_fluid(b, spec.dr0, keep));
  }
  return blocks;
}

State build_initial_state(const CaseSpec& spec) {
  const Real dr0 = spec.dr0;
  const Real rho0 = spec.solver.rho0;
  const EquationOfState eos(rho0, resolved_sound_speed(spec));
  const Real g = spec.gravity.norm();

  State state;
  Particles& p = state.particles;

  const std::vector<WallSpec> walls = case_walls(spec);
  const WallSpec paddle = paddle_wall(spec);

  std::vector<Vec2> fluid;
  for (const std::vector<Vec2>& block : fluid_points_by_block(spec)) fluid.insert(fluid.end(), block.begin(), block.end());

  // Hydrostatic start: each particle's depth below the top of its own lattice column.
  std::map<long long, Real> column_top;
  auto column = [dr0](const Vec2& x) { return std::llround(std::floor(x[0] / dr0)); };
  for (const Vec2& x : fluid) {
    auto [it, fresh] = column_top.try_emplace(column(x), x[1]);
    if (!fresh) it->second = std::max(it->second, x[1]);
  }
  std::vector<std::vector<Vec2>> wall_points;
  std::size_t count = fluid.size();
  for (const WallSpec& wall : walls) {
    const int layers = wall.layers > 0 ? wall.layers : default_wall_layers(spec);
    wall_points.push_back(layer_wall(wall.points, layers, dr0));
    count += wall_points.back().size();
  }
  // Added one by one, the arrays would grow by doubling and leave the heap a third larger than
  // they are (peak RSS per particle is a target of the speed issue).
  p.reserve(count);

  for (const Vec2& x : fluid) {
    const Real depth = column_top[column(x)] + 0.5 * dr0 - x[1];
    const Real rho = eos.density(rho0 * g * depth);
    p.add(x, Vec2::Zero(), rho, rho * dr0 * dr0, ParticleKind::Fluid);
  }
  for (const std::vector<Vec2>& points : wall_points)
    for (const Vec2& x : points) p.add(x, Vec2::Zero(), rho0, rho0 * dr0 * dr0, ParticleKind::Wall);

  if (!paddle.points.empty()) add_paddle(spec, paddle, p);

  for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = is_fluid(p.kind[i]) ? eos.pressure(p.density[i]) : 0.0;
  return state;
}

}  // namespace overtop::solver
