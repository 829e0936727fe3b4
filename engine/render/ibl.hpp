#pragma once
// Image-based lighting of objects, the parts built on the CPU in double:
// the diffuse irradiance of the environment cube as 9 spherical-harmonic
// coefficients (Ramamoorthi and Hanrahan, An efficient representation for
// irradiance environment maps, SIGGRAPH 2001), and the split-sum BRDF table
// of GGX with Smith height-correlated masking (Karis, Real shading in Unreal
// Engine 4, SIGGRAPH 2013 course notes). The prefiltered specular cube is
// GGX importance sampling in compute (passes/env_prefilter_pass.hpp).
#include "engine/render/env_cube.hpp"

#include <array>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace snell::render {

// E(n) = sum_lm E_lm Y_lm(n): the irradiance on a surface facing n (the
// cosine-weighted integral of the radiance over its hemisphere), band-limited
// to l <= 2 (exact for radiance in bands l <= 1, within about 3% otherwise).
using Sh9 = std::array<glm::dvec3, 9>;
Sh9 sh9_irradiance(const CubeFaces& cube);
glm::dvec3 eval_sh9(const Sh9& e, const glm::dvec3& n);

// The split sum's second factor: for F = F0 A + B, the directional albedo of
// the GGX lobe (roughness = perceptual, alpha = roughness^2) seen at
// cos = n.v, as (A, B). Table of size x size, row r for roughness
// (r + 0.5) / size, column c for n.v = (c + 0.5) / size; RG, row-major.
glm::dvec2 split_sum(double n_dot_v, double roughness, uint32_t samples = 8192);
std::vector<float> brdf_table(uint32_t size, uint32_t samples = 4096);

} // namespace snell::render
