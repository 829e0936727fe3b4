#pragma once
// Metals: measured complex refractive indices n + i k of gold, silver,
// copper, iron and aluminium over the visible range, their reflectance at
// normal incidence as linear sRGB, and one complex index per colour channel
// for the exact conductor Fresnel (techniques.fresnel = exact). Beside them,
// the seed lecture's R0 table for Schlick.
//
// Sources (tabulated n, k; as digitised by the refractiveindex.info database, CC0):
// - gold, silver, copper: P. B. Johnson and R. W. Christy, Optical constants
//   of the noble metals, Phys. Rev. B 6, 4370 (1972);
// - iron: P. B. Johnson and R. W. Christy, Optical constants of transition
//   metals, Phys. Rev. B 9, 5056 (1974);
// - aluminium: A. D. Rakić, Algorithm for the determination of intrinsic
//   optical constants of metal films: application to aluminum, Appl. Opt.
//   34, 4755 (1995).
#include <array>
#include <complex>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace snell::optics {

enum class Metal { Gold, Silver, Copper, Iron, Aluminum };
constexpr std::array<Metal, 5> kMetals{Metal::Gold, Metal::Silver, Metal::Copper, Metal::Iron, Metal::Aluminum};
std::string to_string(Metal m);  // "gold", "silver", "copper", "iron", "aluminum"
const char* citation(Metal m);

struct IorSample {
  double wavelength_nm;
  double n, k;
};
// The measured rows from about 380 to 760 nm, in order of wavelength.
const std::vector<IorSample>& measured_ior(Metal m);
// n + i k at a wavelength inside the table, linear in wavelength between rows.
std::complex<double> ior_at(Metal m, double wavelength_nm);

// The seed lecture's R0 (Schlick F0) table, linear RGB.
glm::dvec3 seed_r0(Metal m);

// CIE 1931 2-degree colour matching functions, the multi-lobe Gaussian fit of
// Wyman, Sloan and Shirley, Simple analytic approximations to the CIE XYZ
// colour matching functions, JCGT 2(2), 2013.
glm::dvec3 cie_xyz_fit(double wavelength_nm);

// Normal-incidence reflectance of the metal as linear sRGB: the spectral
// reflectance ((n-1)^2 + k^2)/((n+1)^2 + k^2) integrated against the colour
// matching functions over 390..750 nm under an equal-energy illuminant, to
// XYZ, to linear sRGB (IEC 61966-2-1 matrix), divided by the same for a
// perfect reflector so that white is (1, 1, 1).
glm::dvec3 spectral_f0_srgb(Metal m);

// One complex index per channel (R, G, B) for the exact conductor Fresnel. In
// the channel's band (580-700, 500-600, 400-500 nm) the measured row whose
// normal reflectance is nearest the channel's colour (spectral_f0_srgb) gives
// n; k is then set so that the normal reflectance is that colour, capped at
// the band's highest measured reflectance. No single wavelength has gold's
// blue: its colour owes that to the sRGB matrix, which takes blue down where
// green and red are high.
std::array<std::complex<double>, 3> channel_ior(Metal m);

} // namespace snell::optics
