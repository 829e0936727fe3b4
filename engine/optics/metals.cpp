#include "engine/optics/metals.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/error.hpp"
#include "engine/optics/fresnel.hpp"

namespace snell::optics {
namespace {

// Wavelength (nm), n, k. See metals.hpp for the sources.
const std::vector<IorSample> kGold = {  // Johnson & Christy 1972
    {381.5, 1.46, 1.933}, {397.4, 1.47, 1.952}, {413.3, 1.46, 1.958}, {430.5, 1.45, 1.948}, {450.9, 1.38, 1.914},
    {471.4, 1.31, 1.849}, {495.9, 1.04, 1.833}, {520.9, 0.62, 2.081}, {548.6, 0.43, 2.455}, {582.1, 0.29, 2.863},
    {616.8, 0.21, 3.272}, {659.5, 0.14, 3.697}, {704.5, 0.13, 4.103}, {756.0, 0.14, 4.542}};
const std::vector<IorSample> kSilver = {  // Johnson & Christy 1972
    {381.5, 0.05, 1.864}, {397.4, 0.05, 2.070}, {413.3, 0.05, 2.275}, {430.5, 0.04, 2.462}, {450.9, 0.04, 2.657},
    {471.4, 0.05, 2.869}, {495.9, 0.05, 3.093}, {520.9, 0.05, 3.324}, {548.6, 0.06, 3.586}, {582.1, 0.05, 3.858},
    {616.8, 0.06, 4.152}, {659.5, 0.05, 4.483}, {704.5, 0.04, 4.838}, {756.0, 0.03, 5.242}};
const std::vector<IorSample> kCopper = {  // Johnson & Christy 1972
    {381.5, 1.33, 2.045}, {397.4, 1.32, 2.116}, {413.3, 1.28, 2.207}, {430.5, 1.25, 2.305}, {450.9, 1.24, 2.397},
    {471.4, 1.25, 2.483}, {495.9, 1.22, 2.564}, {520.9, 1.18, 2.608}, {548.6, 1.02, 2.577}, {582.1, 0.70, 2.704},
    {616.8, 0.30, 3.205}, {659.5, 0.22, 3.747}, {704.5, 0.21, 4.205}, {756.0, 0.24, 4.665}};
const std::vector<IorSample> kIron = {  // Johnson & Christy 1974
    {381.0, 2.12, 2.50}, {397.0, 2.24, 2.58}, {413.0, 2.35, 2.65}, {431.0, 2.48, 2.71}, {451.0, 2.59, 2.77},
    {471.0, 2.67, 2.82}, {496.0, 2.74, 2.88}, {521.0, 2.86, 2.91}, {549.0, 2.95, 2.93}, {582.0, 2.94, 2.99},
    {617.0, 2.88, 3.05}, {659.0, 2.92, 3.10}, {704.0, 2.86, 3.19}, {756.0, 2.87, 3.28}};
const std::vector<IorSample> kAluminum = {  // Rakić 1995
    {364.66, 0.39877, 4.3957}, {413.28, 0.52135, 5.0008}, {442.80, 0.60790, 5.3676}, {476.87, 0.72780, 5.7781},
    {516.60, 0.87340, 6.2418}, {563.57, 1.0728, 6.7839},  {619.93, 1.3660, 7.4052},  {652.25, 1.5724, 7.7354},
    {688.81, 1.8301, 8.0601},  {729.32, 2.1606, 8.3565},  {774.91, 2.6154, 8.4914}};

// sRGB primaries and D65 white, XYZ -> linear RGB (IEC 61966-2-1).
glm::dvec3 xyz_to_linear_srgb(const glm::dvec3& c) {
  return {3.2404542 * c.x - 1.5371385 * c.y - 0.4985314 * c.z, -0.9692660 * c.x + 1.8760108 * c.y + 0.0415560 * c.z,
          0.0556434 * c.x - 0.2040259 * c.y + 1.0572252 * c.z};
}

// A lobe of the fit: a Gaussian with different widths on either side of its peak.
double lobe(double l, double mu, double s_below, double s_above) {
  const double t = (l - mu) / (l < mu ? s_below : s_above);
  return std::exp(-0.5 * t * t);
}

} // namespace

std::string to_string(Metal m) {
  switch (m) {
    case Metal::Gold: return "gold";
    case Metal::Silver: return "silver";
    case Metal::Copper: return "copper";
    case Metal::Iron: return "iron";
    case Metal::Aluminum: return "aluminum";
  }
  return "?";
}

const char* citation(Metal m) {
  switch (m) {
    case Metal::Gold:
    case Metal::Silver:
    case Metal::Copper: return "P. B. Johnson and R. W. Christy, Phys. Rev. B 6, 4370 (1972)";
    case Metal::Iron: return "P. B. Johnson and R. W. Christy, Phys. Rev. B 9, 5056 (1974)";
    case Metal::Aluminum: return "A. D. Rakic, Appl. Opt. 34, 4755 (1995)";
  }
  return "?";
}

const std::vector<IorSample>& measured_ior(Metal m) {
  switch (m) {
    case Metal::Gold: return kGold;
    case Metal::Silver: return kSilver;
    case Metal::Copper: return kCopper;
    case Metal::Iron: return kIron;
    case Metal::Aluminum: return kAluminum;
  }
  return kGold;
}

std::complex<double> ior_at(Metal m, double l) {
  const auto& t = measured_ior(m);
  if (!(l >= t.front().wavelength_nm && l <= t.back().wavelength_nm))
    fail(ErrorKind::Internal, "ior_at({}, {} nm): outside the table's {}..{} nm", to_string(m), l,
         t.front().wavelength_nm, t.back().wavelength_nm);
  size_t i = 1;
  while (i + 1 < t.size() && t[i].wavelength_nm < l) ++i;
  const double a = (l - t[i - 1].wavelength_nm) / (t[i].wavelength_nm - t[i - 1].wavelength_nm);
  return {t[i - 1].n + a * (t[i].n - t[i - 1].n), t[i - 1].k + a * (t[i].k - t[i - 1].k)};
}

glm::dvec3 seed_r0(Metal m) {
  switch (m) {
    case Metal::Gold: return {1.00, 0.71, 0.29};
    case Metal::Silver: return {0.95, 0.93, 0.88};
    case Metal::Copper: return {0.95, 0.64, 0.54};
    case Metal::Iron: return {0.56, 0.57, 0.58};
    case Metal::Aluminum: return {0.91, 0.92, 0.92};
  }
  return {};
}

glm::dvec3 cie_xyz_fit(double l) {
  return {1.056 * lobe(l, 599.8, 37.9, 31.0) + 0.362 * lobe(l, 442.0, 16.0, 26.7) - 0.065 * lobe(l, 501.1, 20.4, 26.2),
          0.821 * lobe(l, 568.8, 46.9, 40.5) + 0.286 * lobe(l, 530.9, 16.3, 31.1),
          1.217 * lobe(l, 437.0, 11.8, 36.0) + 0.681 * lobe(l, 459.0, 26.0, 13.8)};
}

glm::dvec3 spectral_f0_srgb(Metal m) {
  glm::dvec3 reflected(0.0), white(0.0);
  for (int l = 390; l <= 750; ++l) {  // 1 nm steps
    const glm::dvec3 cmf = cie_xyz_fit(l);
    reflected += reflectance_f0(ior_at(m, l)) * cmf;
    white += cmf;
  }
  return xyz_to_linear_srgb(reflected) / xyz_to_linear_srgb(white);
}

std::array<std::complex<double>, 3> channel_ior(Metal m) {
  const glm::dvec3 f0 = spectral_f0_srgb(m);
  // Each channel's band of wavelengths (nm), 1 nm apart.
  const int band[3][2] = {{580, 700}, {500, 600}, {400, 500}};
  std::array<std::complex<double>, 3> out;
  for (int c = 0; c < 3; ++c) {
    double best = 1e9, highest = 0;
    std::complex<double> nearest;
    for (int l = band[c][0]; l <= band[c][1]; ++l) {
      const std::complex<double> eta = ior_at(m, l);
      const double r = reflectance_f0(eta);
      highest = std::max(highest, r);
      if (std::abs(r - f0[c]) < best) best = std::abs(r - f0[c]), nearest = eta;
    }
    // Keep that row's n; solve ((n-1)^2 + k^2)/((n+1)^2 + k^2) = F0 for k, with
    // F0 the channel's colour, at most the band's highest measured reflectance
    // (a saturated colour leaves sRGB above 1) and at least n alone allows.
    const double n = nearest.real();
    const double f = std::clamp(f0[c], std::pow((n - 1) / (n + 1), 2), highest);
    out[c] = {n, std::sqrt(std::max((f * (n + 1) * (n + 1) - (n - 1) * (n - 1)) / (1 - f), 0.0))};
  }
  return out;
}

} // namespace snell::optics
