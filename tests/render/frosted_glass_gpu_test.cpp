// Rough glass looking through the blurred backdrop (techniques.screen_refraction
// with a roughness: passes/glass_backdrop_pass.hpp's chains, object.frag's
// blurred_behind) against a double-precision quadrature of the lobe it
// stands for.
//
// Rough glass refracts the environment prefiltered at its roughness
// (env_prefilter.comp: the GGX lobe with n = v = r, l = reflect(-c, h),
// h ~ D(h) (n.h), weighted by c.l). Through the backdrop it must blur what
// is behind it by the same lobe, so that an object behind frosted glass
// blurs as the sky behind it does. The scene: a white environment (radiance
// 1), a frosted thin pane (thickness 0: light passes unbent along the view
// ray c) and behind it a black panel (a custom metal of n = 1, k = 0 under
// exact Fresnel) whose edge runs down the middle. The glass shows
// F + (1 - F) (1 - a), a the blurred coverage, against 1 without the panel;
// so a = (1 - render / render-without) / (1 - F), F exact for n = 1.5 (the
// test's own formula), against the fraction of the lobe about c, from the
// pane's point, that meets the panel (64 x 64 strata).
//
// Reported: the RMSE of that fraction over the pane's inner pixels, for the
// blurred lookup, for a sharp one (0 or 1 along c) and for the environment
// alone (0: what rough glass showed before).
#include "engine/render/renderer.hpp"
#include "tests/render/constant_env.hpp"
#include "tests/render/ggx_reference.hpp"
#include "tests/render/hidden_fraction_errors.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <fmt/format.h>

namespace snell::test::frosted_glass {
namespace {

constexpr int kW = 96, kH = 72;
constexpr double kFov = 40;
const glm::dvec3 kEye{0.3, 0.2, -3}, kTarget{0, 0, 1};
// The pane: z = 0, |x| < 1.5, |y| < 1.2. The panel: z = panel_z, x in [0, 3], |y| < 2.
constexpr double kPaneHalfW = 1.5, kPaneHalfH = 1.2;

class FrostedGlassGpuTest : public VulkanTest {
protected:
  // The pane at the roughness in the environment `env`, seen from kEye, with
  // `more` (", {object}, ...") beside it.
  image::FloatImage render_pane(const std::string& env, double roughness, const std::string& more) {
    const std::string text = fmt::format(
        R"({{ "camera": {{ "position": [{}, {}, {}], "target": [{}, {}, {}], "fov_y_deg": {} }},
             "environment": {{ "type": "exr", "path": "{}" }}, "water": {{ "enabled": false }},
             "techniques": {{ "fresnel": "exact" }}, "render": {{ "width": {}, "height": {} }},
             "objects": [ {{ "name": "pane", "shape": "plane", "size": [3, 2.4], "rotation_deg": [-90, 0, 0],
                            "material": {{ "type": "glass", "ior": 1.5, "roughness": {} }} }}{} ] }})",
        kEye.x, kEye.y, kEye.z, kTarget.x, kTarget.y, kTarget.z, kFov, env, kW, kH, roughness, more);
    return render::Renderer(ctx(), scene::load_scene_text(text, "frosted_glass.json")).capture(0.0).radiance;
  }
  // The pane, and with `panel` the black panel panel_z behind it.
  image::FloatImage render(const std::string& env, double roughness, double panel_z, bool panel) {
    return render_pane(env, roughness,
                       panel ? fmt::format(R"(, {{ "name": "panel", "shape": "plane", "size": [3, 4], "position": [1.5, 0, {}],
                                   "rotation_deg": [-90, 0, 0],
                                   "material": {{ "type": "metal", "metal": "custom", "ior_complex": [[1, 0], [1, 0], [1, 0]] }} }})",
                                           panel_z)
                             : "");
  }
};

bool hits_panel(const glm::dvec3& p, const glm::dvec3& d, double panel_z) {
  if (d.z <= 1e-12) return false;
  const glm::dvec3 q = p + d * ((panel_z - p.z) / d.z);
  return q.x >= 0 && q.x <= 3 && std::abs(q.y) <= 2;
}

