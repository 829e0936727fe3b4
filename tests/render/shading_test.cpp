// Shading checked against expected values: a flat sea under a constant
// environment of radiance L, seen from above and from below, pixel by pixel.
// The reference here shares no code with the renderer: ray directions come
// from the camera's basis and field of view written out below, Fresnel from
// its textbook forms, in double.
//   Above: Schlick with F0 = ((n - 1)/(n + 1))^2 = 0.020373 (n = 1.333):
//     pixel = (1 - F) refr + F L, refr = albedo L (the stand-in for the
//     refraction target: a deep-water albedo times the mean sky).
//   Below: inside Snell's window (angle from the vertical < asin(1/n) =
//     48.61 deg) pixel = f refr + (1 - f) L with exact dielectric f; outside
//     it, total internal reflection: pixel = refr.
// Tolerance: 1e-5 relative to L (float shading; measured 8e-9 above, 8e-7 below).
#include "engine/optics/fresnel.hpp"
#include "tests/render/constant_env.hpp"
#include "engine/render/renderer.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace snell::test {
namespace {

constexpr double kN = 1.333;
const glm::dvec3 kL{0.5, 1.0, 2.0};                 // environment radiance, per channel
const glm::dvec3 kAlbedo{0.004, 0.016, 0.024};      // the deep-water stand-in for refraction (README)
constexpr double kTol = 1e-5;

double schlick(double cos_t) {
  const double f0 = std::pow((kN - 1) / (kN + 1), 2);
  return f0 + (1 - f0) * std::pow(1 - cos_t, 5);
}

// Unpolarised reflectance from inside the water (n_i = kN, n_t = 1), cos_i > 0.
double fresnel_from_below(double cos_i) {
  const double sin_t = kN * std::sqrt(1 - cos_i * cos_i);
  if (sin_t >= 1) return 1;
  const double cos_t = std::sqrt(1 - sin_t * sin_t);
  const double rs = (kN * cos_i - cos_t) / (kN * cos_i + cos_t);
  const double rp = (cos_i - kN * cos_t) / (cos_i + kN * cos_t);
  return 0.5 * (rs * rs + rp * rp);
}

class ShadingTest : public VulkanTest {
protected:

  // Flat water at y = 0, the camera at (0, y, 0) looking straight up or down.
  image::FloatImage render(double cam_y, double fov_deg, const std::vector<std::string>& extra = {}) {
    const double target_y = cam_y > 0 ? 0.0 : 1.0;
    std::vector<std::string> set = {"water.waves=[]", "environment.type=exr", "environment.path=" + env_.path(),
                                    "environment.intensity=1",
                                    fmt::format("camera.position=[0,{},0]", cam_y),
                                    fmt::format("camera.target=[0,{},0]", target_y), "camera.up=[0,0,1]",
                                    fmt::format("camera.fov_y_deg={}", fov_deg)};
    set.insert(set.end(), extra.begin(), extra.end());
    render::Renderer r(ctx(), default_scene(kSize, kSize, set));
    return r.capture(0.0).radiance;
  }

  // Seen from above with the given techniques.fresnel overrides: every pixel
  // against (1 - F) refr + F L with F = fresnel(cos of the view angle).
  // Returns the worst error relative to L.
  template <typename F>
  double worst_from_above(const std::vector<std::string>& extra, F&& fresnel) {
    const double cam_y = 10, fov = 90;
    const auto img = render(cam_y, fov, extra);
    double worst = 0;
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        const double f = fresnel(-ray(cam_y, fov, x, y).y);  // n = +Y, v = -d
        for (int c = 0; c < 3; ++c) {
          const double expected = (1 - f) * kAlbedo[c] * kL[c] + f * kL[c];
          worst = std::max(worst, std::abs(img.at(x, y, c) - expected) / kL[c]);
        }
      }
    return worst;
  }

  // The ray through pixel (x, y) of the camera render() sets up.
  static glm::dvec3 ray(double cam_y, double fov_deg, uint32_t x, uint32_t y) {
    return pixel_ray({0, cam_y, 0}, {0, cam_y > 0 ? 0.0 : 1.0, 0}, {0, 0, 1}, fov_deg, kSize, kSize, int(x), int(y));
  }

