#include "case_builder.h"

#include <cmath>
#include <map>

#include "equation_of_state.h"
#include "geometry.h"

namespace overtop::solver {

int default_wall_layers(const CaseSpec& spec) {
  return static_cast<int>(std::ceil(2.0 * spec.solver.h_over_dr0 - 1e-9));
}

namespace {

// Initial free surface of a sloshing test: η(x) = A cos(k (x − x0)).
Real initial_elevation(const CaseSpec& spec, Real x) {
  if (spec.initial_wave_amplitude == 0.0 || spec.initial_wave_length <= 0.0) return 0.0;
  const Real k = 2.0 * kPi / spec.initial_wave_length;
  return spec.initial_wave_amplitude * std::cos(k * (x - spec.initial_wave_x0));
}

}  // namespace

State build_initial_state(const CaseSpec& spec) {
  const Real dr0 = spec.dr0;
  const Real rho0 = spec.solver.rho0;
  const EquationOfState eos(rho0, resolved_sound_speed(spec));
  const Real g = spec.gravity.norm();

  State state;
  Particles& p = state.particles;

  std::vector<Vec2> fluid;
  for (const FluidSpec& block : spec.fluid) {
    FluidSpec b = block;
    Real top = 0.0;
    if (b.box) {
      top = b.box->max[1];
      b.box->max[1] += std::abs(spec.initial_wave_amplitude);
    }
    auto keep = [&](const Vec2& x) { return !b.box || x[1] < top + initial_elevation(spec, x[0]); };
    for (const Vec2& x : fill_fluid(b, dr0, keep)) fluid.push_back(x);
  }

  // Hydrostatic start: each particle's depth below the top of its own lattice column.
  std::map<long long, Real> column_top;
  auto column = [dr0](const Vec2& x) { return std::llround(std::floor(x[0] / dr0)); };
  for (const Vec2& x : fluid) {
    auto [it, fresh] = column_top.try_emplace(column(x), x[1]);
    if (!fresh) it->second = std::max(it->second, x[1]);
  }
  for (const Vec2& x : fluid) {
    const Real depth = column_top[column(x)] + 0.5 * dr0 - x[1];
    const Real rho = eos.density(rho0 * g * depth);
    p.add(x, Vec2::Zero(), rho, rho * dr0 * dr0, ParticleKind::Fluid);
  }

  for (const WallSpec& wall : spec.walls) {
    const int layers = wall.layers > 0 ? wall.layers : default_wall_layers(spec);
    for (const Vec2& x : layer_wall(wall.points, layers, dr0))
      p.add(x, Vec2::Zero(), rho0, rho0 * dr0 * dr0, ParticleKind::Wall);
  }

  for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = is_fluid(p.kind[i]) ? eos.pressure(p.density[i]) : 0.0;
  return state;
}

}  // namespace overtop::solver
