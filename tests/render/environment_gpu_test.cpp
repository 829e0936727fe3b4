// The environment seen through the camera (background pass, GPU) against a
// reference that shares no code with the renderer: the map read by OpenEXR's
// Imf::RgbaInputFile, each pixel's ray from the camera's basis and field of
// view written out here, the lookup position from OpenEXR's own
// Imf::LatLongMap / Imf::CubeMap, and a bilinear filter of this file's own.
// Proves the lat-long/cube -> Vulkan cube conversion, the cube face
// convention and the camera agree. Uses the shared assets; skips when they are
// absent (fails under SNELL_REQUIRE_ASSETS=1).
#include "engine/render/renderer.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/assets_required.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <OpenEXR/ImfArray.h>
#include <OpenEXR/ImfEnvmap.h>
#include <OpenEXR/ImfEnvmapAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfRgbaFile.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace snell::test {
namespace {

// An OpenEXR environment map as OpenEXR reads it, looked up bilinearly.
struct ReferenceEnvmap {
  explicit ReferenceEnvmap(const std::string& path) {
    Imf::RgbaInputFile file(path.c_str());
    window = file.dataWindow();
    w = window.max.x - window.min.x + 1;
    h = window.max.y - window.min.y + 1;
    pixels.resizeErase(h, w);
    file.setFrameBuffer(&pixels[0][0] - window.min.x - window.min.y * w, 1, w);
    file.readPixels(window.min.y, window.max.y);
    const auto* attr = file.header().findTypedAttribute<Imf::EnvmapAttribute>("envmap");
    cube = attr && attr->value() == Imf::ENVMAP_CUBE;
  }
  glm::dvec3 texel(int x, int y) const {
    const Imf::Rgba& p = pixels[y][x];
    return {float(p.r), float(p.g), float(p.b)};
  }
  // Bilinear around pixel centres at integer positions (OpenEXR's convention);
  // lat-long wraps in x, a cube face clamps to its own square.
  glm::dvec3 lookup(const glm::dvec3& dir) const {
    const Imath::V3f d(float(dir.x), float(dir.y), float(dir.z));
    Imath::V2f pos;
    int y_lo = 0, y_hi = h - 1;
    if (cube) {
      Imf::CubeMapFace face;
      Imath::V2f in_face;
      Imf::CubeMap::faceAndPixelPosition(d, window, face, in_face);
      pos = Imf::CubeMap::pixelPosition(face, window, in_face);
      const int side = w;
      y_lo = (int(std::floor(pos.y - window.min.y + 0.5f)) / side) * side;
      y_hi = y_lo + side - 1;
    } else {
      pos = Imf::LatLongMap::pixelPosition(window, d);
    }
    const double px = pos.x - window.min.x, py = pos.y - window.min.y;
    const int x0 = int(std::floor(px)), y0 = int(std::floor(py));
    const double fx = px - x0, fy = py - y0;
    auto tap = [&](int x, int y) {
      x = cube ? std::clamp(x, 0, w - 1) : ((x % w) + w) % w;
      return texel(x, std::clamp(y, y_lo, y_hi));
    };
    return (1 - fy) * ((1 - fx) * tap(x0, y0) + fx * tap(x0 + 1, y0)) +
           fy * ((1 - fx) * tap(x0, y0 + 1) + fx * tap(x0 + 1, y0 + 1));
  }
  Imath::Box2i window;
  int w = 0, h = 0;
  bool cube = false;
  Imf::Array2D<Imf::Rgba> pixels;
};


class EnvironmentGpuTest : public VulkanTest {
protected:
  struct Diff { double mean, p95; };

  Diff compare(const std::string& map_file, const std::string& target, bool mirror = false) {
    const std::string path = assets_ + "/openexr-images/env/" + map_file;
    auto sc = default_scene(64, 48, {"water.enabled=false", "environment.type=exr", "environment.path=" + path,
                                      "camera.position=[0,0,0]", "camera.target=" + target, "camera.fov_y_deg=70"});
    render::Renderer r(ctx(), sc);
    auto img = r.capture(0).radiance;
    const ReferenceEnvmap env(path);
    std::vector<double> d;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) {
        glm::dvec3 dir = pixel_ray(sc.camera.position, sc.camera.target, sc.camera.up, sc.camera.fov_y_deg, 64, 48, x, y);
        if (mirror) dir.x = -dir.x;
        const glm::dvec3 ref = env.lookup(dir);
        double e = 0;
        for (int c = 0; c < 3; ++c) e += std::abs(img.at(uint32_t(x), uint32_t(y), c) - ref[c]) / 3.0;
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
