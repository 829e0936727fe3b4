#pragma once
// Gerstner waves (Finch, GPU Gems ch.1, eq. 9), +Y up, CPU reference in double.
// For a grid point (x, z) with phase th_i = w_i D_i.(x,z) + phi_i t:
//   P = ( x + sum Q_i A_i D_i.x cos th_i,  sum A_i sin th_i,  z + sum Q_i A_i D_i.z cos th_i )
// Q_i w_i A_i is wave i's share of the steepness limit: sum Q_i w_i A_i <= 1
// keeps the surface from looping (Jacobian J >= 0 everywhere).
#include "water/sines.hpp"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace snell::water {

struct SteepnessLimit {
  std::vector<WaveComponent> waves; // Q_i scaled so sum Q_i w_i A_i <= 1
  double requested = 0.0;           // sum Q_i w_i A_i asked for (dimensionless)
  double scale = 1.0;               // factor applied to every Q_i (1: unchanged)
  std::string warning;              // empty unless the input asked for more than 1
};
// Negative Q is treated as its absolute value in the sum.
SteepnessLimit limit_steepness(std::vector<WaveComponent> waves);

struct GerstnerPoint {
  glm::dvec3 position;   // displaced surface point [m]
  glm::dvec3 tangent_x;  // dP/dx (analytic)
  glm::dvec3 tangent_z;  // dP/dz (analytic)
  glm::dvec3 normal;     // normalize(dP/dz x dP/dx), exact analytic normal
  double jacobian = 1.0; // det of the horizontal map d(X,Z)/d(x,z)
};
GerstnerPoint gerstner_eval(const std::vector<WaveComponent>& waves, double x, double z, double t);

// Finch's eq. 12 normal (first-order: exact for one wave, omits cross terms
// between waves of different direction), unnormalised-then-normalised.
glm::dvec3 gerstner_normal_finch(const std::vector<WaveComponent>& waves, double x, double z,
                                 double t);

} // namespace snell::water
