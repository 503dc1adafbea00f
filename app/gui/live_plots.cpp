#include "app/gui/live_plots.h"

namespace overtop::app {

namespace {

// Samples kept per series, so that a long session does not grow without bound; dropping the
// older half when full keeps the erase rare.
constexpr std::size_t kHistory = 4000;

// The fixed series come first, in this order; the probes' follow.
constexpr std::size_t kFixedSeries = 5;

}  // namespace

void PlotSeries::add(double value) {
  if (values.size() >= kHistory) values.erase(values.begin(), values.begin() + kHistory / 2);
  values.push_back(static_cast<float>(value));
}

void LivePlots::start(const GuiFrame& frame) {
  generation_ = frame.generation;
  members_.assign(frame.snapshots.size(), {});
  times_.values.clear();
  for (std::size_t k = 0; k < frame.snapshots.size(); ++k) {
    auto& p = members_[k];
    for (const char* label : {"surface velocity RMS [m/s]", "surface pressure RMS [-]", "detached particles [-]",
                              "surface level RMS [m]", "kinetic energy [J/m]"})
      p.push_back({label, {}, {}, {}, {}});
    for (const auto& r : frame.snapshots[k]->probes)
      p.push_back({r.name + ": " + r.label + " [" + r.unit + "]", {}, r.name, r.label, r.unit});
  }
}

void LivePlots::add(const GuiFrame& frame) {
  if (frame.generation != generation_ || members_.size() != frame.snapshots.size()) start(frame);
  if (!frame.snapshots.empty()) times_.add(frame.snapshots[0]->time);
  for (std::size_t k = 0; k < frame.samples.size(); ++k) {
    const GuiSample& s = frame.samples[k];
    auto& p = members_[k];
    p[0].add(s.noise.surface_velocity_rms);
    p[1].add(s.noise.surface_pressure_rms);
    p[2].add(static_cast<double>(s.noise.detached));
    p[3].add(s.noise.surface_level_rms);
    p[4].add(s.kinetic_energy);
    const auto& probes = frame.snapshots[k]->probes;
    for (std::size_t i = 0; i < probes.size() && kFixedSeries + i < p.size(); ++i) p[kFixedSeries + i].add(probes[i].value);
  }
}

}  // namespace overtop::app
