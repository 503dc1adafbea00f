#include "probe.h"

#include "dam_break_front.h"
#include "pressure_probe.h"
#include "wave_gauge.h"

namespace overtop::solver {

std::unique_ptr<Probe> make_probe(const ProbeSpec& spec, const CaseSpec& c) {
  switch (spec.type) {
    case ProbeType::SurgeFront:
      return std::make_unique<DamBreakFront>(spec.name, spec.position, spec.direction);
    case ProbeType::Pressure:
      return std::make_unique<PressureProbe>(spec.name, spec.position);
    case ProbeType::WaveGauge:
      return std::make_unique<WaveGauge>(spec.name, spec.x, still_water_level(c));
    case ProbeType::OvertoppingGate:
    case ProbeType::Runup:
      break;
  }
  return nullptr;  // not built yet: the preset check refuses these types
}

}  // namespace overtop::solver
