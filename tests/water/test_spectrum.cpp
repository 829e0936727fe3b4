// Spectra: Pierson-Moskowitz, JONSWAP, TMA, Phillips against published
// numbers and closed forms.
#include "water/dispersion.hpp"
#include "water/hs.hpp"
#include "water/spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace snell::water;

namespace {
constexpr double g = 9.81;

Spectrum pm_u10(double u10) {
  SpectrumParams p;
  p.kind = SpectrumKind::PiersonMoskowitz;
  p.wind_speed = u10;
  return Spectrum(p);
}
} // namespace

// Stewart, Introduction to Physical Oceanography, section 16.3:
// m0 = 2.74e-3 U^4/g^2, Hs = 0.21 U^2/g with U = U19.5.
// Spectrum integral must match 2.74e-3 U^4/g^2 within 0.5 %.
TEST(PiersonMoskowitz, StewartMomentAndHs) {
  for (double u195 : {5.0, 10.0, 20.0, 40.0}) {
    const Spectrum s = pm_u10(u195 / kU195PerU10);
    const double m = m0(s);
    EXPECT_NEAR(m / (2.74e-3 * std::pow(u195, 4) / (g * g)), 1.0, 5e-3) << "U19.5=" << u195;
    // Closed form: integral alpha g^2 w^-5 exp(-beta (w0/w)^4) dw = alpha g^2/(4 beta w0^4).
    const double exact = kPmAlpha * std::pow(u195, 4) / (4.0 * kPmBeta * g * g);
    EXPECT_NEAR(m / exact, 1.0, 1e-9) << "numeric integration accuracy";
    // Stewart's 0.21 is rounded (exact 0.2092): allow 1 %.
    EXPECT_NEAR(hs(s) / (0.21 * u195 * u195 / g), 1.0, 1e-2);
  }
}

// The fft family's reference (1 - band variance / full variance, both by
// m0_between) under refinement: the composite 8-point Gauss-Legendre rule's
// error against PM's closed form falls at least 2^8-fold each time the
// panels double (its order is 16 for smooth integrands) until it reaches
// rounding, and the default panel count sits there.
TEST(PiersonMoskowitz, M0QuadratureConvergesAtItsOrder) {
  const double u195 = 10.0;
  const Spectrum s = pm_u10(u195 / kU195PerU10);
  const double exact = kPmAlpha * std::pow(u195, 4) / (4.0 * kPmBeta * g * g);
  double prev = std::abs(m0(s, 1) / exact - 1);
  int orders = 0;
  for (int panels = 2; panels <= kM0Panels; panels *= 2) {
    const double err = std::abs(m0(s, panels) / exact - 1);
    if (prev > 1e-11) {
      const double order = std::log2(prev / err);
      EXPECT_GT(order, 8.0) << panels << " panels: " << prev << " -> " << err;
      ++orders;
    }
    prev = err;
  }
  EXPECT_GE(orders, 2) << "the refinement should be seen before rounding";
  EXPECT_LT(std::abs(m0(s) / exact - 1), 1e-12);
  // JONSWAP (no closed form): the default agrees with 4x the panels to 1e-12.
  SpectrumParams j;
  j.kind = SpectrumKind::Jonswap;
  j.wind_speed = 10;
  j.fetch_m = 100e3;
  const Spectrum js(j);
  EXPECT_NEAR(m0(js) / m0(js, 4 * kM0Panels), 1.0, 1e-12);
}

// Stewart 16.3 numbers: Hs(U19.5 = 10 m/s) ~ 2.13 m; U10 = 10 m/s (U19.5 = 10.26) ~ 2.25 m.
TEST(PiersonMoskowitz, StewartHsNumbers) {
  EXPECT_NEAR(hs(pm_u10(10.0 / kU195PerU10)), 2.13, 0.01);
  EXPECT_NEAR(hs(pm_u10(10.0)), 2.25, 0.015);
}

// Stewart 16.3: w_p = 0.877 g / U19.5; also the numeric argmax of S.
TEST(PiersonMoskowitz, PeakFrequency) {
  const double u195 = 12.0;
  EXPECT_NEAR(pierson_moskowitz_peak(u195) / (0.877 * g / u195), 1.0, 2e-4);
  double best = 0.0, best_w = 0.0;
  for (double w = 0.3; w < 1.2; w += 1e-5) {
    const double v = pierson_moskowitz(w, u195);
    if (v > best) best = v, best_w = w;
  }
  EXPECT_NEAR(best_w, pierson_moskowitz_peak(u195), 2e-5);
}

