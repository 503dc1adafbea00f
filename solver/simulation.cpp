#include "simulation.h"

#include <chrono>

#include "case_builder.h"
#include "damping_zone.h"
#include "probes/overtopping_gate.h"
#include "probes/wave_gauge.h"
#include "restart_file.h"
#include "sps_turbulence.h"
#include "structure.h"

namespace overtop::solver {

Simulation::Simulation(const CaseSpec& spec)
    : spec_(spec),
      state_(build_initial_state(spec)),
      ctx_(make_context(spec)),
      nu_s_(resolved_surface_viscosity(spec)),
      scheme_(make_scheme(spec, state_)) {
  state_.particles.keep_start_of_step(scheme_->start_of_step_arrays());
  for (const ProbeSpec& ps : spec.probes)
    if (auto probe = make_probe(ps, spec)) probes_.push_back(std::move(probe));
  for (auto& probe : probes_) probe->observe(state_);
  if (spec.waves.type != WaveType::None) {
    paddle_ = std::make_unique<PistonPaddle>(spec.waves, spec.gravity.norm());
    still_level_ = still_water_level(spec);
    const Particles& p = state_.particles;
    paddle_rest_.assign(p.size(), Vec2::Zero());
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == ParticleKind::Paddle) paddle_rest_[static_cast<std::size_t>(p.id[i])] = p.position[i];
  }
  if (spec.return_pump.enabled) {
    Real gate_x = spec.structure ? crest_landward_edge(*spec.structure)[0] : spec.domain.max[0];
    for (const auto& probe : probes_)
      if (const auto* gate = dynamic_cast<const OvertoppingGate*>(probe.get())) {
        gate_x = gate->x();
        break;
      }
    pump_ = std::make_unique<ReturnPump>(spec, ctx_, gate_x);
  }
}

void Simulation::move_paddle() {
  Particles& p = state_.particles;
  const Real t = state_.time;
  const Real face = spec_.waves.paddle_x + paddle_now_.x;
  if (spec_.waves.absorption && state_.last_dt > 0.0) {
    const Real dx = absorption_gauge_offset(spec_.waves.depth, ctx_.kernel.support());
    paddle_eta_ = surface_height_at(p, ctx_, face + dx, still_level_ - spec_.waves.depth) - still_level_;
    paddle_->absorb(t, state_.last_dt, paddle_eta_, dx, paddle_now_.x);
  }
  paddle_now_ = paddle_->motion(t + 0.5 * state_.last_dt);
  const Vec2 shift(paddle_now_.x, 0.0), u(paddle_now_.u, 0.0), a(paddle_now_.a, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::Paddle) continue;
    p.position[i] = paddle_rest_[static_cast<std::size_t>(p.id[i])] + shift;
    p.prescribed_velocity[i] = u;
    p.prescribed_acceleration[i] = a;
  }
}

Simulation::~Simulation() = default;

// One step as its stages: paddle, the scheme's own list, damping zone, probes, integrity check.
StepReport Simulation::step() {
  const auto t0 = std::chrono::steady_clock::now();
  StepReport report = step_stages();
  profile_.step_seconds += std::chrono::duration<Real>(std::chrono::steady_clock::now() - t0).count();
  ++profile_.steps;
  return report;
}

StepReport Simulation::step_stages() {
  if (paddle_) profile_.time(Stage::Paddle, [&] { move_paddle(); });
  StepReport report = scheme_->step(state_, profile_);
  if (report.ok() && spec_.damping_zone.enabled)
    profile_.time(Stage::DampingZone,
                  [&] { apply_damping_zone(state_.particles, spec_.damping_zone, state_.last_dt); });
  if (!integrity_ && report.ok()) {
    first_dt_ = state_.last_dt;
    integrity_ = std::make_unique<IntegrityCheck>(spec_, first_dt_);
  }
  if (!report.ok()) return report;
  profile_.time(Stage::Probes, [&] {
    for (auto& probe : probes_) probe->observe(state_);
    // After the gates have seen this step's crossings: what reached the basin goes back.
    if (pump_) {
      const std::vector<Index> moved = pump_->run(state_.particles, ctx_);
      if (!moved.empty())
        for (auto& probe : probes_)
          if (auto* gate = dynamic_cast<OvertoppingGate*>(probe.get())) gate->returned(moved);
    }
  });
  StepReport checked = profile_.time(Stage::IntegrityCheck, [&] { return integrity_->check(state_); });
  if (!checked.ok()) return checked;
  return report;
}

StepReport Simulation::advance_to(Real t, const std::atomic<bool>* stop) {
  StepReport report;
  report.dt = state_.last_dt;
  scheme_->set_cancel(stop);
  while (state_.time < t) {
    if (stop && stop->load(std::memory_order_relaxed)) {
      report.status = StepStatus::Stopped;
      break;
    }
    report = step();
    if (!report.ok()) {
      scheme_->set_cancel(nullptr);
      return report;
    }
  }
  scheme_->set_cancel(nullptr);
  // Outputs are read where advance_to stops; a failed state may hold NaN, so it is left as it is.
  profile_.time(Stage::OutputFields, [&] { scheme_->update_output_fields(state_); });
  return report;
}

std::vector<std::vector<Real>> Simulation::sample_probes() {
  std::vector<std::vector<Real>> rows;
  rows.reserve(probes_.size());
  for (auto& probe : probes_) rows.push_back(probe->sample(state_, ctx_));
  return rows;
}

FlowDiagnostics Simulation::diagnostics() const {
  const Particles& p = state_.particles;
  FlowDiagnostics d;
  d.time = state_.time;
  d.dt = state_.last_dt;
  d.removed = state_.removed;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const Real u2 = p.velocity[i].squaredNorm();
    d.kinetic_energy += 0.5 * p.mass[i] * u2;
    d.fluid_volume += p.mass[i] / p.density[i];
    d.max_speed = std::max(d.max_speed, std::sqrt(u2));
    ++d.fluid_particles;
  }
  return d;
}

