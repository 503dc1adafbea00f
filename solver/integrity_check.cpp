#include "integrity_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "case_builder.h"
#include "geometry.h"
#include "structure.h"

namespace overtop::solver {

IntegrityCheck::IntegrityCheck(const CaseSpec& spec, Real first_dt)
    : domain_(spec.domain), open_(spec.open_sides), margin_(0.5 * spec.dr0), min_dt_(1e-4 * first_dt) {
  // A particle counts as inside a wall only well past its line (see check()), so that fluid
  // resting on it at dr0/2 is never flagged.
  segments_ = wall_bands(case_walls(spec), spec);
}

namespace {

std::string where(const State& s, std::size_t i) {
  std::ostringstream o;
  o << "at t = " << s.time << " s, step " << s.step << ", particle " << s.particles.id[i];
  return o.str();
}

StepReport failure(StepStatus status, std::string message) {
  StepReport r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

bool IntegrityCheck::near_a_wall_line(const Vec2& x, Real distance) const {
  return std::any_of(segments_.begin(), segments_.end(), [&](const WallBand& s) {
    return distance_to_segment(x, s.a, s.a + s.length * s.t) < distance;
  });
}

IntegrityCheck::Verdict IntegrityCheck::inspect(const State& state, std::size_t i, StepReport* report) const {
  const Particles& p = state.particles;
  const auto fail = [&](StepStatus status, auto&& message) {
    if (report) *report = failure(status, message());
    return Verdict::Failed;
  };
  const Vec2& x = p.position[i];
  if (!std::isfinite(x[0]) || !std::isfinite(x[1]))
    return fail(StepStatus::NonFinite, [&] { return "position is not finite " + where(state, i); });
  if (!std::isfinite(p.velocity[i][0]) || !std::isfinite(p.velocity[i][1]))
    return fail(StepStatus::NonFinite, [&] { return "velocity is not finite " + where(state, i); });
  if (!std::isfinite(p.density[i]) || p.density[i] <= 0.0)
    return fail(StepStatus::NonFinite, [&] { return "density is not finite and positive " + where(state, i); });

  // Closed sides are usually wall lines, which fluid may touch: only past half a spacing
  // beyond them has it left. Open sides remove a particle as soon as it crosses.
  const Real m = margin_;
  const bool out_left = x[0] < domain_.min[0] - (open_.left ? 0.0 : m);
  const bool out_right = x[0] > domain_.max[0] + (open_.right ? 0.0 : m);
  const bool out_bottom = x[1] < domain_.min[1] - (open_.bottom ? 0.0 : m);
  const bool out_top = x[1] > domain_.max[1] + (open_.top ? 0.0 : m);
  if (out_left || out_right || out_bottom || out_top) {
    const bool through_open = (out_left && open_.left) || (out_right && open_.right) ||
                              (out_bottom && open_.bottom) || (out_top && open_.top);
    if (through_open) return Verdict::Leaving;
    return fail(StepStatus::LeftDomain, [&] {
      std::ostringstream o;
      o << "fluid left the domain through a closed side " << where(state, i) << " at (" << x[0] << ", " << x[1]
        << ") m";
      return o.str();
    });
  }
  for (const WallBand& s : segments_) {
    const Real depth = (x - s.a).dot(s.n);
    const Real along = (x - s.a).dot(s.t);
    if (depth > 0.5 * s.thickness && depth < s.thickness && along >= 0.0 && along <= s.length) {
      // Deep in this segment's band, but a band also reaches under the neighbouring segment's
      // face at a convex corner (a seawall crest's landward edge: the drop's band reaches up to
      // the crest line). Only a particle that is also far from every wall line is inside.
      if (near_a_wall_line(x, 0.5 * s.thickness)) continue;
      return fail(StepStatus::ParticleInWall, [&] {
        std::ostringstream o;
        o << "fluid particle inside a wall " << where(state, i) << " at (" << x[0] << ", " << x[1] << ") m";
        return o.str();
      });
    }
  }
  return Verdict::Ok;
}

StepReport IntegrityCheck::check(State& state) const {
  Particles& p = state.particles;
  // In parallel (it was 7 % of a two-thread dam-break step run serially): the lowest failing
  // index is a min, so the report is the serial loop's whatever the thread count.
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  std::ptrdiff_t first_failed = n, first_leaving = n;
#pragma omp parallel for schedule(static) reduction(min : first_failed, first_leaving)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[static_cast<std::size_t>(i)])) continue;
    const Verdict v = inspect(state, static_cast<std::size_t>(i), nullptr);
    if (v == Verdict::Failed) first_failed = std::min(first_failed, i);
    if (v == Verdict::Leaving) first_leaving = std::min(first_leaving, i);
  }
  if (first_failed < n) {
    StepReport report;
    inspect(state, static_cast<std::size_t>(first_failed), &report);
    return report;
  }
  if (first_leaving < n) {  // rare: flag the leavers from the first one on
    std::vector<char> leaving(p.size(), 0);
    for (auto i = static_cast<std::size_t>(first_leaving); i < p.size(); ++i)
      leaving[i] = is_fluid(p.kind[i]) && inspect(state, i, nullptr) == Verdict::Leaving;
    for (char c : leaving) state.removed += c;
    p.remove_if(leaving);
  }
  if (state.last_dt < min_dt_) {
    std::ostringstream o;
    o << "time step collapsed to " << state.last_dt << " s at t = " << state.time << " s, step "
      << state.step;
    return failure(StepStatus::TimeStepCollapsed, o.str());
  }
  return {};
}

}  // namespace overtop::solver