// JONSWAP with gamma = 1, alpha = 8.1e-3 and the PM peak is PM exactly
// (beta w0^4 = 5/4 wp^4 by definition of the PM peak).
TEST(Jonswap, GammaOneIsPiersonMoskowitz) {
  const double u195 = 15.0;
  const double wp = pierson_moskowitz_peak(u195);
  for (double w = 0.1; w < 10.0; w *= 1.1)
    EXPECT_NEAR(jonswap(w, kPmAlpha, wp, 1.0), pierson_moskowitz(w, u195),
                1e-12 * pierson_moskowitz(w, u195))
        << w;
  EXPECT_GT(pierson_moskowitz(0.5, u195), 0.0);
}

// Fully developed JONSWAP (huge fetch) has the PM peak; with gamma = 1 its
// shape equals PM's (only alpha differs: 0.076 chi_fd^-0.22 vs 8.1e-3).
TEST(Jonswap, FullDevelopmentHasPmPeakAndShape) {
  const double u10 = 10.0;
  SpectrumParams p;
  p.kind = SpectrumKind::Jonswap;
  p.wind_speed = u10;
  p.fetch_m = 1e9; // 1e6 km
  p.gamma = 1.0;
  const Spectrum s(p);
  EXPECT_TRUE(s.fully_developed);
  EXPECT_NEAR(s.omega_p / (0.877 * g / (1.026 * u10)), 1.0, 2e-4); // Stewart 16.3 constants
  EXPECT_NEAR(s.omega_p, pierson_moskowitz_peak(u19_5_from_u10(u10)), 1e-12);
  EXPECT_GT(s.alpha, kPmAlpha);
  EXPECT_LT(s.alpha, 1.2 * kPmAlpha);
  const Spectrum pm = pm_u10(u10);
  for (double w = 0.3; w < 5.0; w *= 1.07)
    EXPECT_NEAR(s.omega_density(w) / s.alpha, pm.omega_density(w) / kPmAlpha,
                1e-12 * pm.omega_density(w) / kPmAlpha + 1e-300);
}

// Peak decreases with fetch and is clamped at the PM peak. Reference:
// Hasselmann et al. (1973) fit f_p = 3.5 (g/U10) chi^-0.33, chi = gF/U10^2;
// the 22 chi^(-1/3) form used here agrees within 5 % over 1 km..100 km.
TEST(Jonswap, FetchDependence) {
  const double u10 = 12.0;
  const double pm_peak = pierson_moskowitz_peak(u19_5_from_u10(u10));
  double prev = 1e300;
  for (double f : {1e2, 1e3, 1e4, 3e4, 1e5, 3e5, 1e6, 1e7, 1e9}) {
    const JonswapFetch j = jonswap_from_fetch(u10, f);
    EXPECT_LE(j.omega_p, prev) << f;
    EXPECT_GE(j.omega_p, pm_peak * (1.0 - 1e-12)) << f;
    prev = j.omega_p;
    const double chi = g * f / (u10 * u10);
    if (!j.fully_developed && f >= 1e3 && f <= 1e5) {
      const double wp_h73 = 2.0 * M_PI * 3.5 * g / u10 * std::pow(chi, -0.33);
      EXPECT_NEAR(j.omega_p / wp_h73, 1.0, 0.05) << f;
      EXPECT_NEAR(j.alpha, 0.076 * std::pow(chi, -0.22), 1e-12);
    }
  }
  EXPECT_LT(jonswap_from_fetch(u10, 1e4).omega_p, jonswap_from_fetch(u10, 1e3).omega_p);
  EXPECT_TRUE(jonswap_from_fetch(u10, 1e7).fully_developed);
  EXPECT_FALSE(jonswap_from_fetch(u10, 1e4).fully_developed);
  EXPECT_EQ(jonswap_from_fetch(u10, 1e7).omega_p, jonswap_from_fetch(u10, 1e9).omega_p);
}

// Peak enhancement: S(wp; gamma) / S(wp; 1) = gamma exactly (r = 1 at the peak).
TEST(Jonswap, PeakEnhancement) {
  EXPECT_NEAR(jonswap(0.9, 0.01, 0.9, 3.3) / jonswap(0.9, 0.01, 0.9, 1.0), 3.3, 1e-12);
  // Sigma 0.07 below / 0.09 above: one sigma away r = exp(-1/2).
  const double wp = 1.0;
  const double lo = jonswap(wp * (1 - 0.07), 0.01, wp, 3.3) / jonswap(wp * (1 - 0.07), 0.01, wp, 1.0);
  const double hi = jonswap(wp * (1 + 0.09), 0.01, wp, 3.3) / jonswap(wp * (1 + 0.09), 0.01, wp, 1.0);
  EXPECT_NEAR(lo, std::pow(3.3, std::exp(-0.5)), 1e-12);
  EXPECT_NEAR(hi, std::pow(3.3, std::exp(-0.5)), 1e-12);
}

