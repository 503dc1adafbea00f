#pragma once
// Breaking onset by the kinematic criterion: a wave breaks where the water at its crest moves
// forward as fast as the crest itself, u_x ≥ c. The crest speed is taken as the long-wave
// celerity of the local total depth, c = sqrt(g D) (for a solitary wave c = sqrt(g (h + H)),
// exactly D at the crest), with D the height of the water column under the particle. Read at
// output instants; the first instant that meets it is the breaking point the run reports.
#include "solver/sph_context.h"
#include "solver/state.h"
#include "solver/state_archive.h"

namespace overtop::solver {

struct BreakingRecord {
  bool detected = false;
  Real t = 0.0;         // s
  Real x = 0.0;         // m, the crest particle's abscissa
  Real depth = 0.0;     // m, still depth there (still level − bed under the column)
  Real speed = 0.0;     // m/s, the particle's u_x
  Real celerity = 0.0;  // m/s, sqrt(g D)
};

class BreakingDetector {
 public:
  explicit BreakingDetector(Real still_level) : still_level_(still_level) {}
  /// Checks the state once; keeps the first detection.
  void observe(const State& state, const SphContext& ctx);
  const BreakingRecord& record() const { return record_; }
  void save_state(StateWriter& w) const { w.put(record_); }
  void restore_state(StateReader& r) { r.get(record_); }

 private:
  Real still_level_;
  BreakingRecord record_;
};

}  // namespace overtop::solver
