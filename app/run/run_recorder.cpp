#include "app/run/run_recorder.h"

#include <algorithm>
#include <cmath>

#include "solver/probes/wave_gauge.h"
#include "solver/spec.h"

namespace overtop::app {

namespace fs = std::filesystem;

RunRecorder::RunRecorder(const fs::path& run_dir, const solver::Simulation& sim, solver::StateReader* resume)
    : window_start_(sim.spec().noise_window_start) {
  const solver::CaseSpec& spec = sim.spec();
  // Resuming: the CSVs' lengths come first in the recorder's state, then each file is continued
  // from its length, in the order save_state wrote them.
  std::vector<std::int64_t> lengths;
  std::size_t next_length = 0;
  if (resume) {
    resume->expect_tag("RECD", "run recorder");
    resume->get_vector(lengths);
    const std::size_t expected = sim.probes().size() + 1 + (sim.paddle() ? 1 : 0);
    if (lengths.size() != expected) resume->fail("another number of CSV files than the case writes");
  }
  auto open_csv = [&](const fs::path& path, const std::vector<std::string>& header) {
    if (resume) return std::make_unique<CsvWriter>(path, lengths[next_length++]);
    return std::make_unique<CsvWriter>(path, header);
  };
  if (!sim.probes().empty()) fs::create_directories(run_dir / "probes");
  for (const auto& probe : sim.probes()) {
    std::vector<std::string> header{"t [s]"};
    for (const auto& c : probe->columns()) header.push_back(c.name + " [" + c.unit + "]");
    probe_csvs_.push_back(open_csv(run_dir / "probes" / (probe->name() + ".csv"), header));
  }
  diagnostics_csv_ = open_csv(
      run_dir / "diagnostics.csv",
      std::vector<std::string>{"t [s]", "dt [s]", "kinetic_energy [J/m]", "fluid_volume [m^2]",
                               "max_speed [m/s]", "particles [-]", "removed [-]",
                               "surface_velocity_rms [m/s]", "surface_pressure_rms [-]",
                               "surface_particles [-]", "detached [-]", "surface_level_rms [m]",
                               "ppe_iterations [-]", "ppe_residual [-]", "ppe_solve_time [s]"});
  // The reference depth of the pressure noise: the preset's, or the fluid's height span.
  const double d = spec.surface_viscosity.reference_depth > 0.0 ? spec.surface_viscosity.reference_depth
                                                                : solver::fluid_height(spec);
  noise_settings_.reference_depth = d;
  noise_settings_.pressure_on_first_interior_layer = spec.solver.scheme == solver::SchemeKind::Isph;

  if (sim.paddle())
    paddle_csv_ = open_csv(
        run_dir / "paddle.csv", std::vector<std::string>{"t [s]", "displacement [m]", "eta_at_paddle [m]"});
  if (sim.paddle()) breaking_ = std::make_unique<solver::BreakingDetector>(solver::still_water_level(spec));
  for (std::size_t k = 0; k < sim.probes().size(); ++k) {
    bool gate = false;
    for (const solver::ProbeSpec& ps : spec.probes)
      gate = gate || (ps.name == sim.probes()[k]->name() && ps.type == solver::ProbeType::OvertoppingGate);
    if (!gate) continue;
    const auto columns = sim.probes()[k]->columns();
    std::size_t c = 0;
    while (c < columns.size() && columns[c].name != "volume") ++c;
    if (c == columns.size()) continue;
    gate_probes_.push_back(k);
    gate_columns_.push_back(c);
    gate_records_.push_back({sim.probes()[k]->name(), {}, {}});
  }
  reflection_ = spec.reflection;
  wave_depth_ = reflection_.depth > 0.0 ? reflection_.depth : spec.waves.depth;
  wave_period_ = sim.paddle() ? sim.paddle()->period() : 0.0;
  gravity_ = spec.gravity.norm();
  for (const std::string& name : reflection_.gauges)
    for (std::size_t k = 0; k < sim.probes().size(); ++k)
      if (sim.probes()[k]->name() == name)
        for (const solver::ProbeSpec& ps : spec.probes)
          if (ps.name == name) {
            reflection_probes_.push_back(k);
            coastal::GaugeRecord r;
            r.x = ps.x;
            reflection_records_.push_back(r);
          }
  // The toe gauge: the wave gauge nearest the structure's toe on its seaward side.
  if (spec.structure) {
    double best = -1e300;
    for (std::size_t k = 0; k < sim.probes().size(); ++k)
      for (const solver::ProbeSpec& ps : spec.probes)
        if (ps.name == sim.probes()[k]->name() && ps.type == solver::ProbeType::WaveGauge &&
            ps.x <= spec.structure->toe_x && ps.x > best) {
          best = ps.x;
          toe_probe_ = k;
          toe_gauge_ = ps.name;
        }
  }
  has_paddle_ = sim.paddle() != nullptr;
  if (resume) restore_accumulators(*resume);
}

namespace {

std::optional<double> mean_between(const std::vector<double>& t, const std::vector<double>& v, double from, double to) {
  double sum = 0.0;
  long n = 0;
  for (std::size_t i = 0; i < t.size() && i < v.size(); ++i)
    if (t[i] >= from && t[i] <= to) {
      sum += v[i];
      ++n;
    }
  if (n == 0) return std::nullopt;
  return sum / static_cast<double>(n);
}

}  // namespace

std::optional<double> RunRecorder::toe_mean_level(double from, double to) const {
  if (!toe_probe_) return std::nullopt;
  return mean_between(toe_record_.t, toe_record_.eta, from, to);
}

std::optional<double> RunRecorder::paddle_mean_position(double from, double to) const {
  if (!has_paddle_) return std::nullopt;
  return mean_between(paddle_t_, paddle_x_, from, to);
}

void RunRecorder::save_state(solver::StateWriter& w) const {
  w.put_tag("RECD");
  std::vector<std::int64_t> lengths;
  for (const auto& csv : probe_csvs_) lengths.push_back(csv->bytes());
  lengths.push_back(diagnostics_csv_->bytes());
  if (paddle_csv_) lengths.push_back(paddle_csv_->bytes());
  w.put_vector(lengths);
  for (const Average* a : {&velocity_noise_, &pressure_noise_, &detached_, &level_rms_, &kinetic_energy_}) w.put(*a);
  w.put(window_end_);
  w.put(initial_volume_);
  w.put(last_volume_);
  w.put(initial_particles_);
  w.put(last_particles_);
  w.put(max_speed_in_window_);
  w.put(end_time_);
  w.put<std::uint64_t>(reflection_records_.size());
  for (const coastal::GaugeRecord& r : reflection_records_) {
    w.put_vector(r.t);
    w.put_vector(r.eta);
  }
  w.put<std::uint64_t>(gate_records_.size());
  for (const GateRecord& g : gate_records_) {
    w.put_vector(g.t);
    w.put_vector(g.volume);
  }
  w.put(breaking_ != nullptr);
  if (breaking_) breaking_->save_state(w);
  w.put_tag("TOEP");
  w.put_vector(toe_record_.t);
  w.put_vector(toe_record_.eta);
  w.put_vector(paddle_t_);
  w.put_vector(paddle_x_);
}

void RunRecorder::restore_accumulators(solver::StateReader& r) {
  for (Average* a : {&velocity_noise_, &pressure_noise_, &detached_, &level_rms_, &kinetic_energy_}) r.get(*a);
  r.get(window_end_);
  r.get(initial_volume_);
  r.get(last_volume_);
  r.get(initial_particles_);
  r.get(last_particles_);
  r.get(max_speed_in_window_);
  r.get(end_time_);
  if (r.get<std::uint64_t>() != reflection_records_.size()) r.fail("another number of reflection gauges");
  for (coastal::GaugeRecord& g : reflection_records_) {
    r.get_vector(g.t);
    r.get_vector(g.eta);
  }
  if (r.get<std::uint64_t>() != gate_records_.size()) r.fail("another number of overtopping gates");
  for (GateRecord& g : gate_records_) {
    r.get_vector(g.t);
    r.get_vector(g.volume);
  }
  if (r.get<bool>() != (breaking_ != nullptr)) r.fail("a breaking detector where the case has none");
  if (breaking_) breaking_->restore_state(r);
  r.expect_tag("TOEP", "toe level and paddle series");
  r.get_vector(toe_record_.t);
  r.get_vector(toe_record_.eta);
  r.get_vector(paddle_t_);
  r.get_vector(paddle_x_);
}

std::vector<solver::ProbeReading> RunRecorder::record(solver::Simulation& sim, const solver::StepReport& last) {
  const double t = sim.state().time;
  std::vector<solver::ProbeReading> readings;
  const auto rows = sim.sample_probes();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::vector<double> values{t};
    values.insert(values.end(), rows[k].begin(), rows[k].end());
    probe_csvs_[k]->row(values);
    const auto columns = sim.probes()[k]->columns();
    for (std::size_t c = 0; c < columns.size() && c < rows[k].size(); ++c)
      readings.push_back({sim.probes()[k]->name(), columns[c].name, columns[c].unit, rows[k][c]});
  }

