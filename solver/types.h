#pragma once
// Basic numeric types shared by the whole solver.
#include <Eigen/Core>
#include <cstdint>
#include <numbers>

namespace overtop::solver {

using Real = double;
using Vec2 = Eigen::Matrix<Real, 2, 1>;
using Index = std::int32_t;

inline constexpr Real kPi = std::numbers::pi;
inline constexpr Real kWaterViscosity = 1.0e-6;  // ν_w, m²/s at about 20 °C
inline constexpr Real kWaterDensity = 1000.0;    // ρ0, kg/m³

}  // namespace overtop::solver
