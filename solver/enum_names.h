#pragma once
// Each enum's one spelling: the preset's word for it (`name`) and, where people read it on a
// frame or a panel, its label. The preset loader, summary.json, the overlay, the GUI and its
// script parser all read these tables, so a value is spelled in one place.
#include <array>
#include <optional>
#include <string_view>

#include "spec.h"

namespace overtop::solver {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
  std::string_view label = {};
};

inline constexpr std::array kSchemeNames{EnumName<SchemeKind>{SchemeKind::Wcsph, "wcsph", "WCSPH"},
                                         EnumName<SchemeKind>{SchemeKind::Isph, "isph", "ISPH"}};
inline constexpr std::array kKernelNames{EnumName<KernelKind>{KernelKind::WendlandC2, "wendland_c2"},
                                         EnumName<KernelKind>{KernelKind::CubicSpline, "cubic_spline"}};
inline constexpr std::array kIntegratorNames{EnumName<IntegratorKind>{IntegratorKind::Symplectic, "symplectic"},
                                             EnumName<IntegratorKind>{IntegratorKind::Verlet, "verlet"}};
inline constexpr std::array kViscosityNames{EnumName<ViscosityModel>{ViscosityModel::LaminarSps, "laminar_sps"},
                                            EnumName<ViscosityModel>{ViscosityModel::Artificial, "artificial"}};
inline constexpr std::array kPpeSourceNames{
    EnumName<PpeSource>{PpeSource::DivergenceFree, "divergence_free"},
    EnumName<PpeSource>{PpeSource::DensityInvariant, "density_invariant"},
    EnumName<PpeSource>{PpeSource::Mixed, "mixed"}};
inline constexpr std::array kPreconditionerNames{
    EnumName<PpePreconditioner>{PpePreconditioner::IncompleteLut, "incomplete_lut"},
    EnumName<PpePreconditioner>{PpePreconditioner::Diagonal, "diagonal"}};
inline constexpr std::array kFreeSurfacePressureNames{
    EnumName<FreeSurfacePressure>{FreeSurfacePressure::Extrapolated, "extrapolated"},
    EnumName<FreeSurfacePressure>{FreeSurfacePressure::AtParticle, "particle"}};
inline constexpr std::array kTurbulenceNames{EnumName<TurbulenceModel>{TurbulenceModel::Sps, "sps"},
                                             EnumName<TurbulenceModel>{TurbulenceModel::None, "none"}};
inline constexpr std::array kWallDampingNames{EnumName<WallDamping>{WallDamping::None, "none"},
                                              EnumName<WallDamping>{WallDamping::VanDriest, "van_driest"}};
inline constexpr std::array kSurfaceCriterionNames{
    EnumName<SurfaceCriterion>{SurfaceCriterion::KernelSum, "kernel_sum"},
    EnumName<SurfaceCriterion>{SurfaceCriterion::PositionDivergence, "position_divergence"}};
inline constexpr std::array kWaveTypeNames{
    EnumName<WaveType>{WaveType::None, "none"}, EnumName<WaveType>{WaveType::Regular, "regular"},
    EnumName<WaveType>{WaveType::Solitary, "solitary"}, EnumName<WaveType>{WaveType::Jonswap, "jonswap"},
    EnumName<WaveType>{WaveType::File, "file"}};
inline constexpr std::array kProbeTypeNames{
    EnumName<ProbeType>{ProbeType::SurgeFront, "surge_front"}, EnumName<ProbeType>{ProbeType::Pressure, "pressure"},
    EnumName<ProbeType>{ProbeType::WaveGauge, "wave_gauge"},
    EnumName<ProbeType>{ProbeType::OvertoppingGate, "overtopping_gate"},
    EnumName<ProbeType>{ProbeType::Runup, "runup"}};
inline constexpr std::array kStructureNames{EnumName<StructureKind>{StructureKind::VerticalWall, "vertical"},
                                            EnumName<StructureKind>{StructureKind::SlopingWall, "sloping"}};

/// The entry of `value` in `table` (the first one when a table misses it, which a test rules out).
template <class E, std::size_t N>
constexpr const EnumName<E>& entry_of(const std::array<EnumName<E>, N>& table, E value) {
  for (const EnumName<E>& e : table)
    if (e.value == value) return e;
  return table[0];
}
template <class E, std::size_t N>
constexpr std::string_view name_of(const std::array<EnumName<E>, N>& table, E value) {
  return entry_of(table, value).name;
}
template <class E, std::size_t N>
constexpr std::string_view label_of(const std::array<EnumName<E>, N>& table, E value) {
  const EnumName<E>& e = entry_of(table, value);
  return e.label.empty() ? e.name : e.label;
}
/// The value whose preset word is `name`, or none.
template <class E, std::size_t N>
constexpr std::optional<E> value_of(const std::array<EnumName<E>, N>& table, std::string_view name) {
  for (const EnumName<E>& e : table)
    if (e.name == name) return e.value;
  return std::nullopt;
}

}  // namespace overtop::solver
