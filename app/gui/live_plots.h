#pragma once
// The history behind the GUI's live plots: per member, the surface-noise metrics, the kinetic
// energy and every probe read-out at each output instant shown. A restart's first frame starts
// a new history, since its probes (and member count) may differ from the old case's.
#include <cstdint>
#include <string>
#include <vector>

#include "app/gui/solver.h"

namespace overtop::app {

/// One plotted quantity over the output instants shown, oldest first.
struct PlotSeries {
  std::string label;  // with its unit, e.g. "kinetic energy [J/m]"
  std::vector<float> values;
  std::string probe, column, unit;  // a probe's series: its name, CSV column and unit; else empty
  void add(double value);
};

class LivePlots {
 public:
  /// Appends the frame's samples, starting over when it belongs to another restart.
  void add(const GuiFrame& frame);
  /// Per member (the split view has two), the same series in the same order.
  const std::vector<std::vector<PlotSeries>>& members() const { return members_; }
  /// The simulated time of each sample (s), as many as every series has.
  const PlotSeries& times() const { return times_; }

 private:
  void start(const GuiFrame& frame);

  std::uint64_t generation_ = 0;
  std::vector<std::vector<PlotSeries>> members_;
  PlotSeries times_{"time [s]", {}, {}, {}, {}};
};

}  // namespace overtop::app