  for (std::size_t g = 0; g < reflection_probes_.size(); ++g) {
    const auto& row = rows[reflection_probes_[g]];
    if (!row.empty() && t >= reflection_.from_t) {
      reflection_records_[g].t.push_back(t);
      reflection_records_[g].eta.push_back(row[0]);
    }
  }
  for (std::size_t g = 0; g < gate_probes_.size(); ++g) {
    const auto& row = rows[gate_probes_[g]];
    if (gate_columns_[g] < row.size()) {
      gate_records_[g].t.push_back(t);
      gate_records_[g].volume.push_back(row[gate_columns_[g]]);
    }
  }
  if (toe_probe_ && !rows[*toe_probe_].empty()) {
    toe_record_.t.push_back(t);
    toe_record_.eta.push_back(rows[*toe_probe_][0]);
  }
  if (has_paddle_) {
    paddle_t_.push_back(t);
    paddle_x_.push_back(sim.paddle_displacement());
  }
  end_time_ = t;
  if (breaking_) breaking_->observe(sim.state(), sim.context());
  if (paddle_csv_) paddle_csv_->row({t, sim.paddle_displacement(), sim.paddle_gauge_elevation()});

  const solver::FlowDiagnostics d = sim.diagnostics();
  const solver::NoiseMetrics noise = solver::measure_noise(sim.state(), sim.context(), noise_settings_);
  diagnostics_csv_->row({t, d.dt, d.kinetic_energy, d.fluid_volume, d.max_speed,
                         static_cast<double>(d.fluid_particles), static_cast<double>(d.removed),
                         noise.surface_velocity_rms, noise.surface_pressure_rms,
                         static_cast<double>(noise.surface_particles), static_cast<double>(noise.detached),
                         noise.surface_level_rms, static_cast<double>(last.iterations), last.residual,
                         last.solve_seconds});

