#include "water/hs.hpp"

#include "water/dispersion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace snell::water {

namespace {

// 8-point Gauss-Legendre nodes/weights on [-1, 1].
constexpr double kX[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                          0.9602898564975363};
constexpr double kW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                          0.1012285362903763};

template <typename F> double gauss(F&& f, double a, double b, int panels) {
  if (!(b > a)) return 0.0;
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double c = a + (p + 0.5) * h;
    double s = 0.0;
    for (int i = 0; i < 4; ++i) s += kW[i] * (f(c - 0.5 * h * kX[i]) + f(c + 0.5 * h * kX[i]));
    sum += 0.5 * h * s;
  }
  return sum;
}

} // namespace

double m0_between(const Spectrum& s, double w1, double w2, int panels) {
  if (s.zero()) return 0.0;
  w1 = std::max(w1, 0.0);
  if (!(w2 > w1)) return 0.0;
  const double wp = s.omega_p;
  double total = 0.0;
  if (w1 < wp) total += gauss([&](double w) { return s.omega_density(w); }, w1, std::min(w2, wp), panels);
  if (w2 > wp) {
    const double lo = std::max(w1, wp);
    // omega = wp / u, d omega = wp / u^2 du, u from wp/w2 to wp/lo.
    const double u0 = std::isinf(w2) ? 0.0 : wp / w2;
    const double u1 = wp / lo;
    total += gauss(
        [&](double u) {
          if (!(u > 0.0)) return 0.0;
          return s.omega_density(wp / u) * wp / (u * u);
        },
        u0, u1, panels);
  }
  return total;
}

double m0(const Spectrum& s, int panels) {
  return m0_between(s, 0.0, std::numeric_limits<double>::infinity(), panels);
}

double hs(const Spectrum& s) { return hs_from_m0(m0(s)); }

double band_m0(const Spectrum& s, double patch_m, int n) {
  const double k1 = kTwoPi / patch_m;
  const double kn = kPi * n / patch_m;
  const double h = s.params.depth_m;
  return m0_between(s, dispersion_omega(k1, h), dispersion_omega(kn, h));
}

double band_hs(const Spectrum& s, double patch_m, int n) {
  return hs_from_m0(band_m0(s, patch_m, n));
}

} // namespace snell::water
