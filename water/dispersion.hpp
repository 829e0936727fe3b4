#pragma once
// Linear (Airy) dispersion for gravity waves on water of depth h:
//   omega^2 = g k tanh(k h),  g = kGravity = 9.81 m/s^2.
// Units: k in rad/m, omega in rad/s, h in m, speeds in m/s.
// For k h > 20, tanh(k h) is 1 to double precision and the deep-water form is
// used. Valid (no NaN/Inf) for h in [0.05 m, 10 km] and k in [1e-4, 1e4] rad/m
// and beyond; k = 0 gives omega = 0.

namespace snell::water {

// Angular frequency omega(k, h) [rad/s].
double dispersion_omega(double k, double depth_m);

// Inverse: wavenumber k(omega, h) [rad/m] by Newton iteration on
// x tanh x = omega^2 h / g (x = k h) from Fenton's explicit start; relative
// error ~1e-15. omega <= 0 gives 0.
double dispersion_k(double omega, double depth_m);

// Phase speed c = omega / k [m/s]. Deep: sqrt(g/k); shallow: sqrt(g h).
// k = 0 gives the shallow-water limit sqrt(g h).
double phase_speed(double k, double depth_m);

// Group velocity cg = d omega / d k = c/2 (1 + 2kh / sinh(2kh)) [m/s].
// Also the Jacobian d omega/dk used in S(k) = S(omega) D (d omega/dk) / k.
double group_speed(double k, double depth_m);

} // namespace snell::water