void Simulation::fill_snapshot(Snapshot& out) const {
  const Particles& p = state_.particles;
  const std::size_t n = p.size();
  out.resize(n);
  out.time = state_.time;
  out.step = state_.step;
  out.dr0 = static_cast<float>(spec_.dr0);
  out.rho0 = static_cast<float>(spec_.solver.rho0);
  out.domain_min = {static_cast<float>(spec_.domain.min[0]), static_cast<float>(spec_.domain.min[1])};
  out.domain_max = {static_cast<float>(spec_.domain.max[0]), static_cast<float>(spec_.domain.max[1])};
  const Real rho0 = spec_.solver.rho0;
  auto f = [&out](Field field) -> std::vector<float>& { return out.field(field); };
  for (std::size_t i = 0; i < n; ++i) {
    out.x[i] = static_cast<float>(p.position[i][0]);
    out.y[i] = static_cast<float>(p.position[i][1]);
    out.vx[i] = static_cast<float>(p.velocity[i][0]);
    out.vy[i] = static_cast<float>(p.velocity[i][1]);
    out.id[i] = p.id[i];
    out.kind[i] = p.kind[i];
    f(Field::Pressure)[i] = static_cast<float>(p.pressure[i]);
    f(Field::Speed)[i] = static_cast<float>(p.velocity[i].norm());
    f(Field::DensityError)[i] = static_cast<float>((p.density[i] - rho0) / rho0);
    f(Field::EffectiveViscosity)[i] = static_cast<float>(p.nu_effective[i]);
    f(Field::TurbulentViscosity)[i] = static_cast<float>(p.nu_turbulent[i]);
    f(Field::SurfaceViscosity)[i] = static_cast<float>(p.surface_weight[i] * nu_s_);
    f(Field::Ksps)[i] = static_cast<float>(sps_kinetic_energy(p.nu_turbulent[i], spec_.dr0));
    f(Field::SurfaceFlag)[i] = static_cast<float>(p.surface_weight[i]);
    f(Field::Vorticity)[i] = p.vorticity[i];
    f(Field::KernelSum)[i] = static_cast<float>(p.kernel_sum[i]);
  }
  out.walls.clear();
  for (const WallSpec& w : case_walls(spec_)) {
    std::vector<std::array<float, 2>> line;
    for (const Vec2& q : w.points) line.push_back({static_cast<float>(q[0]), static_cast<float>(q[1])});
    out.walls.push_back(std::move(line));
  }
  if (paddle_) {
    WallSpec w = paddle_wall(spec_);
    std::vector<std::array<float, 2>> line;
    for (const Vec2& q : w.points)
      line.push_back({static_cast<float>(q[0] + paddle_now_.x), static_cast<float>(q[1])});
    out.walls.push_back(std::move(line));
  }
  out.probes.clear();
}

// The clock and the particles: the start of the saved state and all that the digest covers.
void Simulation::put_clock_and_particles(StateWriter& w) const {
  w.put(state_.time);
  w.put(state_.step);
  w.put(state_.last_dt);
  w.put(state_.removed);
  state_.particles.save_state(w);
}

// Sized by a counting pass and moved out: the state is the run's memory once more, and grown
// by doubling then copied out it was held about three times over at a checkpoint.
std::string Simulation::save_state() const {
  StateWriter size = StateWriter::size_only();
  write_state(size);
  StateWriter w;
  w.reserve(size.size());
  write_state(w);
  return std::move(w).release();
}

void Simulation::write_state(StateWriter& w) const {
  w.put_tag("SIMU");
  put_clock_and_particles(w);
  scheme_->save_state(w);
  w.put(paddle_ != nullptr);
  if (paddle_) {
    paddle_->save_state(w);
    w.put(paddle_now_);
    w.put(paddle_eta_);
  }
  w.put<std::uint64_t>(probes_.size());
  for (const auto& probe : probes_) probe->save_state(w);
  w.put(pump_ != nullptr);
  if (pump_) pump_->save_state(w);
  w.put(first_dt_);
  w.put(profile_);
  w.put_tag("END.");
}

std::uint64_t Simulation::state_digest() const {
  StateWriter w = StateWriter::digest_only();
  put_clock_and_particles(w);
  return w.digest();
}

void Simulation::restore_state(std::string_view bytes) {
  StateReader r(bytes);
  r.expect_tag("SIMU", "simulation");
  r.get(state_.time);
  r.get(state_.step);
  r.get(state_.last_dt);
  r.get(state_.removed);
  state_.particles.restore_state(r);
  scheme_->restore_state(r);
  if (r.get<bool>() != (paddle_ != nullptr)) r.fail("a paddle where the case has none, or none where it has one");
  if (paddle_) {
    paddle_->restore_state(r);
    r.get(paddle_now_);
    r.get(paddle_eta_);
  }
  if (r.get<std::uint64_t>() != probes_.size()) r.fail("another number of probes than the case has");
  for (auto& probe : probes_) probe->restore_state(r);
  if (r.get<bool>() != (pump_ != nullptr)) r.fail("a return pump where the case has none, or none where it has one");
  if (pump_) pump_->restore_state(r);
  r.get(first_dt_);
  r.get(profile_);
  r.expect_tag("END.", "end of simulation state");
  if (!r.at_end()) r.fail("bytes after the end of the simulation state");
  integrity_.reset();
  if (first_dt_ > 0.0) integrity_ = std::make_unique<IntegrityCheck>(spec_, first_dt_);
}

}  // namespace overtop::solver
