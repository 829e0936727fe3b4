#pragma once
// A scene object's transform and material as its passes read them
// (gpu::ObjectGpu, shaders/shared/object.h).
#include "engine/scene/scene.hpp"
#include "shaders/shared/object.h"

namespace snell::objects {

// techniques.fresnel decides which reflectance a metal's passes use: the
// seed's R0 table with Schlick (schlick and cg) or the exact conductor
// Fresnel from the published complex indices (exact): f0 is always the R0
// that Schlick uses, ior_n / ior_k the complex index per channel.
gpu::ObjectGpu object_gpu(const scene::Object& o);

// SNELL_ALPHA_*: how the object's passes treat its alpha (only transparent
// objects have one; mask with alpha_to_coverage is coverage).
int alpha_handling(const scene::Material& m);

// ObjectGpu::glass for a dielectric: the volume's absorption per metre and
// channel, -ln(attenuation_color) / attenuation_distance (KHR_materials_volume;
// 0 without a distance), and the half-spread of the index over R, G, B,
// (ior - 1) 0.025 dispersion (KHR_materials_dispersion, 20 / Abbe number);
// w < 0 marks a thin wall (thickness 0): light crosses it unbent.
glm::vec4 glass_params(double ior, double dispersion, double thickness, const glm::dvec3& attenuation_color,
                       double attenuation_distance);

// The metal's R0 (the seed's table) and complex index per channel (R, G, B),
// the scene's own [n, k] for custom.
glm::dvec3 metal_r0(const scene::Material& m);
std::array<glm::dvec2, 3> metal_ior(const scene::Material& m);

} // namespace snell::objects
