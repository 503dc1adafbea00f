#pragma once
// The preset's inputs to the empirical overtopping formulas (`overtopping_formulas` block):
// values no formula gives, so the preset states them and where they were read.
#include <optional>
#include <string>

namespace overtop::app {

class JsonObject;

/// Weggel's (1976) Q*0 and α (`overtopping_formulas.weggel`). Q*0 has no formula (SPM 1984
/// figs 7-24..7-34, not public): without it the report gives no Weggel q. α defaults to ACES's
/// approximation from the slope, α = 0.06 − 0.0143 ln(sin θ).
struct WeggelFormulaSpec {
  std::optional<double> q0_star;
  std::optional<double> alpha;
  std::string source;  ///< where the preset's Q*0 and α were read
};

struct OvertoppingFormulasSpec {
  WeggelFormulaSpec weggel;
};

/// Reads `overtopping_formulas` from the preset's root (absent: nothing given).
void read_overtopping_formulas(JsonObject root, OvertoppingFormulasSpec& spec);

}  // namespace overtop::app
