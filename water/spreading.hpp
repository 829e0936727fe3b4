#pragma once
// Directional spreading D(omega, theta) [1/rad], theta [rad] measured from the
// wind direction, wrapped into (-pi, pi]. Every model is normalised so that
// integral_{-pi}^{pi} D d theta = 1 for every omega (analytic normalisers,
// checked numerically to 1e-6 in the tests).

namespace snell::water {

enum class SpreadingKind {
  Cos2s,         // N(s) cos^{2s}(theta/2), s(omega) of Hasselmann et al. (1980)
  DonelanBanner, // beta/(2 tanh(beta pi)) sech^2(beta theta), Donelan 1985 / Banner 1990
  Cos2,          // cos^2(theta)/pi: Tessendorf's |k^.w^|^2 (waves both ways)
};

// Hasselmann et al. (1980) spreading exponent, dimensionless:
//   s = 6.97 (w/wp)^4.06                          (w <  wp)
//   s = 9.77 (w/wp)^(-2.33 - 1.45 (U10/cp - 1.17)) (w >= wp), cp = g/wp.
double hasselmann_s(double omega, double omega_p, double u10);

// cos-2s model: N(s) = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)).
double cos2s_normaliser(double s);
double cos2s(double theta, double s);

// Donelan et al. (1985) / Banner (1990) beta(w/wp), dimensionless:
//   2.61 r^1.3 (r < 0.95; the 0.56 lower bound of the fit is extended below),
//   2.28 r^-1.3 (0.95 <= r < 1.6),
//   10^(-0.4 + 0.8393 exp(-0.567 ln(r^2))) (r >= 1.6, Banner 1990).
double donelan_banner_beta(double omega_over_omega_p);
double donelan_banner(double theta, double beta);

// Swell: a narrow cos-2s lobe with s = kSwellS (Goda & Suzuki 1975's s_max for
// short-decay swell), blended as D = (1 - swell) D_model + swell D_swell.
inline constexpr double kSwellS = 25.0;

struct SpreadingParams {
  SpreadingKind kind = SpreadingKind::Cos2s;
  double omega_p = 0.0;    // spectral peak [rad/s]; <= 0 gives isotropic D
  double wind_speed = 0.0; // U10 [m/s] for U/cp in Hasselmann's s
  double swell = 0.0;      // 0..1
};
double spreading(const SpreadingParams& p, double omega, double theta);

// Wrap an angle into (-pi, pi].
double wrap_angle(double theta);

} // namespace snell::water
