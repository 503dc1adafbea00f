#include "snapshot.h"

namespace overtop::solver {

const char* field_name(Field f) {
  switch (f) {
    case Field::Pressure: return "pressure";
    case Field::Speed: return "velocity";
    case Field::DensityError: return "density_error";
    case Field::EffectiveViscosity: return "effective_viscosity";
    case Field::TurbulentViscosity: return "turbulent_viscosity";
    case Field::SurfaceViscosity: return "surface_viscosity";
    case Field::Ksps: return "k_sps";
    case Field::SurfaceFlag: return "surface_flag";
    case Field::Vorticity: return "vorticity";
    case Field::KernelSum: return "kernel_sum";
    case Field::Count: break;
  }
  return "?";
}

const char* field_unit(Field f) {
  switch (f) {
    case Field::Pressure: return "Pa";
    case Field::Speed: return "m/s";
    case Field::DensityError: return "-";
    case Field::EffectiveViscosity:
    case Field::TurbulentViscosity:
    case Field::SurfaceViscosity: return "m^2/s";
    case Field::Ksps: return "m^2/s^2";
    case Field::SurfaceFlag: return "-";
    case Field::Vorticity: return "1/s";
    case Field::KernelSum: return "-";
    case Field::Count: break;
  }
  return "";
}

void Snapshot::resize(std::size_t n) {
  x.resize(n);
  y.resize(n);
  vx.resize(n);
  vy.resize(n);
  id.resize(n);
  kind.resize(n);
  for (auto& f : fields) f.resize(n);
}

}  // namespace overtop::solver
