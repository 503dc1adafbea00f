#include "particles.h"

#include <algorithm>
#include <cstddef>

namespace overtop::solver {

namespace {

// Every per-particle array, so that resize/permute/remove cannot forget one.
template <class P, class F>
void for_each_field(P& p, F&& f) {
  f(p.position); f(p.velocity); f(p.density); f(p.mass); f(p.kind); f(p.id);
  f(p.pressure); f(p.wall_velocity); f(p.prescribed_velocity); f(p.prescribed_acceleration);
  f(p.kernel_sum); f(p.position_divergence); f(p.surface_weight);
  f(p.nu_turbulent); f(p.nu_effective); f(p.vorticity);
  f(p.neighbour_count); f(p.acceleration); f(p.density_rate);
  f(p.position0); f(p.velocity0); f(p.density0);
}

}  // namespace

// Every array but the start-of-step ones the integrator does not keep.
template <class F>
void for_each_kept_field(Particles& p, F&& f) {
  for_each_field(p, [&](auto& v) {
    const void* field = &v;
    if (field == &p.position0 && !p.start_of_step_kept.position) return;
    if (field == &p.density0 && !p.start_of_step_kept.density) return;
    f(v);
  });
}

void Particles::resize(std::size_t n) {
  for_each_kept_field(*this, [n](auto& v) { v.resize(n); });
}

void Particles::reserve(std::size_t n) {
  for_each_kept_field(*this, [n](auto& v) { v.reserve(n); });
}

void Particles::keep_start_of_step(StartOfStepArrays kept) {
  start_of_step_kept = kept;
  if (!kept.position) std::vector<Vec2>().swap(position0);
  if (!kept.density) std::vector<Real>().swap(density0);
}

void Particles::add(const Vec2& x, const Vec2& v, Real rho, Real m, ParticleKind k) {
  const std::size_t i = size();
  resize(i + 1);
  position[i] = x;
  velocity[i] = v;
  density[i] = rho;
  mass[i] = m;
  kind[i] = k;
  id[i] = static_cast<Index>(i);
  wall_velocity[i] = Vec2::Zero();
  prescribed_velocity[i] = Vec2::Zero();
  prescribed_acceleration[i] = Vec2::Zero();
  acceleration[i] = Vec2::Zero();
  if (start_of_step_kept.position) position0[i] = x;
  velocity0[i] = v;
  if (start_of_step_kept.density) density0[i] = rho;
}

void Particles::permute(const std::vector<Index>& order) {
  // In place, cycle by cycle: a gathered copy held the widest field's 16 B per particle for good
  // (peak RSS per particle is a target of the speed issue); the marks cost one bit.
  std::vector<bool> placed(order.size());
  for_each_kept_field(*this, [&](auto& v) {
    std::fill(placed.begin(), placed.end(), false);
    for (std::size_t start = 0; start < order.size(); ++start) {
      if (placed[start]) continue;
      const auto first = v[start];
      std::size_t i = start;
      for (auto from = static_cast<std::size_t>(order[i]); from != start; from = static_cast<std::size_t>(order[i])) {
        v[i] = v[from];
        placed[i] = true;
        i = from;
      }
      v[i] = first;
      placed[i] = true;
    }
  });
}

void Particles::remove_if(const std::vector<char>& flag) {
  for_each_kept_field(*this, [&flag](auto& v) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!flag[i]) v[w++] = v[i];
    v.resize(w);
  });
}

void Particles::save_state(StateWriter& w) const {
  w.put_tag("PRTC");
  for_each_field(*this, [&w](const auto& v) { w.put_vector(v); });
}

void Particles::restore_state(StateReader& r) {
  r.expect_tag("PRTC", "particles");
  // The file holds every array (a freed one as empty), so that it does not depend on the scheme.
  for_each_field(*this, [&r](auto& v) { r.get_vector(v); });
  keep_start_of_step(start_of_step_kept);
  bool same = true;
  for_each_kept_field(*this, [&](const auto& v) { same = same && v.size() == position.size(); });
  if (!same) r.fail("particle arrays of different lengths");
}

}  // namespace overtop::solver