  if (initial_volume_ < 0.0) {
    initial_volume_ = d.fluid_volume;
    initial_particles_ = d.fluid_particles;
  }
  last_volume_ = d.fluid_volume;
  last_particles_ = d.fluid_particles;
  if (t >= window_start_) {
    velocity_noise_.add(noise.surface_velocity_rms);
    pressure_noise_.add(noise.surface_pressure_rms);
    detached_.add(static_cast<double>(noise.detached));
    level_rms_.add(noise.surface_level_rms);
    kinetic_energy_.add(d.kinetic_energy);
    max_speed_in_window_ = std::max(max_speed_in_window_, d.max_speed);
    window_end_ = t;
  }
  return readings;
}

std::optional<coastal::ReflectionReport> RunRecorder::reflection_report() const {
  if (reflection_records_.size() != 3 || !(wave_period_ > 0.0)) return std::nullopt;
  // The longest whole number of wave periods in the window, so a regular wave falls on one bin.
  // Records start at the first output instant at or past from_t.
  double t0 = reflection_.from_t;
  for (const coastal::GaugeRecord& r : reflection_records_)
    if (!r.t.empty()) t0 = std::max(t0, r.t.front());
  const double periods = std::floor((end_time_ - t0) / wave_period_);
  const double t1 = t0 + std::max(periods, 1.0) * wave_period_;
  return coastal::separate_incident_reflected(reflection_records_, wave_depth_, gravity_, t0, t1,
                                              0.5 / wave_period_, 3.0 / wave_period_);
}

nlohmann::json RunRecorder::metrics() const {
  nlohmann::json m;
  m["noise_window_s"] = {window_start_, window_end_};
  m["noise_samples"] = velocity_noise_.count;
  m["surface_velocity_rms_mean"] = velocity_noise_.mean();
  m["surface_pressure_rms_mean"] = pressure_noise_.mean();
  m["detached_mean"] = detached_.mean();
  m["surface_level_rms_mean"] = level_rms_.mean();
  m["kinetic_energy_mean"] = kinetic_energy_.mean();
  m["max_speed_in_window"] = max_speed_in_window_;
  m["fluid_volume_change"] = initial_volume_ > 0.0 ? last_volume_ / initial_volume_ - 1.0 : 0.0;
  m["fluid_particles_initial"] = initial_particles_;
  m["fluid_particles_final"] = last_particles_;
  if (breaking_) {
    const solver::BreakingRecord& b = breaking_->record();
    nlohmann::json j;
    j["criterion"] = "crest particle u_x >= sqrt(g D), D the local water column";
    j["detected"] = b.detected;
    if (b.detected) {
      j["t_s"] = b.t;
      j["x_m"] = b.x;
      j["depth_m"] = b.depth;
      j["speed_m_per_s"] = b.speed;
      j["celerity_m_per_s"] = b.celerity;
    }
    m["breaking"] = j;
  }
  if (const std::optional<coastal::ReflectionReport> reflection = reflection_report()) {
    const coastal::ReflectionReport& r = *reflection;
    nlohmann::json j;
    j["method"] = "Mansard & Funke (1980), three gauges";
    j["gauges"] = reflection_.gauges;
    j["ok"] = r.ok;
    j["window_s"] = {r.window_start, r.window_end};
    j["incident_hm0_m"] = r.incident_hm0;
    j["reflected_hm0_m"] = r.reflected_hm0;
    j["incident_height_m"] = r.incident_height;
    j["reflected_height_m"] = r.reflected_height;
    j["reflection_coefficient"] = r.reflection_coefficient;
    j["incident_peak_period_s"] = r.peak_period;
    j["incident_tp_smoothed_s"] = r.incident_tp;
    j["incident_tm10_s"] = r.incident_tm10;
    j["incident_tm02_s"] = r.incident_tm02;
    j["depth_m"] = wave_depth_;
    m["reflection"] = j;
  }
  return m;
}

}  // namespace overtop::app
