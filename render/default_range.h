#pragma once
// Default colour range of each field from the case's physical scales, fixed for the whole run.
// Never from the first frame: at t = 0 speeds and viscosities are all zero (DESIGN §3).
#include "render/render_spec.h"
#include "solver/snapshot.h"

namespace overtop::render {

/// The scales a case gives before it runs. SI units.
struct PhysicalScales {
  double rho0 = 1000.0;  ///< reference density, kg/m³
  double g = 9.81;       ///< gravity magnitude, m/s²
  double height = 1.0;   ///< H: water depth or dam-break column height, m
  double nu_s = 0.0;     ///< surface viscosity ν_S, m²/s (0 when off)
  double nu_w = 1.0e-6;  ///< water viscosity ν_w, m²/s
  double dr0 = 0.01;     ///< particle spacing, m
};

/// Range for `field`; see default_range.cpp for each choice and why.
ValueRange default_range(solver::Field field, const PhysicalScales& scales);

}  // namespace overtop::render
