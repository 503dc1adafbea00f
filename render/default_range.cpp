#include "render/default_range.h"

#include <algorithm>
#include <cmath>

namespace overtop::render {

namespace {

// Top of the shared log range of the viscosity fields (ν_E, ν_T, w·ν_S), so that frames of
// different viscosity fields compare directly. It must hold the largest of:
//  - ν_S itself (ν_E on a surface particle is ν_w + ν_T + ν_S, a little above ν_S);
//  - ν_T in a breaking jet: (C_s·dr0)²·|S| with C_s = 0.1 and |S| ≈ U/dr0, U = sqrt(2gH),
//    i.e. 0.01·dr0·U;
//  - 10·ν_w, so that a run without surface viscosity still spans one decade.
// ×1.5 keeps ν_S below the top, then rounded up to a whole decade for clean ticks.
double viscosity_top(const PhysicalScales& s) {
  const double speed = std::sqrt(2.0 * s.g * s.height);
  const double nu_t = 0.01 * s.dr0 * speed;
  const double top = 1.5 * std::max({s.nu_s, nu_t, 10.0 * s.nu_w});
  return std::pow(10.0, std::ceil(std::log10(top)));
}

ValueRange linear(double lo, double hi) { return {static_cast<float>(lo), static_cast<float>(hi), false}; }

}  // namespace

ValueRange default_range(solver::Field field, const PhysicalScales& s) {
  const double speed = std::sqrt(2.0 * s.g * s.height);  // dam-break front / ballistic scale
  switch (field) {
    case solver::Field::Pressure:
      return linear(0.0, s.rho0 * s.g * s.height);  // hydrostatic pressure at the bed
    case solver::Field::Speed:
      return linear(0.0, speed);
    case solver::Field::DensityError:
      // WCSPH picks c0 ≥ 10 U so that |ρ − ρ0|/ρ0 stays near 1 % (Monaghan 1994).
      return linear(-0.01, 0.01);
    case solver::Field::EffectiveViscosity:
    case solver::Field::TurbulentViscosity:
    case solver::Field::SurfaceViscosity:
      return {static_cast<float>(s.nu_w), static_cast<float>(viscosity_top(s)), true};
    case solver::Field::Ksps:
      // k_sps is a turbulent kinetic energy: a few per cent of the kinetic-energy scale U².
      return linear(0.0, 0.02 * speed * speed);
    case solver::Field::SurfaceFlag:
      return linear(0.0, 1.0);  // weight w_i
    case solver::Field::Vorticity: {
      // A roller of the depth's size turning at U gives U/H; rollers under a breaking crest are
      // smaller and faster, so ±2U/H shows them before they saturate.
      const double w = 2.0 * speed / s.height;
      return linear(-w, w);
    }
    case solver::Field::KernelSum:
      // λ ≈ 1.01 in the bulk, 0.79 on the top row, 0.33 isolated (DESIGN §2); 1.2 leaves room
      // to see over-packed regions instead of clipping the bulk.
      return linear(0.0, 1.2);
    case solver::Field::Count: break;
  }
  return linear(0.0, 1.0);
}

}  // namespace overtop::render
