#pragma once
// Sum of sines (Finch, GPU Gems ch.1, eq. 1-6), CPU reference in double:
//   H(x, z, t) = sum_i A_i sin(w_i D_i.(x,z) + phi_i t)       [m]
// A [m], w = 2 pi / wavelength [rad/m], D unit direction in (x, z), phi [rad/s].
// Direction of travel: crests move toward -D * sign(phi). make_wave sets
// phi = -omega (omega from the dispersion relation, |phi| = speed * w) so
// that its waves travel along +D, the direction given.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <limits>
#include <vector>

namespace snell::water {

struct WaveComponent {
  double amplitude_m = 0.0;
  double wavenumber = 0.0;            // w [rad/m]
  glm::dvec2 direction{1.0, 0.0};     // unit vector in (x, z)
  double phase_rate = 0.0;            // phi [rad/s]
  double steepness = 0.0;             // Gerstner Q (ignored by sines), dimensionless
};

// A wave from wavelength [m] and travel direction [deg from +x toward +z];
// phi = -omega, omega^2 = g k tanh(k h) (depth_m = inf: deep water). Q = steepness.
WaveComponent make_wave(double amplitude_m, double wavelength_m, double direction_deg,
                        double steepness = 0.0,
                        double depth_m = std::numeric_limits<double>::infinity());

// Phase w D.(x,z) + phi t [rad], with phi t reduced mod 2 pi in double.
double wave_phase(const WaveComponent& w, double x, double z, double t);

double sines_height(const std::vector<WaveComponent>& waves, double x, double z, double t);
// (dH/dx, dH/dz), analytic.
glm::dvec2 sines_gradient(const std::vector<WaveComponent>& waves, double x, double z, double t);
// Unit normal normalize(-dH/dx, 1, -dH/dz) of the height field.
glm::dvec3 sines_normal(const std::vector<WaveComponent>& waves, double x, double z, double t);

} // namespace snell::water
