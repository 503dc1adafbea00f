#pragma once
// Measured data a probe's compare chart draws beside the runs: a preset's probe may name a CSV
// (copied into the project with its source) and the two columns to plot, with the scales that
// turn them into the probe's own units (Martin & Moyce give T = t·sqrt(2g/a) and Z/a; the
// surge_front probe writes t [s] and front_x [m]).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/preset/json_reader.h"

namespace overtop::app {

struct ProbeReference {
  std::string probe;                 // the probe's name
  std::filesystem::path file;        // resolved against the preset's folder
  std::string time_column, value_column;
  double time_scale = 1.0, value_scale = 1.0;  // probe units per reference unit
  std::string label;                 // legend entry, e.g. "Martin & Moyce (1952)"
  std::vector<double> times, values; // read and scaled at load time
};

/// Reads a probe's `reference` object. A missing file, a missing column or a non-positive scale
/// is a problem at that key (and gives nothing), so a bad reference fails `check`, not the chart
/// at the end of a long compare.
std::optional<ProbeReference> read_probe_reference(JsonObject obj, const std::string& probe,
                                                   const std::filesystem::path& preset_dir);

}  // namespace overtop::app
