#pragma once
// The flume's return pump (ReturnPumpSpec): holds the still water level while a structure
// overtops by putting the water collected behind it back in front of the paddle, as the pump of
// a laboratory flume does. Moved particles keep their mass; each lands one spacing above the
// local free surface (WaveGauge's kernel-sum surface) with the velocity and density of the water
// under it, so that it joins the surface without a jump in pressure. The overtopping gates keep
// the volume they had credited (OvertoppingGate::returned), so q is measured as before.
#include <cstdint>
#include <vector>

#include "particles.h"
#include "sph_context.h"
#include "spec.h"
#include "state_archive.h"

namespace overtop::solver {

class ReturnPump {
 public:
  /// `gate_x`: where overtopping is counted (the first gate's x; without one, the crest's
  /// landward edge).
  ReturnPump(const CaseSpec& spec, const SphContext& ctx, Real gate_x);

  /// Moves what the basin holds onto the return zone, at most one particle per slot per call,
  /// in particle-id order (so the result does not depend on storage order or threads). Returns
  /// the ids moved.
  std::vector<Index> run(Particles& p, const SphContext& ctx);

  /// Volume returned so far (m³ per m of width, Σ m/ρ at the moment each was taken).
  Real returned_volume() const { return returned_volume_; }
  std::int64_t returned_particles() const { return returned_particles_; }
  Real zone_from() const { return x_from_; }
  Real zone_to() const { return x_to_; }

  void save_state(StateWriter& w) const;
  void restore_state(StateReader& r);

 private:
  Real x_from_ = 0.0, x_to_ = 0.0;
  Real collect_x_ = 0.0, collect_below_ = 0.0;  // the basin: x > collect_x_, y < collect_below_
  Real floor_ = 0.0;                            // below any water of the return zone
  Real dr0_ = 0.0;
  int slots_ = 1;
  std::int64_t next_slot_ = 0;
  Real returned_volume_ = 0.0;
  std::int64_t returned_particles_ = 0;
};

}  // namespace overtop::solver
