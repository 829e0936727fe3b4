#pragma once
// A dielectric's reflectance seen from outside (scene techniques.fresnel), as
// the water and glass pipelines take it in specialization constants:
// Schlick's approximation, the exact unpolarised Fresnel equations, or the
// Cg Tutorial's empirical clamp(bias + scale (1 - cos)^power).
#include <cstdint>

namespace snell::passes {

struct FresnelChoice {
  enum class Model : uint32_t { Schlick = 0, Exact = 1, Cg = 2 } model = Model::Schlick;
  float cg_bias = 0.02f, cg_scale = 0.98f, cg_power = 5.0f;
};

} // namespace snell::passes
