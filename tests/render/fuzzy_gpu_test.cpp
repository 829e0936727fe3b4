// Fuzzy reflection and refraction (material.roughness on glass and mirrors,
// shaders/object.frag): rough glass reflects and refracts the GGX-prefiltered
// environment at its roughness's level; a rough mirror is a metal of
// reflectance 1 (the prefiltered environment by the split sum, and the sun's
// lobe), and a rough plane mirror shows its blurred mirrored view over that.
// - energy: in a constant environment L a rough glass ball (no absorption)
//   shows F L + (1 - F) L = L, and a rough mirror ball L (A + B), the split
//   sum's albedo of reflectance 1, computed here by quadrature;
// - blur: in an environment with a sharp horizon (bright above, dark below)
//   the spread of a glass ball's pixels falls as its roughness rises, and
//   their mean stays;
// - a plane mirror with a roughness blurs its mirrored view (its chain's
//   passes), and a sharp one does not (rough_mirror_gpu_test.cpp measures
//   the blur against the GGX lobe).
#include "engine/render/renderer.hpp"
#include "tests/render/constant_env.hpp"
#include "tests/render/ggx_reference.hpp"
#include "tests/render/ray_sphere.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>

namespace snell::test {
namespace {

const glm::dvec3 kEye{0, 0, -4};
constexpr int kSize = 48;

class FuzzyGpuTest : public VulkanTest {
protected:
  image::FloatImage ball(const std::string& env, const std::string& material) {
    const std::string text = fmt::format(
        R"({{ "camera": {{ "position": [0, 0, -4], "target": [0, 0, 0], "fov_y_deg": 34 }},
             "environment": {{ "type": "exr", "path": "{}" }}, "water": {{ "enabled": false }},
             "render": {{ "width": {}, "height": {} }},
             "objects": [ {{ "name": "ball", "shape": "sphere", "radius": 1, "position": [0, 0, 0], "material": {} }} ] }})",
        env, kSize, kSize, material);
    return render::Renderer(ctx(), scene::load_scene_text(text, "fuzzy.json")).capture(0.0).radiance;
  }
  // The pixels of the ball clear of its outline, channel 1 (green).
  template <class F> void each_ball_pixel(F&& f) {
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const glm::dvec3 d = pixel_ray(kEye, {0, 0, 0}, {0, 1, 0}, 34, kSize, kSize, x, y);
        const auto t = hit_sphere(kEye, d, {0, 0, 0}, 1.0);
        if (!t) continue;
        const glm::dvec3 n = glm::normalize(kEye + d * *t);
        if (glm::dot(n, -d) < 0.3) continue;
        f(x, y, glm::dot(n, -d));
      }
  }
};

TEST_F(FuzzyGpuTest, RoughSurfacesKeepTheEnergyOfAConstantEnvironment) {
  const glm::dvec3 L{0.5, 0.5, 0.5};
  const FunctionEnv env("fuzzy_const", [&](const glm::dvec3&) { return L; }, 64);
  const auto glass = ball(env.path(), R"({ "type": "glass", "ior": 1.5, "thickness": 2, "roughness": 0.5 })");
  const auto mirror = ball(env.path(), R"({ "type": "mirror", "roughness": 0.5 })");
  double worst_glass = 0, worst_mirror = 0;
  int n = 0;
  each_ball_pixel([&](int x, int y, double nv) {
    ++n;
    worst_glass = std::max(worst_glass, std::abs(glass.at(x, y, 1) - L.y) / L.y);
    const glm::dvec2 ab = ggx_lobe_albedo(nv, 0.5, 200, 100);  // reflectance 1: A + B
    const double want = L.y * (ab.x + ab.y);
    worst_mirror = std::max(worst_mirror, std::abs(mirror.at(x, y, 1) - want) / want);
  });
  std::printf("  %d pixels: rough glass worst relative error %.3g against L, rough mirror %.3g against L (A + B)\n", n,
              worst_glass, worst_mirror);
  EXPECT_GT(n, 500);
  EXPECT_LT(worst_glass, 0.01);
  EXPECT_LT(worst_mirror, 0.04);  // the 32x32 BRDF table, bilinear, against the quadrature
}

TEST_F(FuzzyGpuTest, RougherGlassBlursTheHorizonAndKeepsItsMean) {
  const FunctionEnv env("fuzzy_step", [](const glm::dvec3& d) { return glm::dvec3(d.y > 0 ? 1.0 : 0.1); }, 128);
  double last_spread = 1e30, first_mean = 0;
  for (const char* r : {"0", "0.3", "0.7"}) {
    SCOPED_TRACE(r);
    const auto img = ball(env.path(), fmt::format(R"({{ "type": "glass", "ior": 1.5, "thickness": 2, "roughness": {} }})", r));
    double sum = 0, sum2 = 0;
    int n = 0;
    each_ball_pixel([&](int x, int y, double) {
      const double v = img.at(x, y, 1);
      sum += v, sum2 += v * v, ++n;
    });
    const double mean = sum / n, spread = std::sqrt(std::max(sum2 / n - mean * mean, 0.0));
    std::printf("  roughness %s: mean %.4f, spread %.4f over %d pixels\n", r, mean, spread, n);
    EXPECT_LT(spread, 0.9 * last_spread);
    if (first_mean == 0) first_mean = mean;
    EXPECT_NEAR(mean, first_mean, 0.1 * first_mean);
    last_spread = spread;
  }
}

