#pragma once
// Fresnel reflectance of a smooth interface, in double precision: the exact
// form for dielectrics and conductors, and the approximations a renderer may
// pick instead (techniques.fresnel). These are the CPU references the shaders
// are tested against; the shaders have their own code (shaders/common.glsl).
//
// cos_i is the cosine of the angle of incidence, in [0, 1]. eta is the index
// of the far medium over that of the near one; a complex eta = n + i k (k >= 0)
// is an absorbing medium such as a metal.
#include <complex>

namespace snell::optics {

// Unpolarised reflectance (|r_s|^2 + |r_p|^2) / 2 from the Fresnel equations.
// With a real eta < 1 past the critical angle this is 1 (total internal reflection).
double fresnel_exact(double cos_i, std::complex<double> eta);
double fresnel_exact(double cos_i, double eta);

// Normal-incidence reflectance ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2).
double reflectance_f0(std::complex<double> eta);

// Schlick 1994: F0 + (1 - F0) (1 - cos_i)^5.
double fresnel_schlick(double cos_i, double f0);

// The Cg Tutorial's empirical form (Fernando & Kilgard 2003, section 7.4):
// clamp(bias + scale (1 + I.N)^power, 0, 1), with I the incident direction, so
// 1 + I.N = 1 - cos_i.
struct CgFresnel {
  double bias = 0, scale = 1, power = 5;
};
double fresnel_cg(double cos_i, const CgFresnel& p);

} // namespace snell::optics
