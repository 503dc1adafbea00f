#pragma once
// What a run writes at each output instant besides frames: one CSV per probe
// (probes/<name>.csv) and diagnostics.csv, plus the time averages of the noise metrics over
// the window the preset states, for summary.json.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/io/csv_writer.h"
#include "app/report/overtopping_report.h"
#include "solver/state_archive.h"
#include "solver/probes/noise_diagnostics.h"
#include "coastal/reflection_analysis.h"
#include "solver/probes/wave_breaking.h"
#include "solver/simulation.h"

namespace overtop::app {

class RunRecorder {
 public:
  /// With `resume`, continues the CSVs and averages that save_state wrote into it (a resumed
  /// run) instead of starting them; throws RestartError or the CSV's error when they do not fit.
  RunRecorder(const std::filesystem::path& run_dir, const solver::Simulation& sim,
              solver::StateReader* resume = nullptr);
  /// The CSVs' lengths and everything record() has accumulated, for a restart file.
  void save_state(solver::StateWriter& w) const;
  // One row in every CSV, stamped with the simulation's own time. Also returns the probe
  // read-outs for the overlay.
  std::vector<solver::ProbeReading> record(solver::Simulation& sim, const solver::StepReport& last);
  // Averages over the noise window and end-of-run numbers, for summary.json "metrics"; with
  // reflection_analysis gauges also "reflection" (Mansard & Funke incident/reflected heights).
  nlohmann::json metrics() const;
  // The Mansard & Funke separation over the reflection window (with its incident spectrum), when
  // the preset names three gauges and a wavemaker with a period; what metrics()'s "reflection" says.
  std::optional<coastal::ReflectionReport> reflection_report() const;
  // Each overtopping_gate's cumulative volume at every output instant, for the overtopping report.
  const std::vector<GateRecord>& gate_records() const { return gate_records_; }
  /// Issue 25: the mean elevation at the toe gauge (the wave gauge nearest the structure's toe on
  /// its seaward side; nullopt without one) and the paddle's mean displacement from rest (nullopt
  /// without a paddle), over the output instants in [from, to] (s).
  std::optional<double> toe_mean_level(double from, double to) const;
  std::optional<double> paddle_mean_position(double from, double to) const;
  /// The toe gauge's record at the output instants (nullptr without one).
  const coastal::GaugeRecord* toe_record() const { return toe_probe_ ? &toe_record_ : nullptr; }
  /// The toe gauge's name ("" without one).
  const std::string& toe_gauge() const { return toe_gauge_; }

 private:
  struct Average {
    double sum = 0.0;
    int count = 0;
    void add(double v) { sum += v; ++count; }
    double mean() const { return count ? sum / count : 0.0; }
  };
  void restore_accumulators(solver::StateReader& r);
  std::vector<std::unique_ptr<CsvWriter>> probe_csvs_;
  std::unique_ptr<CsvWriter> diagnostics_csv_;
  solver::NoiseSettings noise_settings_;
  double window_start_;
  double window_end_ = 0.0;
  Average velocity_noise_, pressure_noise_, detached_, level_rms_, kinetic_energy_;
  double initial_volume_ = -1.0, last_volume_ = 0.0;
  std::size_t initial_particles_ = 0, last_particles_ = 0;
  double max_speed_in_window_ = 0.0;

  // Wavemaker: paddle.csv, and the records of the Mansard & Funke gauges (solver::ReflectionAnalysisSpec).
  std::unique_ptr<CsvWriter> paddle_csv_;
  std::vector<std::size_t> reflection_probes_;  // indices into the simulation's probes
  std::vector<coastal::GaugeRecord> reflection_records_;
  solver::ReflectionAnalysisSpec reflection_;
  std::unique_ptr<solver::BreakingDetector> breaking_;  // cases with a wavemaker
  // Overtopping gates: index into the simulation's probes, column of `volume`, and the series.
  std::vector<std::size_t> gate_probes_, gate_columns_;
  std::vector<GateRecord> gate_records_;
  double wave_depth_ = 0.0, wave_period_ = 0.0, gravity_ = 9.81, end_time_ = 0.0;
  // Issue 25: the toe gauge's and the paddle's series at the output instants.
  std::string toe_gauge_;
  std::optional<std::size_t> toe_probe_;
  coastal::GaugeRecord toe_record_;
  std::vector<double> paddle_t_, paddle_x_;
  bool has_paddle_ = false;
};

}  // namespace overtop::app
