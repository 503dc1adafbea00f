#pragma once
// Probe read-outs as the overlay prints them: one item per probe, its name first, then each
// column as a symbol, value and unit ("toe: η = 0.0123 m", "gate: V = 1.2e-04 m³/m, q = …").
// A snapshot carries one reading per probe column, in probe order.
#include <string>
#include <vector>

#include "solver/snapshot.h"

namespace overtop::render {

/// Units as typeset: "m^2/s" and "m2/s" → "m²/s", "m3/m" → "m³/m".
std::string typeset_unit(std::string unit);
/// The symbol a probe column is printed with: "eta" → "η", "volume" → "V", "discharge" → "q";
/// a label that is no known column name is kept as it is.
std::string column_symbol(const std::string& column);
/// column_symbol() as written after the probe's name: without the name when the symbol starts
/// with it (probe "front", column "front_x": "x", so "front: x", not "front: front x").
std::string column_symbol(const std::string& probe, const std::string& column);
/// One item per probe (readings of consecutive equal names grouped), e.g. "g1: η = 0.0123 m".
/// surface_y is left out beside eta: it is eta plus the still level, no news on a frame.
std::vector<std::string> probe_readouts(const std::vector<solver::ProbeReading>& readings);

}  // namespace overtop::render
