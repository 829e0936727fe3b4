// render.msaa = 4: the geometry is drawn with 4 samples per pixel and the
// background, drawn last, resolves them by their mean.
//
// A flat sea that reflects nothing (the Cg Fresnel form with bias 0 and scale
// 0: F = 0, so water pixels are the water body's constant radiance `refr`)
// under a constant sky L, seen with the horizon rolled across the image.
// Single-sampled, every pixel is either sky or water. With 4 samples the
// pixels on the water's edge are mixes (1 - f) refr + f L with f a multiple of
// 1/4: the count of covered samples over 4 (tolerance 1e-4 on f).
#include "engine/render/renderer.hpp"
#include "tests/render/constant_env.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cmath>

namespace snell::test {
namespace {

class MsaaTest : public VulkanTest {
protected:
  image::FloatImage render(int msaa) {
    render::Renderer r(ctx(), default_scene(96, 64, {"water.waves=[]", "environment.type=exr",
                                                    "environment.path=" + env_.path(), "techniques.fresnel=cg",
                                                    "techniques.cg.bias=0", "techniques.cg.scale=0",
                                                    "camera.position=[0,2,0]", "camera.target=[0,1.2,10]",
                                                    "camera.up=[0.35,1,0]", "render.msaa=" + std::to_string(msaa)}));
    return r.capture(0.0).radiance;
  }
  ConstantEnv env_{"msaa", glm::dvec3(1.0)};
};

TEST_F(MsaaTest, EdgePixelsAreTheMeanOfFourSamples) {
  int mixed[2] = {0, 0}, sky[2] = {0, 0}, water[2] = {0, 0};
  double worst_quantum = 0;
  for (int k = 0; k < 2; ++k) {
    const auto img = render(k == 0 ? 1 : 4);
    // refr: the water body's radiance, read where the image is surely water (bottom centre).
    const double refr = img.at(48, 63, 1), l = 1.0;
    ASSERT_LT(refr, 0.1);
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t x = 0; x < img.width; ++x) {
        const double f = (img.at(x, y, 1) - refr) / (l - refr);  // the sky's share of the pixel
        if (f > 1 - 1e-4) ++sky[k];
        else if (f < 1e-4) ++water[k];
        else {
          ++mixed[k];
          if (k == 1) worst_quantum = std::max(worst_quantum, std::abs(f * 4 - std::round(f * 4)) / 4);
        }
      }
  }
  std::printf("  1 sample: %d sky, %d water, %d mixed; 4 samples: %d sky, %d water, %d mixed "
              "(worst distance of f from a quarter %.1e)\n",
              sky[0], water[0], mixed[0], sky[1], water[1], mixed[1], worst_quantum);
  EXPECT_EQ(mixed[0], 0) << "single-sampled, a pixel is sky or water";
  EXPECT_GT(sky[0], 500);
  EXPECT_GT(water[0], 500);
  EXPECT_GT(mixed[1], 32) << "the rolled edge crosses the 96-pixel-wide image";
  EXPECT_LE(worst_quantum, 1e-4) << "each edge pixel is the mean of 4 samples";
}

} // namespace
} // namespace snell::test
