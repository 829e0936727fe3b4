#pragma once
// The objects' material functions evaluated on the device at chosen inputs
// (shaders/material_probe.comp, calling object_shading.glsl as object.frag
// does): the exact conductor Fresnel reflectance, Schlick's, the GGX
// distribution and the height-correlated Smith visibility, in the float
// precision the shading runs at, to be measured against double-precision
// formulas (tests/render/material_probe_gpu_test.cpp).
#include "engine/vk/context.hpp"

#include <vector>

namespace snell::render {

struct MaterialCase {
  double cos_i = 1;            // conductor Fresnel and Schlick: the angle of incidence's cosine
  double n = 1, k = 0;         // the conductor's complex index n + i k, from air
  double f0 = 0.04;            // Schlick's normal-incidence reflectance
  double alpha = 0.25;         // GGX alpha (perceptual roughness squared)
  double nh = 1, nl = 1, nv = 1;  // cosines for the distribution (n.h) and the visibility (n.l, n.v)
};

struct MaterialResult {
  double conductor = 0, schlick = 0, ggx_d = 0, smith_v = 0;
};

// One dispatch over every case; the inputs are rounded to float as a shader's would be.
std::vector<MaterialResult> probe_materials(const vk::Context& ctx, const std::vector<MaterialCase>& cases);

} // namespace snell::render
