#pragma once
// Overtopping gate (DESIGN §2 Measurements): the fluid volume per unit width (m³/m) that has
// crossed a vertical line x = x_gate landward (+x), net and cumulative since t = 0. It watches
// every step, not only the output instants, and follows particles by id (the cell sort reorders
// them every step), so a particle that goes over and comes back counts zero and one that leaves
// the domain through an open side after crossing still counts.
#include <vector>

#include "probe.h"

namespace overtop::solver {

class OvertoppingGate final : public Probe {
 public:
  OvertoppingGate(std::string name, Real x);
  /// `volume [m3/m]` cumulative, `discharge [m2/s]` mean over the last output interval.
  std::vector<ProbeColumn> columns() const override;
  void observe(const State& state) override;
  std::vector<Real> sample(const State& state, const SphContext& ctx) override;

  /// Net volume (m³ per m of width) that has crossed landward, summed in particle-id order so
  /// that the result does not depend on the thread count or on the particles' storage order.
  Real volume() const;
  Real x() const { return x_; }
  /// The return pump (ReturnPump) has moved these particles seaward: the volume they brought
  /// stays counted, and each is followed from now on as a particle that starts seaward.
  void returned(const std::vector<Index>& ids);

  void save_state(StateWriter& w) const override;
  void restore_state(StateReader& r) override;

 private:
  Real x_;
  // By particle id. side_: -1 not seen yet (walls, or before the first observe), 0 seaward,
  // 1 landward. credited_: the volume this particle adds to the total now: m/ρ taken when it
  // crossed landward (or minus m/ρ when a particle that started landward went seaward), so the
  // crossing back takes away exactly what the crossing brought.
  std::vector<signed char> side_;
  std::vector<signed char> start_side_;
  std::vector<Real> credited_;
  std::vector<Real> banked_;  // by id: volume credited before the pump moved the particle back
  Real last_time_ = 0.0;
  Real last_volume_ = 0.0;
};

}  // namespace overtop::solver
