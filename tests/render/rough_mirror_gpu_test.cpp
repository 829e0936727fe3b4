// A rough planar mirror's blurred view (techniques.planar_mirrors with a
// roughness: passes/mirror_blur_pass.hpp, object.frag's rough_mirror_view)
// against a double-precision quadrature of its GGX lobe.
//
// The scene: a white environment (radiance 1 everywhere) and a black panel
// (a custom metal of n = 1, k = 0 under exact Fresnel: it reflects nothing)
// standing upright on a horizontal rough mirror, seen from in front, with
// the panel's foot on the mirror. At a mirror pixel the lobe of reflected
// directions l (GGX D, Smith height-correlated visibility, reflectance 1)
// carries 1 from the sky and 0 from the panel, so the panel hides the
// fraction
//   frac = int_panel f (n.l) dl / int f (n.l) dl
// of it. The renderer shows (A + B) (1 - a), a the blurred view's coverage
// and A + B the split sum's table, so 1 - render / render-without-panel is
// its estimate of frac, free of the table's own error (FuzzyGpuTest checks
// the table). The quadrature samples half vectors from D in 64 x 64 strata
// and shares no code with the renderer.
//
// Reported: the RMSE of frac over the mirror pixels in front of the panel,
// for the blurred view, for the sharp reflection (frac 0 or 1 from the one
// mirrored ray, what a view without blur shows) and for the environment
// alone (frac 0: what a rough mirror showed before it had a view).
#include "engine/render/renderer.hpp"
#include "tests/render/constant_env.hpp"
#include "tests/render/ggx_reference.hpp"
#include "tests/render/hidden_fraction_errors.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include <fmt/format.h>

namespace snell::test::rough_mirror {
namespace {

constexpr int kW = 96, kH = 72;
constexpr double kFov = 40;
const glm::dvec3 kEye{0, 1.0, -3}, kTarget{0, 0.1, 1};
// The panel: x in [-1, 1], y in [0, kPanelTop], in the plane z = kPanelZ.
constexpr double kPanelZ = 1, kPanelTop = 1.2, kMirrorHalf = 3;

class RoughMirrorGpuTest : public VulkanTest {
protected:
  image::FloatImage render(const std::string& env, double roughness, bool panel) {
    const std::string text = fmt::format(
        R"({{ "camera": {{ "position": [{}, {}, {}], "target": [{}, {}, {}], "fov_y_deg": {} }},
             "environment": {{ "type": "exr", "path": "{}" }}, "water": {{ "enabled": false }},
             "techniques": {{ "fresnel": "exact" }},
             "render": {{ "width": {}, "height": {} }},
             "objects": [ {{ "name": "mirror", "shape": "plane", "size": [6, 6], "material": {{ "type": "mirror", "roughness": {} }} }}{} ] }})",
        kEye.x, kEye.y, kEye.z, kTarget.x, kTarget.y, kTarget.z, kFov, env, kW, kH, roughness,
        panel ? R"(, { "name": "panel", "shape": "plane", "size": [2, 1.2], "position": [0, 0.6, 1], "rotation_deg": [-90, 0, 0],
                       "material": { "type": "metal", "metal": "custom", "ior_complex": [[1, 0], [1, 0], [1, 0]] } })"
              : "");
    return render::Renderer(ctx(), scene::load_scene_text(text, "rough_mirror.json")).capture(0.0).radiance;
  }
};

// Where the ray from p along unit d meets the panel, if it does.
bool hits_panel(const glm::dvec3& p, const glm::dvec3& d) {
  if (std::abs(d.z) < 1e-12) return false;
  const double t = (kPanelZ - p.z) / d.z;
  if (t <= 0) return false;
  const glm::dvec3 q = p + t * d;
  return std::abs(q.x) <= 1 && q.y >= 0 && q.y <= kPanelTop;
}

// The fraction of the GGX lobe at p (on the mirror y = 0, normal +Y) for the
// view direction v (unit, towards the eye) that the panel hides.
double hidden_fraction(const glm::dvec3& p, const glm::dvec3& v, double roughness, int strata = 64) {
  const double a = roughness * roughness, a2 = a * a, nv = v.y;
  double all = 0, hidden = 0;
  for (int i = 0; i < strata; ++i)
    for (int j = 0; j < strata; ++j) {
      const glm::dvec3 hn = ggx_half_vector((i + 0.5) / strata, (j + 0.5) / strata, a);
      const glm::dvec3 h(hn.x, hn.z, hn.y);  // the mirror's normal is +Y
      const double cos_t = hn.z;
      const double vh = glm::dot(v, h);
      if (vh <= 0) continue;
      const glm::dvec3 l = 2 * vh * h - v;
      const double nl = l.y;
      if (nl <= 0) continue;
      const double vis = 0.5 / (nl * std::sqrt(nv * nv * (1 - a2) + a2) + nv * std::sqrt(nl * nl * (1 - a2) + a2));
      const double w = 4 * vis * nl * vh / cos_t;  // f (n.l) / pdf(l)
      all += w;
      if (hits_panel(p, l)) hidden += w;
    }
  return all > 0 ? hidden / all : 0;
}

HiddenFractionErrors compare(const image::FloatImage& with, const image::FloatImage& without, double roughness) {
  HiddenFractionErrors e;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const glm::dvec3 d = pixel_ray(kEye, kTarget, {0, 1, 0}, kFov, kW, kH, x, y);
      if (d.y >= 0) continue;
      const glm::dvec3 p = kEye + d * (-kEye.y / d.y);
      // On the mirror, clear of its outline, and in front of the panel.
      if (std::abs(p.x) > kMirrorHalf - 0.2 || std::abs(p.z) > kMirrorHalf - 0.2 || p.z > kPanelZ - 0.02) continue;
      const double free = without.at(x, y, 1);
      if (!(free > 0)) continue;
      const double got = 1 - with.at(x, y, 1) / free;
      const double want = hidden_fraction(p, -d, roughness);
      const double sharp = hits_panel(p, glm::dvec3(d.x, -d.y, d.z)) ? 1.0 : 0.0;
      e.add(got, want, sharp);
    }
  return e.finish();
}

TEST_F(RoughMirrorGpuTest, TheBlurredViewFollowsTheLobeOfItsRoughness) {
  const FunctionEnv env("rough_mirror", [](const glm::dvec3&) { return glm::dvec3(1.0); }, 32);
  // Bounds: measured 0.043, 0.072 and 0.208 on lavapipe (kLobeSpread 2),
  // with a margin. The widest lobe is the worst: at roughness 0.5 it reaches
  // far outside the view's field, which holds only what the camera's
  // frustum mirrored sees, and the coarse levels' boxes are blocks of the
  // screen rather than the lobe's shape.
  const struct {
    double roughness, bound;
  } cases[] = {{0.15, 0.06}, {0.3, 0.10}, {0.5, 0.25}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.roughness);
    const auto with = render(env.path(), c.roughness, true), without = render(env.path(), c.roughness, false);
    const HiddenFractionErrors e = compare(with, without, c.roughness);
    std::printf("  roughness %.2f, %d pixels: RMSE of the hidden fraction %.4f blurred, %.4f sharp, %.4f environment only\n",
                c.roughness, e.pixels, e.blurred, e.sharp, e.environment);
    EXPECT_GT(e.pixels, 1500);
    EXPECT_LT(e.blurred, c.bound);
    EXPECT_LT(e.blurred, 0.7 * std::min(e.sharp, e.environment));
  }
}

} // namespace
} // namespace snell::test::rough_mirror
