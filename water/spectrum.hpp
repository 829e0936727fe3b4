#pragma once
// Omnidirectional wave spectra (Phillips, Pierson-Moskowitz, JONSWAP, TMA).
//
// Units and forms (used throughout snell::water):
//  * S(omega): variance density per angular frequency, m^2 s/rad, so that
//    m0 = integral S(omega) d omega [m^2] is the height variance.
//  * S(k) (omnidirectional, 1D): m^3/rad, S(k) = S(omega(k)) * d omega/dk,
//    integral S(k) dk = m0.
//  * S(kx,kz) (2D per wavenumber-area, m^4/rad^2), built with a normalised
//    spreading D(omega,theta) [1/rad]:
//        S(kx,kz) = S(omega) D(omega,theta) (d omega/dk) / k = S(k) D / k,
//    so that the double integral over dkx dkz equals m0.
// Wind speeds: U10 (10 m above the sea) unless a name says U19.5.
// Gravity g = 9.81 m/s^2 (water/constants.hpp).
#include "water/constants.hpp"

#include <string_view>

namespace snell::water {

enum class SpectrumKind { Phillips, PiersonMoskowitz, Jonswap, Tma };
std::string_view to_string(SpectrumKind kind);

// ---- Pierson-Moskowitz (1964), Stewart "Introduction to Physical
// Oceanography" section 16.3: S(w) = alpha g^2 / w^5 exp(-beta (w0/w)^4),
// w0 = g / U19.5, alpha = 8.1e-3, beta = 0.74. Written for U19.5 [m/s];
// convert with U19.5 ~= 1.026 U10 (Stewart 16.3, log wind profile).
inline constexpr double kPmAlpha = 8.1e-3;
inline constexpr double kPmBeta = 0.74;
inline constexpr double kU195PerU10 = 1.026;
inline double u19_5_from_u10(double u10) { return kU195PerU10 * u10; }
// S(omega) [m^2 s/rad]; 0 for omega <= 0 or u19_5 <= 0.
double pierson_moskowitz(double omega, double u19_5);
// Peak w_p = w0 (4 beta / 5)^(1/4) = 0.877 g / U19.5 [rad/s]; 0 if no wind.
double pierson_moskowitz_peak(double u19_5);

// ---- JONSWAP (Hasselmann et al. 1973):
// S(w) = alpha g^2/w^5 exp(-5/4 (wp/w)^4) gamma^r,
// r = exp(-(w - wp)^2 / (2 sigma^2 wp^2)), sigma = 0.07 (w <= wp), 0.09 above.
double jonswap(double omega, double alpha, double omega_p, double gamma);

// Fetch-limited parameters from the dimensionless fetch chi = g F / U10^2
// (Hasselmann 1973 as used by Horvath 2015):
//   w_p = 22 (g^2 / (U10 F))^(1/3) = 22 (g/U10) chi^(-1/3),
//   alpha = 0.076 chi^(-0.22).
// Full development: chi is clamped at chi_fd, where w_p equals the PM peak
// 0.877 g / U19.5 (chi_fd ~ 1.7e4), so w_p never falls below the PM peak and
// alpha never below ~8.9e-3.
struct JonswapFetch {
  double alpha = 0.0;           // Phillips constant, dimensionless
  double omega_p = 0.0;         // peak angular frequency [rad/s]
  double chi = 0.0;             // dimensionless fetch actually used
  bool fully_developed = false; // true when chi was clamped to chi_fd
};
JonswapFetch jonswap_from_fetch(double u10, double fetch_m);
// chi_fd: dimensionless fetch of full development (independent of U10).
double jonswap_full_development_chi();

// ---- TMA (Bouws et al. 1985): JONSWAP x Kitaigorodskii depth function
// Phi(w, h), in the Thompson & Vincent (1983) piecewise approximation with
// w_h = w sqrt(h/g):  Phi = w_h^2/2 (w_h <= 1); 1 - (2 - w_h)^2/2 (1 < w_h < 2);
// 1 (w_h >= 2). Dimensionless.
double kitaigorodskii_phi(double omega, double depth_m);
double tma(double omega, double alpha, double omega_p, double gamma, double depth_m);

// ---- Phillips (Tessendorf 2001), a wavenumber spectrum. Tessendorf's 2D
//   P(k) = A exp(-1/(k L)^2) / k^4 |k^ . w^|^2 exp(-k^2 l^2),  L = U10^2/g,
// is reproduced exactly by this omnidirectional form times the cos^2
// spreading D = cos^2(theta)/pi (SpreadingKind::Cos2):
//   S(k) = pi A exp(-1/(k L)^2) exp(-k^2 l^2) / k^3   [m^3/rad].
// A is dimensionless. kPhillipsDefaultA = alpha_PM/(2 pi) makes the k^-3 tail
// equal the deep-water PM tail alpha/(2 k^3). With l = 0, m0 = pi A L^2 / 2.
inline constexpr double kPhillipsDefaultA = kPmAlpha / kTwoPi;
double phillips_k(double k, double a, double u10, double small_wave_m);

// ---- A resolved spectrum: one family plus its parameters.
struct SpectrumParams {
  SpectrumKind kind = SpectrumKind::Jonswap;
  double wind_speed = 10.0;   // U10 [m/s]
  double fetch_m = 100e3;     // JONSWAP/TMA fetch [m]
  double depth_m = 1e4;       // water depth [m] (TMA, and omega<->k everywhere)
  double gamma = 3.3;         // JONSWAP/TMA peak enhancement, dimensionless
  double phillips_a = kPhillipsDefaultA;
  double small_wave_m = 0.0;  // Phillips small-wave suppression length l [m]
};

struct Spectrum {
  SpectrumParams params;
  double alpha = 0.0;   // JONSWAP/TMA/PM alpha (PM: 8.1e-3)
  double omega_p = 0.0; // peak [rad/s] (Phillips: omega of k_p = sqrt(2/3)/L)
  bool fully_developed = false;

  explicit Spectrum(const SpectrumParams& p);
  // S(omega) [m^2 s/rad]. Phillips: S(k(omega)) / cg.
  double omega_density(double omega) const;
  // Omnidirectional S(k) = S(omega(k)) * cg [m^3/rad].
  double k_density(double k) const;
  bool zero() const { return !(params.wind_speed > 0.0); }
};

} // namespace snell::water
