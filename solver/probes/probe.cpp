#include "probe.h"

#include "dam_break_front.h"
#include "pressure_probe.h"

namespace overtop::solver {

std::unique_ptr<Probe> make_probe(const ProbeSpec& spec, const CaseSpec&) {
  switch (spec.type) {
    case ProbeType::SurgeFront:
      return std::make_unique<DamBreakFront>(spec.name, spec.position, spec.direction);
    case ProbeType::Pressure:
      return std::make_unique<PressureProbe>(spec.name, spec.position);
    case ProbeType::WaveGauge:
    case ProbeType::OvertoppingGate:
    case ProbeType::Runup:
      break;
  }
  return nullptr;  // not built yet: the preset check refuses these types
}

}  // namespace overtop::solver
