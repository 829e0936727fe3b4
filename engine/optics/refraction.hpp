#pragma once
// Refraction of a ray at a smooth interface, in double precision: the CPU
// reference for the shaders' refraction and for the reference ray tracer.
//
// Directions are unit vectors. `incident` points toward the surface; `normal`
// faces the side the ray comes from (dot(incident, normal) <= 0). eta is the
// index of the near medium over that of the far one (n1 / n2), the convention
// of GLSL's refract().
#include <optional>

#include <glm/vec3.hpp>

namespace snell::optics {

// The seed lecture's (and the Cg Tutorial's, section 7.3) form:
//   cos_i = -I.N, cos_t^2 = 1 - eta^2 (1 - cos_i^2),
//   T = eta I + (eta cos_i - cos_t) N.
// Empty past the critical angle (total internal reflection).
std::optional<glm::dvec3> refract(const glm::dvec3& incident, const glm::dvec3& normal, double eta);

// The angle of incidence (degrees) from inside a medium of index n_inside
// against one of index n_outside (< n_inside) past which all light reflects:
// asin(n_outside / n_inside).
double critical_angle_deg(double n_inside, double n_outside = 1.0);

// Brewster's angle (degrees) going from n1 into n2: atan(n2 / n1), where the
// p-polarised reflectance vanishes.
double brewster_angle_deg(double n1, double n2);

} // namespace snell::optics
