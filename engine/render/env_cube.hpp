#pragma once
// The environment as a Vulkan cube map, built on the CPU in double precision:
// resampled from an OpenEXR lat-long or cube map (OpenEXR's envmap
// conventions, engine/image/envmap_dirs), or baked from the analytic sky.
// World directions are used unchanged: OpenEXR's environment frame and
// snell's world are both right-handed with +Y up.
#include "engine/image/envmap.hpp"
#include "engine/render/sky_model.hpp"

#include <cstdint>
#include <functional>
#include <glm/vec4.hpp>
#include <vector>

namespace snell::render {

struct CubeFaces {
  uint32_t size = 0;
  std::vector<float> rgba;  // 6 faces in Vulkan layer order (+X,-X,+Y,-Y,+Z,-Z), each size*size RGBA, row t=0 first
  const float* texel(uint32_t face, uint32_t x, uint32_t y) const {
    return rgba.data() + ((size_t(face) * size + y) * size + x) * 4;
  }
};

// Direction through (s, t) in [0,1]^2 of a Vulkan cube face (Vulkan spec,
// "Cube Map Face Selection and Transformations"); not normalised.
glm::dvec3 vulkan_cube_direction(uint32_t face, double s, double t);

// Bilinear lookup of an OpenEXR environment map along a direction: lat-long
// wraps in longitude, cube faces clamp to their own texels.
glm::dvec4 sample_envmap_bilinear(const image::EnvMap& env, const glm::dvec3& dir);

// Face size used for an env map of this size (keeps the texel density).
uint32_t cube_size_for(const image::EnvMap& env);

// Each texel holds radiance(direction at its centre): an EXR environment
// through sample_envmap_bilinear, or the sky through sky_radiance.
CubeFaces cube_from_radiance(uint32_t size, const std::function<glm::dvec3(const glm::dvec3&)>& radiance);

// Mean radiance over the upper hemisphere (solid-angle weighted).
glm::dvec3 upper_hemisphere_mean(const CubeFaces& cube);

} // namespace snell::render
