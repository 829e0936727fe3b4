// The first frame through the graph: finite and non-constant, deterministic,
// validation clean, and only the passes a scene needs.
#include "engine/render/renderer.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <algorithm>

namespace snell::test {
namespace {

class RendererTest : public VulkanTest {};

std::vector<std::string> names(const std::vector<render::PassTiming>& p) {
  std::vector<std::string> out;
  for (auto& x : p) out.push_back(x.name);
  return out;
}

TEST_F(RendererTest, DefaultSceneIsFiniteAndNotConstant) {
  render::Renderer r(ctx(), default_scene(160, 90));
  auto cap = r.capture(0.0);
  ASSERT_EQ(cap.radiance.width, 160u);
  auto s = rgb_stats(cap.radiance);
  EXPECT_TRUE(s.finite);
  EXPECT_GT(s.stddev, 0.01) << "image is (nearly) constant: mean " << s.mean;
  EXPECT_GT(s.min, -1e-6) << "radiance must be non-negative";
  // The top row is sky, the bottom row is water: the sky is brighter than the water under it.
  double top = 0, bottom = 0;
  for (uint32_t x = 0; x < 160; ++x) { top += cap.radiance.at(x, 0, 1); bottom += cap.radiance.at(x, 89, 1); }
  EXPECT_GT(top, bottom);
}

TEST_F(RendererTest, SameCommandGivesSamePixels) {
  render::Renderer a(ctx(), default_scene(96, 64));
  render::Renderer b(ctx(), default_scene(96, 64));
  auto x = a.capture(1.25), y = b.capture(1.25), z = a.capture(1.25);
  EXPECT_EQ(x.radiance.data, y.radiance.data);
  EXPECT_EQ(x.radiance.data, z.radiance.data);
  auto later = a.capture(2.5);
  EXPECT_NE(x.radiance.data, later.radiance.data) << "time must move the water";
}

TEST_F(RendererTest, HeadlessCullsTheDisplayPassAndDumpsIt) {
  render::Renderer r(ctx(), default_scene(64, 32));
  auto cap = r.capture(0.0);
  EXPECT_EQ(cap.culled, std::vector<std::string>{"tonemap"});
  auto scheduled = names(cap.passes);
  EXPECT_EQ(scheduled, (std::vector<std::string>{"water_waves", "water_waves_copy", "water_grid", "water_surface", "background", "capture"}));
  EXPECT_NE(cap.dot.find("tonemap"), std::string::npos);
  EXPECT_NE(cap.dot.find("culled"), std::string::npos);
}

TEST_F(RendererTest, SceneWithoutWaterDeclaresNoWaterPasses) {
  render::Renderer r(ctx(), default_scene(64, 32, {"water.enabled=false"}));
  auto cap = r.capture(0.0);
  auto scheduled = names(cap.passes);
  EXPECT_EQ(scheduled, (std::vector<std::string>{"background", "capture"}));
  for (auto& c : cap.culled) EXPECT_EQ(c.find("water"), std::string::npos) << c;
}

TEST_F(RendererTest, ProjectedGridIsReportedAndSkippedWhenWaterIsOutOfView) {
  render::Renderer r(ctx(), default_scene(64, 32));
  auto cap = r.capture(0.0);
  EXPECT_TRUE(cap.grid_visible);
  EXPECT_GT(cap.grid_on_screen, 0.3);
  // Looking straight up with a narrow field of view: the frustum misses the water volume.
  render::Renderer up(ctx(), default_scene(64, 32, {"camera.position=[0,5,0]", "camera.target=[0,10,0.001]",
                                                    "camera.fov_y_deg=20"}));
  auto c2 = up.capture(0.0);
  EXPECT_FALSE(c2.grid_visible);
  auto scheduled = names(c2.passes);
  EXPECT_EQ(scheduled, (std::vector<std::string>{"background", "capture"}));
}

TEST_F(RendererTest, TransientImagesArePooledAcrossFrames) {
  render::Renderer r(ctx(), default_scene(64, 32));
  r.capture(0.0);
  size_t after_one = r.executor().pooled_image_count();
  for (int i = 1; i < 4; ++i) r.capture(i / 60.0);
  EXPECT_EQ(r.executor().pooled_image_count(), after_one);
  EXPECT_GT(after_one, 0u);
}

TEST_F(RendererTest, HugeTimeStaysFinite) {
  render::Renderer r(ctx(), default_scene(64, 32));
  EXPECT_TRUE(rgb_stats(r.capture(1e7).radiance).finite);
}

TEST_F(RendererTest, GerstnerModelRenders) {
  render::Renderer r(ctx(), default_scene(64, 32, {"water.model=gerstner"}));
  auto s = rgb_stats(r.capture(0.5).radiance);
  EXPECT_TRUE(s.finite);
  EXPECT_GT(s.stddev, 0.01);
}

TEST_F(RendererTest, FftOceanRendersWithItsPasses) {
  render::Renderer r(ctx(), default_scene(96, 54, {"water.model=fft", "water.resolution=64"}));
  auto cap = r.capture(3.0);
  auto s = rgb_stats(cap.radiance);
  EXPECT_TRUE(s.finite);
  EXPECT_GT(s.stddev, 0.01);
  EXPECT_EQ(names(cap.passes), (std::vector<std::string>{"ocean_spectrum", "ocean_fft_rows", "ocean_fft_cols",
                                                         "ocean_combine", "ocean_combine_copy", "water_grid", "water_surface", "background",
                                                         "capture"}));
}

TEST_F(RendererTest, FftCascadesEachGetTheirPasses) {
  render::Renderer r(ctx(), default_scene(64, 32, {"water.model=fft", "water.resolution=32", "water.cascades=3"}));
  auto cap = r.capture(1e7);
  EXPECT_TRUE(rgb_stats(cap.radiance).finite);
  auto scheduled = names(cap.passes);
  for (auto c : {"_c0", "_c1", "_c2"})
    EXPECT_NE(std::find(scheduled.begin(), scheduled.end(), std::string("ocean_combine") + c), scheduled.end()) << c;
}

TEST_F(RendererTest, CameraUnderWaterAndStraightDownStayFinite) {
  for (auto cam : {std::vector<std::string>{"camera.position=[0,-1,0]", "camera.target=[0,0,10]"},
                   std::vector<std::string>{"camera.position=[0,0,0]", "camera.target=[0,0,10]"},
                   std::vector<std::string>{"camera.position=[0,5,0]", "camera.target=[0,0,0.001]"},
                   std::vector<std::string>{"camera.position=[0,5,0]", "camera.target=[0,10,0.001]"}}) {
    render::Renderer r(ctx(), default_scene(48, 32, cam));
    EXPECT_TRUE(rgb_stats(r.capture(0.0).radiance).finite) << cam[0] << " " << cam[1];
  }
}

} // namespace
} // namespace snell::test