// The fraction of the prefiltering lobe about the unit direction c, from p, that meets the panel.
double hidden_fraction(const glm::dvec3& p, const glm::dvec3& c, double roughness, double panel_z, int strata = 64) {
  const double a = roughness * roughness;
  // An orthonormal frame about c.
  const glm::dvec3 t = glm::normalize(glm::cross(std::abs(c.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0), c));
  const glm::dvec3 b = glm::cross(c, t);
  double all = 0, hidden = 0;
  for (int i = 0; i < strata; ++i)
    for (int j = 0; j < strata; ++j) {
      const glm::dvec3 hn = ggx_half_vector((i + 0.5) / strata, (j + 0.5) / strata, a);
      const glm::dvec3 h = hn.x * t + hn.y * b + hn.z * c;
      const glm::dvec3 l = 2 * glm::dot(c, h) * h - c;
      const double w = glm::dot(c, l);
      if (w <= 0) continue;
      all += w;
      if (hits_panel(p, l, panel_z)) hidden += w;
    }
  return all > 0 ? hidden / all : 0;
}

// Unpolarised reflectance of a dielectric of index n at cos(incidence) ci, from outside.
double fresnel(double ci, double n) {
  const double st2 = (1 - ci * ci) / (n * n);
  if (st2 >= 1) return 1;
  const double ct = std::sqrt(1 - st2);
  const double rs = (ci - n * ct) / (ci + n * ct), rp = (n * ci - ct) / (n * ci + ct);
  return 0.5 * (rs * rs + rp * rp);
}

HiddenFractionErrors compare(const image::FloatImage& with, const image::FloatImage& without, double roughness, double panel_z) {
  HiddenFractionErrors e;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const glm::dvec3 d = pixel_ray(kEye, kTarget, {0, 1, 0}, kFov, kW, kH, x, y);
      const glm::dvec3 p = kEye + d * (-kEye.z / d.z);
      if (std::abs(p.x) > kPaneHalfW - 0.15 || std::abs(p.y) > kPaneHalfH - 0.15) continue;
      const double free = without.at(x, y, 1), f = fresnel(d.z, 1.5);
      if (!(free > 0)) continue;
      const double got = (1 - with.at(x, y, 1) / free) / (1 - f);
      const double want = hidden_fraction(p, d, roughness, panel_z);
      const double sharp = hits_panel(p, d, panel_z) ? 1.0 : 0.0;
      e.add(got, want, sharp);
    }
  return e.finish();
}

TEST_F(FrostedGlassGpuTest, WhatIsBehindFrostedGlassBlursByItsLobe) {
  const FunctionEnv env("frosted_glass", [](const glm::dvec3&) { return glm::dvec3(1.0); }, 32);
  // Bounds: measured 0.0147, 0.0237, 0.0321 and 0.0547 on lavapipe
  // (kPrefilterSpread 4), with a margin.
  const struct {
    double roughness, panel_z, bound;
  } cases[] = {{0.15, 1.0, 0.025}, {0.3, 0.3, 0.035}, {0.3, 1.5, 0.045}, {0.5, 1.0, 0.08}};
  for (const auto& c : cases) {
    SCOPED_TRACE(fmt::format("roughness {}, panel {} m behind", c.roughness, c.panel_z));
    const auto with = render(env.path(), c.roughness, c.panel_z, true);
    const auto without = render(env.path(), c.roughness, c.panel_z, false);
    const HiddenFractionErrors e = compare(with, without, c.roughness, c.panel_z);
    std::printf("  roughness %.2f, panel %.1f m behind, %d pixels: RMSE of the hidden fraction %.4f blurred, %.4f sharp, "
                "%.4f environment only\n",
                c.roughness, c.panel_z, e.pixels, e.blurred, e.sharp, e.environment);
    EXPECT_GT(e.pixels, 2000);
    EXPECT_LT(e.blurred, c.bound);
    EXPECT_LT(e.blurred, 0.7 * std::min(e.sharp, e.environment));
  }
}

