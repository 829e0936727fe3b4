#pragma once
// The environment maps reflections may sample instead of the cube
// (environment.parameterization), built on the CPU in double precision from
// the same source as the cube, at a memory budget, and the CPU halves of each
// map's direction <-> texel pair. The shaders' halves are separate code
// (shaders/env_param.glsl); tests hold one against the other.
//
// Conventions, in world axes (right-handed, +Y up):
// - sphere: the seed lecture's sphere map, centred on +Z: for a direction d,
//   m = 2 |d + (0, 0, 1)| and (u, v) = (d.x / m + 1/2, d.y / m + 1/2). The
//   whole sphere maps into the disk of radius 1/2; -Z is its rim.
// - dual-paraboloid (Heidrich & Seidel 1998): layer 0 holds d.z >= 0 at
//   (u, v) = ((d.x / (1 + d.z) + 1) / 2, (d.y / (1 + d.z) + 1) / 2); layer 1
//   holds d.z < 0 at ((-d.x / (1 - d.z) + 1) / 2, (d.y / (1 - d.z) + 1) / 2),
//   mirrored in x so that both layers are seen from outside.
// - latlong: u = atan2(d.x, d.z) / (2 pi) + 1/2 (longitude from +Z toward +X),
//   v = acos(d.y) / pi (0 at the zenith), width = 2 height.
// v runs down the image: texel row 0 is v in [0, 1/height). Each map is one 2D
// image: the paraboloid's two layers lie side by side (layer 0 on the left),
// where the mirrored back layer makes the seam between them continuous (both
// edges are +X).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/scene/scene.hpp"

namespace snell::render {

// The scene's environment.parameterization (scene::to_string names it); its
// values 0..3 are the shader's kEnvParam.
using EnvParam = scene::Environment::Parameterization;

struct EnvUv {
  uint32_t layer = 0;
  glm::dvec2 uv{0.0};
};
// Where a unit direction lands in the map (not for Cube).
EnvUv env_uv(EnvParam p, const glm::dvec3& dir);
// The unit direction at (layer, uv); uv outside a map's disk is pulled onto its rim.
glm::dvec3 env_dir(EnvParam p, const EnvUv& at);

// The map's image coordinates of (layer, uv): the paraboloid's layers side by side.
glm::dvec2 env_image_uv(EnvParam p, const EnvUv& at);
EnvUv env_uv_of_image(EnvParam p, const glm::dvec2& image_uv);

struct EnvParamMap {
  EnvParam param = EnvParam::Sphere;
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;  // rows top first, RGBA32F
  const float* texel(uint32_t x, uint32_t y) const { return rgba.data() + (size_t(y) * width + x) * 4; }
  size_t bytes() const { return rgba.size() * sizeof(float); }
};

// Image size of a map of budget_bytes at 16 bytes a texel: a square sphere
// map, 2:1 for the paraboloid pair and the lat-long, the face of a cube (six
// faces in the budget); at least 8 texels high.
glm::uvec2 env_param_extent(EnvParam p, uint64_t budget_bytes);

// Each texel holds radiance(direction at its centre).
EnvParamMap build_env_param_map(EnvParam p, uint64_t budget_bytes,
                                const std::function<glm::dvec3(const glm::dvec3&)>& radiance);

// Bilinear lookup as a sampler with linear filtering does it: clamp to edge,
// except lat-long, which wraps in u.
glm::dvec3 sample_env_param_bilinear(const EnvParamMap& map, const glm::dvec3& dir);

} // namespace snell::render