// TMA -> JONSWAP as depth -> inf; finite depth has less energy. Phi from
// Thompson & Vincent (1983) is compared with Kitaigorodskii's exact
// Phi = (k_inf/k)^3 cg_inf/cg (Kitaigorodskii et al. 1975), relatively: the
// piecewise-quadratic fit is within kPhiRelTol of it everywhere from deep
// water to omega_h = 0.05 (an absolute bound let Phi = 0 pass where Phi < 0.06).
constexpr double kPhiRelTol = 0.05;  // measured worst: 4.1 %
TEST(Tma, DeepLimitAndShallowReduction) {
  SpectrumParams p;
  p.kind = SpectrumKind::Tma;
  p.wind_speed = 10.0;
  p.fetch_m = 50e3;
  p.depth_m = 1e4;
  SpectrumParams pj = p;
  pj.kind = SpectrumKind::Jonswap;
  EXPECT_NEAR(m0(Spectrum(p)) / m0(Spectrum(pj)), 1.0, 1e-9);
  double prev = m0(Spectrum(p));
  for (double h : {50.0, 10.0, 5.0, 2.0, 0.5}) {
    p.depth_m = h;
    const double m = m0(Spectrum(p));
    EXPECT_LT(m, prev) << h;
    prev = m;
  }
  double worst = 0;
  for (double h : {1.0, 5.0, 20.0})
    for (double w = 0.05; w < 5.0; w *= 1.05) {
      const double k = dispersion_k(w, h), kinf = w * w / g;
      const double exact = std::pow(kinf / k, 3) * (0.5 * g / w) / group_speed(k, h);
      worst = std::max(worst, std::abs(kitaigorodskii_phi(w, h) / exact - 1));
      EXPECT_NEAR(kitaigorodskii_phi(w, h) / exact, 1.0, kPhiRelTol) << "h=" << h << " w=" << w;
    }
  std::printf("Thompson-Vincent Phi vs exact: worst relative error %.4f\n", worst);
}

// Phillips: with l = 0, m0 = pi A L^2 / 2 (substitute u = 1/(kL)^2), L = U^2/g.
// Computed through S(omega) = S(k)/cg, which exercises the dispersion path.
TEST(Phillips, ClosedFormVarianceAndSuppression) {
  SpectrumParams p;
  p.kind = SpectrumKind::Phillips;
  p.wind_speed = 8.0;
  p.depth_m = 1e4;
  const double L = 64.0 / g;
  EXPECT_NEAR(m0(Spectrum(p)) / (M_PI * p.phillips_a * L * L / 2.0), 1.0, 1e-7);
  p.small_wave_m = 0.5;
  const Spectrum s(p);
  EXPECT_LT(m0(s), M_PI * p.phillips_a * L * L / 2.0);
  // exp(-k^2 l^2) suppression at k = 1/l is e^-1 relative to l = 0.
  SpectrumParams p0 = p;
  p0.small_wave_m = 0.0;
  EXPECT_NEAR(s.k_density(2.0) / Spectrum(p0).k_density(2.0), std::exp(-1.0), 1e-12);
  // Default A = alpha/(2 pi): tail equals deep-water PM tail alpha/(2 k^3).
  p0.wind_speed = 1.0;
  // (U = 1 m/s: L = 0.102 m, k = 1e4: exp(-1/(kL)^2) = 1 - 1e-6.)
  EXPECT_NEAR(Spectrum(p0).k_density(1e4) / (kPmAlpha / (2.0 * std::pow(1e4, 3))), 1.0, 2e-6);
}

// S(k) = S(omega) cg preserves m0 (integral over k equals integral over omega).
TEST(Spectrum, WavenumberFormPreservesVariance) {
  SpectrumParams p;
  p.kind = SpectrumKind::Tma;
  p.wind_speed = 9.0;
  p.fetch_m = 20e3;
  p.depth_m = 8.0;
  const Spectrum s(p);
  double sum = 0.0;
  // Midpoint rule in log k over 1e-4..1e3 rad/m (the tail beyond is < 1e-8 of m0).
  const double a = std::log(1e-4), b = std::log(1e3);
  const int n = 200000;
  for (int i = 0; i < n; ++i) { // midpoint rule in log k
    const double k = std::exp(a + (i + 0.5) * (b - a) / n);
    sum += s.k_density(k) * k * (b - a) / n;
  }
  EXPECT_NEAR(sum / m0(s), 1.0, 1e-6);
}
