#pragma once
// The shaders' optics evaluated on the device at chosen inputs
// (shaders/optics_probe.comp): common.glsl's exact Fresnel reflectance and
// Schlick's, and GLSL's refract(), in the float precision the shading runs
// at, for measuring them at the edges of their domain (grazing incidence,
// the critical angle, an index of 1 + 1e-6) against the double-precision
// formulas of engine/optics.
#include "engine/vk/context.hpp"

#include <glm/vec2.hpp>

#include <vector>

namespace snell::render {

struct OpticsCase {
  double cos_i = 1;  // cosine of the angle of incidence, [0, 1]
  double eta = 1;    // n_from / n_to (GLSL's refract convention)
  double f0 = 0;     // Schlick's normal-incidence reflectance
};

struct OpticsResult {
  double fresnel = 0;      // fresnel_exact(cos_i, eta): 1 under total internal reflection
  double schlick = 0;      // fresnel_schlick(cos_i, f0)
  glm::dvec2 refracted{};  // refract((sin_i, -cos_i), +Y, eta) in the plane of incidence: (0, 0) under TIR
};

// One dispatch over every case; the inputs are rounded to float as a shader's
// uniforms would be (sin_i from cos_i in double).
std::vector<OpticsResult> probe_optics(const vk::Context& ctx, const std::vector<OpticsCase>& cases);

} // namespace snell::render
