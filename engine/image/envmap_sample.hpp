#pragma once
// CPU environment lookups by world direction (snell world == OpenEXR env
// frame, see envmap_dirs.hpp).
#include "engine/image/envmap.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace snell::image {

// Pixel position (x, y) in env.image for world direction dir (need not be unit).
glm::dvec2 envmap_pixel_position(const EnvMap& env, const glm::dvec3& dir);
// Nearest-pixel RGBA for world direction dir (positions rounded, clamped to the image).
glm::vec4 sample_envmap_nearest(const EnvMap& env, const glm::dvec3& dir);

} // namespace snell::image
