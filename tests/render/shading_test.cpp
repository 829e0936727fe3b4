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
#include "engine/image/exr_write.hpp"
#include "engine/render/renderer.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <unistd.h>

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
  void SetUp() override {
    VulkanTest::SetUp();
    dir_ = std::filesystem::temp_directory_path() / ("snell_shading_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    image::FloatImage env(64, 32, 4);  // lat-long (width = 2 height), constant
    for (uint32_t y = 0; y < 32; ++y)
      for (uint32_t x = 0; x < 64; ++x)
        for (int c = 0; c < 3; ++c) env.at(x, y, c) = float(kL[c]);
    for (uint32_t y = 0; y < 32; ++y)
      for (uint32_t x = 0; x < 64; ++x) env.at(x, y, 3) = 1.0f;
    env_ = (dir_ / "constant.exr").string();
    image::write_exr_rgba(env_, env);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
    VulkanTest::TearDown();
  }

  // Flat water at y = 0, the camera at (0, y, 0) looking straight up or down.
  image::FloatImage render(double cam_y, double fov_deg) {
    const double target_y = cam_y > 0 ? 0.0 : 1.0;
    render::Renderer r(ctx(), default_scene(kSize, kSize,
                                            {"water.waves=[]", "environment.type=exr", "environment.path=" + env_,
                                             "environment.intensity=1",
                                             fmt::format("camera.position=[0,{},0]", cam_y),
                                             fmt::format("camera.target=[0,{},0]", target_y), "camera.up=[0,0,1]",
                                             fmt::format("camera.fov_y_deg={}", fov_deg)}));
    return r.capture(0.0).radiance;
  }

  // The ray through pixel (x, y) of the camera render() sets up.
  static glm::dvec3 ray(double cam_y, double fov_deg, uint32_t x, uint32_t y) {
    return pixel_ray({0, cam_y, 0}, {0, cam_y > 0 ? 0.0 : 1.0, 0}, {0, 0, 1}, fov_deg, kSize, kSize, int(x), int(y));
  }

  static constexpr uint32_t kSize = 64;
  std::filesystem::path dir_;
  std::string env_;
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
