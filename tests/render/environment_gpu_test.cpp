// The environment seen through the camera (background pass, GPU) against the
// double-precision CPU lookup of the OpenEXR map along each pixel's ray
// (OpenEXR's envmap conventions, engine/image/envmap_dirs). Proves the
// lat-long/cube -> Vulkan cube conversion, the cube face convention and the
// camera agree. Uses the shared assets; skips when they are absent.
#include "engine/image/exr_read.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/env_cube.hpp"
#include "engine/render/renderer.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/assets_required.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace snell::test {
namespace {

class EnvironmentGpuTest : public VulkanTest {
protected:
  struct Diff { double mean, p95; };

  Diff compare(const std::string& map_file, const std::string& target, bool mirror = false) {
    const std::string path = assets_ + "/openexr-images/env/" + map_file;
    auto sc = default_scene(64, 48, {"water.enabled=false", "environment.type=exr", "environment.path=" + path,
                                      "camera.position=[0,0,0]", "camera.target=" + target, "camera.fov_y_deg=70"});
    render::Renderer r(ctx(), sc);
    auto img = r.capture(0).radiance;
    auto env = image::read_envmap(path);
    auto cam = render::camera_matrices(sc.camera, 64.0 / 48.0);
    auto inv = glm::inverse(cam.view_proj);
    std::vector<double> d;
    for (uint32_t y = 0; y < 48; ++y)
      for (uint32_t x = 0; x < 64; ++x) {
        glm::dvec4 p = inv * glm::dvec4((x + 0.5) / 32.0 - 1.0, (y + 0.5) / 24.0 - 1.0, 0.0, 1.0);
        glm::dvec3 dir = glm::normalize(glm::dvec3(p) / p.w - sc.camera.position);
        if (mirror) dir.x = -dir.x;
        auto ref = render::sample_envmap_bilinear(env, dir);
        double e = 0;
        for (int c = 0; c < 3; ++c) e += std::abs(img.at(x, y, c) - ref[c]) / 3.0;
        d.push_back(e);
      }
    std::sort(d.begin(), d.end());
    double mean = 0;
    for (double v : d) mean += v / d.size();
    return {mean, d[d.size() * 95 / 100]};
  }

  void SetUp() override {
    VulkanTest::SetUp();
    assets_ = assets_dir_or_empty();
    if (assets_.empty()) SNELL_ASSETS_MISSING("shared assets not found (set SNELL_ASSETS_DIR); skipping env-map tests");
  }
  std::string assets_;
};

// Tolerance: the cube resampling and GPU bilinear filtering blur edges of the
// map's labels by about a texel; mean |diff| < 0.03, 95th percentile < 0.15
// (values are ~0..1). A mirrored lookup must be clearly worse.
TEST_F(EnvironmentGpuTest, LatLongOrientationMatchesCpuLookup) {
  for (auto target : {"[1,0,0]", "[-1,0,0]", "[0,0,1]", "[0,0,-1]", "[0.01,1,0]", "[0.01,-1,0]"}) {
    auto d = compare("OrientationLatLong.exr", target);
    EXPECT_LT(d.mean, 0.03) << target;
    EXPECT_LT(d.p95, 0.15) << target;
    auto m = compare("OrientationLatLong.exr", target, true);
    EXPECT_GT(m.mean, 2 * d.mean + 0.005) << "mirrored lookup should not match, target " << target;
  }
}

TEST_F(EnvironmentGpuTest, CubeOrientationMatchesCpuLookup) {
  for (auto target : {"[1,0,0]", "[0,0,-1]", "[0.01,1,0]", "[0.01,-1,0]"}) {
    auto d = compare("OrientationCube.exr", target);
    EXPECT_LT(d.mean, 0.03) << target;
    EXPECT_LT(d.p95, 0.15) << target;
  }
}

TEST_F(EnvironmentGpuTest, SeamsOfWavyLinesAreInvisible) {
  // Across the lat-long seam (longitude +-pi, looking along -Z) and cube edges.
  auto a = compare("WavyLinesLatLong.exr", "[0,0,-1]");
  EXPECT_LT(a.mean, 0.03);
  auto b = compare("WavyLinesCube.exr", "[1,1,1]");
  EXPECT_LT(b.mean, 0.03);
}

} // namespace
} // namespace snell::test