  static constexpr uint32_t kSize = 64;
  ConstantEnv env_{"shading", kL};
};

TEST_F(ShadingTest, FromAboveSchlickFresnelOverTheView) {
  const double cam_y = 10, fov = 90;
  const auto img = render(cam_y, fov);
  double worst = 0, centre_f = 0;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::dvec3 d = ray(cam_y, fov, x, y);
      const double f = schlick(-d.y);  // n = +Y, v = -d
      for (int c = 0; c < 3; ++c) {
        const double expected = (1 - f) * kAlbedo[c] * kL[c] + f * kL[c];
        worst = std::max(worst, std::abs(img.at(x, y, c) - expected) / kL[c]);
      }
    }
  // The pixels around the centre look straight down: solve for F there.
  for (uint32_t y : {kSize / 2 - 1, kSize / 2})
    for (uint32_t x : {kSize / 2 - 1, kSize / 2}) centre_f += 0.25 * (img.at(x, y, 1) / kL[1] - kAlbedo[1]) / (1 - kAlbedo[1]);
  std::printf("from above: worst |pixel - expected| / L = %.2e; F at normal incidence %.6f\n", worst, centre_f);
  EXPECT_LE(worst, kTol);
  EXPECT_NEAR(centre_f, 0.0204, 1e-4) << "reflectance of water at normal incidence";
}

// techniques.fresnel picks the reflectance from above. The exact reference is
// engine/optics (tested against published values in tests/optics); the Cg
// form is written out here. With a 90-degree view the pixels run from normal
// incidence to 54.7 degrees, over which exact and Schlick differ by up to
// 9e-3 of L (measured): the comparison tells them apart at 1e-5.
TEST_F(ShadingTest, FromAboveEachFresnelTechnique) {
  const double exact = worst_from_above({"techniques.fresnel=exact"},
                                        [](double c) { return optics::fresnel_exact(c, kN); });
  const double cg = worst_from_above({"techniques.fresnel=cg", "techniques.cg.bias=0.1", "techniques.cg.scale=0.7",
                                      "techniques.cg.power=3"},
                                     [](double c) { return std::clamp(0.1 + 0.7 * std::pow(1 - c, 3), 0.0, 1.0); });
  const double schlick_vs_exact = worst_from_above({"techniques.fresnel=schlick"},
                                                   [](double c) { return optics::fresnel_exact(c, kN); });
  std::printf("exact %.2e, cg %.2e; schlick against the exact reference %.2e\n", exact, cg, schlick_vs_exact);
  EXPECT_LE(exact, kTol);
  EXPECT_LE(cg, kTol);
  EXPECT_GT(schlick_vs_exact, 10 * kTol) << "the test must be able to tell the techniques apart";
}

TEST_F(ShadingTest, FromBelowSnellsWindowAndTotalInternalReflection) {
  const double cam_y = -5, fov = 120;
  const auto img = render(cam_y, fov);
  const double critical = std::asin(1 / kN) * 180 / M_PI;  // 48.61 deg
  EXPECT_NEAR(critical, 48.61, 0.005);
  double worst_in = 0, worst_out = 0;
  int inside = 0, outside = 0;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::dvec3 d = ray(cam_y, fov, x, y);
      const double angle = std::acos(d.y) * 180 / M_PI;  // from the vertical
      if (std::abs(angle - critical) < 1.0) continue;   // the window's edge, between pixels
      const bool in = angle < critical;
      const double f = in ? fresnel_from_below(d.y) : 1.0;
      for (int c = 0; c < 3; ++c) {
        const double refr = kAlbedo[c] * kL[c];
        const double expected = f * refr + (1 - f) * kL[c];
        const double e = std::abs(img.at(x, y, c) - expected) / kL[c];
        (in ? worst_in : worst_out) = std::max(in ? worst_in : worst_out, e);
      }
      (in ? inside : outside)++;
    }
  std::printf("from below: %d pixels in Snell's window (worst %.2e), %d outside (worst %.2e)\n", inside, worst_in,
              outside, worst_out);
  ASSERT_GT(inside, 100);
  ASSERT_GT(outside, 100);
  EXPECT_LE(worst_in, kTol);
  EXPECT_LE(worst_out, kTol) << "outside 48.61 deg the surface reflects the water body totally";
}

} // namespace
} // namespace snell::test
