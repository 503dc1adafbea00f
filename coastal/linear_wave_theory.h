#pragma once
// Linear (Airy) wave theory in water of constant depth: the dispersion relation and what
// follows from it. Overtopping formulas, the wavemaker and the reflection analysis all use it.
namespace overtop::coastal {

/// Wave number k (1/m) of linear waves of angular frequency ω (rad/s) in depth d (m):
/// ω² = g k tanh(k d), solved by Newton from the Eckart (1952) estimate. 0 for bad input.
double wave_number(double omega, double depth, double g);
/// Wavelength (m) of period T (s) in depth d (m). 0 for bad input.
double wavelength(double period, double depth, double g);
/// Deep-water wavelength L0 = g T²/(2π) (m); EurOtop's L_m-1,0 with T = T_m-1,0.
double deepwater_wavelength(double period, double g);
/// Group velocity c_g = n ω/k, n = ½ (1 + 2kd / sinh 2kd) (m/s). 0 for bad input.
double group_velocity(double omega, double depth, double g);

}  // namespace overtop::coastal