TEST_F(FuzzyGpuTest, OnlyARoughPlaneMirrorBlursItsMirroredView) {
  const FunctionEnv env("fuzzy_passes", [](const glm::dvec3&) { return glm::dvec3(0.5); }, 16);
  auto passes = [&](const std::string& roughness) {
    const std::string text = fmt::format(
        R"({{ "camera": {{ "position": [0, 1, -4], "target": [0, 0, 0] }}, "environment": {{ "type": "exr", "path": "{}" }},
             "water": {{ "enabled": false }}, "render": {{ "width": 32, "height": 24 }},
             "objects": [ {{ "name": "m", "shape": "plane", "size": [2, 2], "material": {{ "type": "mirror"{} }} }},
                          {{ "name": "b", "shape": "sphere", "radius": 0.3, "position": [0, 0.5, 0] }} ] }})",
        env.path(), roughness);
    render::Renderer r(ctx(), scene::load_scene_text(text, "fuzzy.json"));
    std::set<std::string> names;
    for (const auto& p : r.capture(0.0).passes) names.insert(p.name);
    return names;
  };
  const auto sharp = passes("");  // mirrors are sharp unless a roughness is given
  EXPECT_TRUE(sharp.count("mirror0_view"));
  EXPECT_FALSE(sharp.count("mirror0/blur_base"));
  const auto rough = passes(R"(, "roughness": 0.2)");
  EXPECT_TRUE(rough.count("mirror0_view"));
  EXPECT_TRUE(rough.count("mirror0/blur_base"));
  EXPECT_TRUE(rough.count("mirror0/mip1"));
  EXPECT_TRUE(rough.count("mirror0/mip5"));  // 32 x 24: mips down to 1 x 1
  EXPECT_FALSE(rough.count("mirror0/mip6"));
}

// Numerical stability of the blurred lookups: a rough plane mirror seen
// from on its own plane and grazing, and rough glass (frosted pane and
// ball, screen refraction over another object) with the camera inside the
// ball and grazing the pane. No pixel is NaN or Inf.
TEST_F(FuzzyGpuTest, TheBlurredLookupsStayFiniteOnExtremeViews) {
  const FunctionEnv env("fuzzy_finite", [](const glm::dvec3& d) { return glm::dvec3(d.y > 0 ? 1.0 : 0.2); }, 32);
  auto render_at = [&](const std::string& eye, const std::string& target) {
    const std::string text = fmt::format(
        R"({{ "camera": {{ "position": {}, "target": {} }}, "environment": {{ "type": "exr", "path": "{}" }},
             "water": {{ "enabled": false }}, "render": {{ "width": 48, "height": 32 }},
             "objects": [ {{ "name": "m", "shape": "plane", "size": [4, 4], "material": {{ "type": "mirror", "roughness": 0.4 }} }},
                          {{ "name": "pane", "shape": "plane", "size": [1, 1], "position": [0, 0.6, 1], "rotation_deg": [-90, 0, 0],
                             "material": {{ "type": "glass", "roughness": 0.3 }} }},
                          {{ "name": "ball", "shape": "sphere", "radius": 0.5, "position": [1, 0.6, 0],
                             "material": {{ "type": "glass", "ior": 1.5, "thickness": 1, "roughness": 0.6, "dispersion": 2 }} }},
                          {{ "name": "b", "shape": "box", "size": [0.4, 0.4, 0.4], "position": [0, 0.2, 2] }} ] }})",
        eye, target, env.path());
    return render::Renderer(ctx(), scene::load_scene_text(text, "fuzzy_finite.json")).capture(0.0).radiance;
  };
  const std::pair<const char*, const char*> views[] = {
      {"[0, 0, -3]", "[0, 0, 2]"},        // on the mirror's plane
      {"[0, 0.001, -3]", "[0, 0, 2]"},    // grazing it
      {"[1, 0.6, 0]", "[0, 0.6, 2]"},     // inside the rough ball
      {"[-2, 0.6, 1]", "[2, 0.6, 1]"},    // along the pane's plane
      {"[0, 2, 0]", "[0, 0, 0.01]"}};     // straight down onto the mirror
  for (const auto& [eye, target] : views) {
    SCOPED_TRACE(eye);
    EXPECT_TRUE(rgb_stats(render_at(eye, target)).finite);
  }
}

} // namespace
} // namespace snell::test
