// Material parameters as the object passes read them: metals' R0 is the
// seed's table, their complex index reflects within 0.1 of it at normal
// incidence (the check, here per channel of the published tables),
// a custom index gives its own R0, dielectrics 0.04, a mirror reflects all.
#include "engine/objects/material_params.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace snell::objects {
namespace {
using M = scene::Material;

// The seed lecture's table, written out here (not read from the engine).
struct Row {
  M::Metal metal;
  glm::dvec3 r0;
};
const Row kSeed[] = {{M::Metal::Gold, {1.00, 0.71, 0.29}},   {M::Metal::Silver, {0.95, 0.93, 0.88}},
                     {M::Metal::Copper, {0.95, 0.64, 0.54}}, {M::Metal::Iron, {0.56, 0.57, 0.58}},
                     {M::Metal::Aluminum, {0.91, 0.92, 0.92}}};

double r0_of(double n, double k) { return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k); }

TEST(MaterialParams, MetalsUseTheSeedR0AndAnIndexThatAgrees) {
  for (const Row& row : kSeed) {
    scene::Object o;
    o.material.type = M::Type::Metal;
    o.material.metal = row.metal;
    const gpu::ObjectGpu g = object_gpu(o);
    EXPECT_EQ(g.kind.x, SNELL_MAT_METAL);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(g.f0[c], row.r0[c], 1e-6) << scene::to_string(row.metal) << " channel " << c;
      EXPECT_NEAR(r0_of(g.ior_n[c], g.ior_k[c]), row.r0[c], 0.1) << scene::to_string(row.metal) << " channel " << c;
    }
  }
}

TEST(MaterialParams, CustomIndexOpaqueMirrorAndGlass) {
  scene::Object o;
  o.material.type = M::Type::Metal;
  o.material.metal = M::Metal::Custom;
  o.material.ior_complex = {{0.2, 3.0}, {1.0, 0.0}, {3.0, 0.0}};
  gpu::ObjectGpu g = object_gpu(o);
  EXPECT_NEAR(g.f0.r, r0_of(0.2, 3.0), 1e-6);
  EXPECT_NEAR(g.f0.g, 0.0, 1e-7);  // n = 1, k = 0: no reflection
  EXPECT_NEAR(g.f0.b, 0.25, 1e-6);
  EXPECT_EQ(g.ior_n.r, 0.2f);
  EXPECT_EQ(g.ior_k.r, 3.0f);

  scene::Object d;  // opaque, metallic 0: a dielectric of n = 1.5; metallic 1: its base colour
  d.material.base_color = {0.2, 0.5, 0.9};
  EXPECT_NEAR(object_gpu(d).f0.r, 0.04, 1e-7);
  d.material.metallic = 1.0;
  EXPECT_NEAR(object_gpu(d).f0.b, 0.9, 1e-6);
  EXPECT_EQ(object_gpu(d).kind.x, SNELL_MAT_OPAQUE);

  scene::Object m;
  m.material.type = M::Type::Mirror;
  m.material.roughness = 0.7;  // a brushed mirror: reflectance 1, its roughness kept (the loader makes mirrors sharp by default)
  EXPECT_EQ(object_gpu(m).f0, glm::vec4(1, 1, 1, 0.7f));

  scene::Object gl;
  gl.material.type = M::Type::Glass;
  gl.material.ior = 1.5;
  EXPECT_NEAR(object_gpu(gl).f0.r, 0.04, 1e-7);
  EXPECT_EQ(object_gpu(gl).ior_n.w, 1.5f);
}

// What the glass fields (KHR_materials_volume, _dispersion) become for the
// shaders, against the extensions' definitions: Beer-Lambert absorption per
// metre sigma = -ln(attenuation colour) / attenuation distance, so that the
// colour is what is left after that distance; the dispersion's half-spread
// (ior - 1) 0.025 dispersion (the reading of KHR_materials_dispersion:
// 20 / Abbe number); a thin wall (thickness 0) marked by w < 0.
TEST(MaterialParams, GlassAbsorptionAndDispersionFollowTheExtensions) {
  const glm::vec4 g = glass_params(1.5, 0.6, 0.4, {0.9, 0.5, 0.2}, 2.5);
  EXPECT_NEAR(std::exp(-g.r * 2.5), 0.9, 1e-6);
  EXPECT_NEAR(std::exp(-g.g * 2.5), 0.5, 1e-6);
  EXPECT_NEAR(std::exp(-g.b * 2.5), 0.2, 1e-6);
  EXPECT_NEAR(g.w, 0.5 * 0.025 * 0.6, 1e-8);
  EXPECT_EQ(glass_params(1.5, 0.6, 0.4, {0.9, 0.5, 0.2}, 0.0), glm::vec4(0, 0, 0, g.w)) << "distance 0: none";
  EXPECT_LT(glass_params(1.5, 0.6, 0.0, {1, 1, 1}, 0.0).w, 0.0f) << "thin-walled";
}

TEST(MaterialParams, TransformAndTransparency) {
  scene::Object o;
  o.position = {1, 2, 3};
  o.rotation_deg = {0, 90, 0};
  const gpu::ObjectGpu g = object_gpu(o);
  const glm::vec4 p = g.model * glm::vec4(0, 0, 1, 1);  // +Z about y by 90: +X
  EXPECT_NEAR(p.x, 2.0f, 1e-6);
  EXPECT_NEAR(p.y, 2.0f, 1e-6);
  EXPECT_NEAR(p.z, 3.0f, 1e-6);
  EXPECT_EQ(g.base_color.a, 1.0f);
  o.material.type = M::Type::Transparent;
  o.material.alpha = 0.3;
  EXPECT_NEAR(object_gpu(o).base_color.a, 0.3f, 1e-7);
}

} // namespace
} // namespace snell::objects
