#pragma once
// Particle output for ParaView: one VTK XML PolyData file (.vtp) per output instant and a .pvd
// collection that carries each file's physical time, so ParaView's time axis is in seconds.
#include <filesystem>
#include <vector>

#include "solver/snapshot.h"

namespace overtop::app {

/// Writes `vtk/particles_000000.vtp`, `..._000001.vtp`, ... and `particles.pvd` in a run folder.
///
/// Each .vtp holds Points (x, y, 0), one vertex cell per particle and the point arrays
/// velocity (3 components), pressure, density (= ρ0 (1 + density_error)), kind (UInt8), id
/// (Int32) and every other non-empty Snapshot field under its preset name (Speed as "speed").
/// Data are raw binary appended (little-endian, UInt64 block headers), which ParaView reads
/// fastest. The .pvd is rewritten (atomically) after every write(), so an interrupted run's
/// collection lists every file written. I/O failures throw std::runtime_error naming the path.
class VtkSeriesWriter {
 public:
  /// Creates `run_dir/vtk/`. A resumed run passes the times of the files its earlier part wrote:
  /// numbering goes on after them and the collection lists them first.
  explicit VtkSeriesWriter(std::filesystem::path run_dir, std::vector<double> earlier_times = {});

  /// Writes the next .vtp file and updates particles.pvd.
  void write(const solver::Snapshot& snapshot);
  /// Rewrites particles.pvd with every file written so far. Idempotent.
  void finish();

  /// Number of .vtp files written.
  int files_written() const { return static_cast<int>(times_.size()); }

 private:
  void write_collection() const;

  std::filesystem::path run_dir_;
  std::vector<double> times_;  // s, physical time of each file, in write order
};

}  // namespace overtop::app
