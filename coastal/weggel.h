#pragma once
// The SPM regular-wave overtopping method of Weggel (1976), fitted to the laboratory data of
// Saville (1955) and Saville & Caldwell (1953), as USACE's ACES (Leenknecht, Szuwalski &
// Sherlock 1992, Technical Reference ch. 5) implements it, with the Ahrens & Titus (1985)
// smooth-slope and Ahrens & McCartney (1975) rough-slope run-up ACES uses. An empirical formula
// for the overtopping report; expressions: tests/data/weggel_aces_method.csv.
//
// Units: any consistent set (the ACES examples are in feet with g = 32.17 ft/s²); q comes out
// in length²/time per unit width. The wind speed is in mph, as Weggel's wind factor is fitted.
// Q*0 and α come from SPM (1984) figs 7-24 to 7-34, which are not public: callers pass them in
// and say where they came from; weggel_alpha_from_slope is ACES's approximation of α.

namespace overtop::coastal {

/// Unrefracted deep-water height H0 = H / Ks with Ks = sqrt(Cg0/Cg), linear shoaling from the
/// depth `depth` where the height is H (ACES LWTGEN/LWTDWS).
double weggel_deepwater_height(double height, double period, double depth, double g);

/// Run-up of regular waves on a smooth slope (Ahrens & Titus 1985, ACES RUNUPS), from the
/// incident height H at the toe, the period, the toe depth ds and the slope cot θ (0: vertical).
/// ξ = tan θ/sqrt(H/L0): R/H = 1.002 ξ for ξ <= 2 (plunging); 1.087 sqrt(π/(2θ)) + 0.775 η for
/// ξ >= 3.5 (non-breaking, η = (H/L)/tanh³(2π ds/L) with L the linear wavelength at ds);
/// linear in ξ between.
double ahrens_titus_runup(double height, double period, double toe_depth, double cot_theta, double g);

/// Run-up on a rough slope (Ahrens & McCartney 1975, ACES RUNUPR): R/H = a ξ/(1 + b ξ)
/// (riprap a = 0.956, b = 0.398).
double rough_slope_runup(double height, double period, double cot_theta, double a, double b, double g);

/// ACES's approximation of Weggel's α from the slope angle: α = 0.06 − 0.0143 ln(sin θ).
double weggel_alpha_from_slope(double cot_theta);

struct WeggelInputs {
  double deepwater_height = 0.0;  ///< H0, unrefracted deep-water height
  double freeboard = 0.0;         ///< F, crest height above still water
  double runup = 0.0;             ///< R, run-up on an infinitely high structure (regular) or Rs (irregular)
  double q0_star = 0.0;           ///< Q*0, empirical (SPM figs 7-24..7-34)
  double alpha = 0.0;             ///< α, empirical
  double cot_theta = 0.0;         ///< structure slope; 0: vertical
  double wind_speed_mph = 0.0;    ///< onshore wind; 0: Cw = 1
  double g = 9.81;
};

/// Weggel (1976), ACES Technical Reference ch. 5 eqs 9–11:
/// Q = Cw sqrt(g Q*0 H0³) ((R + F)/(R − F))^(−0.1085/α) for 0 <= F < R, 0 for F >= R;
/// Cw = 1 + W (F/R + 0.1) sin θ, W = U²/1800 (U in mph).
double weggel_regular(const WeggelInputs& in);

/// Irregular waves (Ahrens 1977 / Douglass 1986 as ACES QOVERT_IRR): the mean of
/// weggel_regular over the Rayleigh run-ups R_i = sqrt(ln(1/p_i)/2) Rs, p_i = i/N, i = 1 … N−1,
/// N = 200 when Rs >= F and 1000 otherwise; `in.runup` is the significant run-up Rs.
double weggel_irregular(const WeggelInputs& in);

}  // namespace overtop::coastal