// An object in front of rough glass never blurs into what the glass shows
// (glass_front: glass_backdrop leaves it out of the chains). The scene: the
// white environment, a wall behind the pane that reflects it (a conductor of
// reflectance 0.998 at normal incidence, polished, so that the blur has
// something drawn to reach)
// and a small black square 1 m in front of the pane, within its outline on
// the screen. Away from the square (and its neighbouring pixels), the pane
// must show what it shows without it: the lobe's footprint there does cross
// the square's outline, so a blur that took the square in would darken it.
// Where the square hid the wall, the chains hold the environment, which the
// wall matches to within its reflectance (0.2%). Measured on lavapipe: 0.0007
// at roughness 0.3 and 0.5, against 0.40 when the chains take the square in;
// bound 0.005.
TEST_F(FrostedGlassGpuTest, AnObjectInFrontOfFrostedGlassNeverBlursIntoIt) {
  const FunctionEnv env("frosted_front", [](const glm::dvec3&) { return glm::dvec3(1.0); }, 32);
  const glm::dvec3 square{0.2, 0.1, -1.0};
  constexpr double kHalf = 0.3;
  auto scene = [&](double roughness, bool occluder) {
    const std::string wall =
        R"(, { "name": "wall", "shape": "plane", "size": [12, 12], "position": [0, 0, 1], "rotation_deg": [-90, 0, 0],
              "material": { "type": "metal", "metal": "custom", "ior_complex": [[0.05, 10], [0.05, 10], [0.05, 10]], "roughness": 0 } })";
    return render_pane(env.path(), roughness,
                       wall + (occluder ? fmt::format(R"(, {{ "name": "square", "shape": "plane", "size": [{}, {}], "position": [{}, {}, {}],
                                      "rotation_deg": [-90, 0, 0],
                                      "material": {{ "type": "metal", "metal": "custom", "ior_complex": [[1, 0], [1, 0], [1, 0]] }} }})",
                                                      2 * kHalf, 2 * kHalf, square.x, square.y, square.z)
                                        : ""));
  };
  auto covers = [&](int x, int y) {  // the square covers the pixel or a neighbour
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const glm::dvec3 d = pixel_ray(kEye, kTarget, {0, 1, 0}, kFov, kW, kH, x + dx, y + dy);
        const glm::dvec3 q = kEye + d * ((square.z - kEye.z) / d.z);
        if (std::abs(q.x - square.x) <= kHalf && std::abs(q.y - square.y) <= kHalf) return true;
      }
    return false;
  };
  for (const double roughness : {0.3, 0.5}) {
    SCOPED_TRACE(fmt::format("roughness {}", roughness));
    const auto with = scene(roughness, true), without = scene(roughness, false);
    int compared = 0, covered = 0, near = 0;
    double worst = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const glm::dvec3 d = pixel_ray(kEye, kTarget, {0, 1, 0}, kFov, kW, kH, x, y);
        const glm::dvec3 p = kEye + d * (-kEye.z / d.z);
        if (std::abs(p.x) > kPaneHalfW - 0.15 || std::abs(p.y) > kPaneHalfH - 0.15) continue;
        if (covers(x, y)) {
          ++covered;
          continue;
        }
        const glm::dvec3 q = kEye + d * ((square.z - kEye.z) / d.z);  // within 0.3 m of the square's outline
        near += std::max(std::abs(q.x - square.x), std::abs(q.y - square.y)) < kHalf + 0.3;
        ++compared;
        for (uint32_t k = 0; k < 3; ++k) {
          const double e = std::abs(double(with.at(x, y, k)) - without.at(x, y, k)) / without.at(x, y, k);
          worst = std::max(worst, e);
        }
      }
    std::printf("  roughness %.1f: %d pane pixels compared (%d near the square), %d by it; worst relative difference %.4f\n",
                roughness, compared, near, covered, worst);
    EXPECT_GT(compared, 2000);
    EXPECT_GT(near, 300);
    EXPECT_GT(covered, 150);
    EXPECT_LT(worst, 0.005);
  }
}

// glass_front is drawn only for rough glass under screen refraction: a sharp
// pane, or rough glass refracting the environment alone, has none.
TEST_F(FrostedGlassGpuTest, OnlyRoughGlassUnderScreenRefractionDrawsItsFrontFaces) {
  auto passes = [&](double roughness, bool screen) {
    const std::string text = fmt::format(
        R"({{ "camera": {{ "position": [0, 0, -3], "target": [0, 0, 1] }}, "water": {{ "enabled": false }},
             "techniques": {{ "screen_refraction": {} }}, "render": {{ "width": 32, "height": 24 }},
             "objects": [ {{ "name": "pane", "shape": "plane", "size": [3, 2.4], "rotation_deg": [-90, 0, 0],
                            "material": {{ "type": "glass", "roughness": {} }} }},
                          {{ "name": "box", "shape": "box", "position": [0, 0, 2], "material": {{ "type": "opaque" }} }} ] }})",
        screen, roughness);
    std::vector<std::string> names;
    for (const auto& p : render::Renderer(ctx(), scene::load_scene_text(text, "front.json")).capture(0.0).passes)
      names.push_back(p.name);
    return names;
  };
  auto has = [](const std::vector<std::string>& names, const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  const auto rough = passes(0.3, true), sharp = passes(0, true), alone = passes(0.3, false);
  EXPECT_TRUE(has(rough, "glass_front"));
  EXPECT_TRUE(has(rough, "glass_backdrop"));
  EXPECT_FALSE(has(sharp, "glass_front"));
  EXPECT_TRUE(has(sharp, "glass_backdrop"));
  EXPECT_FALSE(has(alone, "glass_front"));
  EXPECT_FALSE(has(alone, "glass_backdrop"));
}

} // namespace
} // namespace snell::test::frosted_glass
