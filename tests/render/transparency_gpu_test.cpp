// Transparency on the GPU, in a constant environment L (the background is L)
// with no water, panes facing the camera, against references from the
// compositing equations (premultiplied over and add) applied to each pane
// rendered alone:
// - two blended panes listed near-first are drawn back to front;
// - an additive pane adds its light whatever is behind it;
// - alpha test (mask): below the cutoff the background shows, above it the pane;
// - alpha to coverage at 4x MSAA: along an alpha ramp the resolved pixel is
//   the covered fraction f of the samples. The spec leaves the mapping to the
//   implementation as long as it is monotonic: f must not fall along the ramp
//   and stays within one sample (1/4, + 0.03) of alpha. Lavapipe covers
//   ceil(4 alpha) samples away from the steps (measured: alpha 0.239 -> 1/4,
//   0.262 -> 2/4; but 0.774 -> 3/4, its last step sits a little above 3/4),
//   which is asserted there.
#include "engine/image/png_write.hpp"
#include "engine/render/renderer.hpp"
#include "tests/render/constant_env.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cmath>
#include <filesystem>

namespace snell::test::transparency {
namespace {

constexpr int kW = 48, kH = 48;
const glm::dvec3 kL(0.6, 0.8, 1.0);
const glm::dvec3 kEye(0, 0, -4), kTarget(0, 0, 0), kUp(0, 1, 0);
constexpr double kFov = 30;

class TransparencyGpuTest : public VulkanTest {
protected:
  glm::dvec3 render_centre(const std::vector<std::string>& objects) {
    return pixel(render(objects), kW / 2, kH / 2);
  }
  image::FloatImage render(std::vector<std::string> set, int msaa = 1) {
    std::vector<std::string> base = {"environment.type=exr", "environment.path=" + env_.path(), "water.model=none",
                                     "camera.position=[0,0,-4]", "camera.target=[0,0,0]", "camera.fov_y_deg=30",
                                     "render.msaa=" + std::to_string(msaa)};
    set.insert(set.begin(), base.begin(), base.end());
    render::Renderer r(ctx(), default_scene(kW, kH, set));
    return r.capture(0.0).radiance;
  }
  static glm::dvec3 pixel(const image::FloatImage& img, int x, int y) {
    return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)};
  }
  ConstantEnv env_{"transparency", kL};
};

// A pane facing the camera (a plane turned -90 about x faces -Z).
std::vector<std::string> pane(int i, double z, const std::string& colour, double alpha, const std::string& blend = "alpha") {
  const std::string o = "objects." + std::to_string(i) + ".";
  return {o + "shape=plane", o + "size=[2,2]", o + "rotation_deg=[-90,0,0]", o + "position=[0,0," + std::to_string(z) + "]",
          o + "material.type=transparent", o + "material.base_color=" + colour, o + "material.roughness=0.4",
          o + "material.alpha=" + std::to_string(alpha), o + "material.blend=" + blend};
}
std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
double max_abs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

TEST_F(TransparencyGpuTest, BlendedPanesDrawBackToFront) {
  const double a_near = 0.5, a_far = 0.6;
  const auto near = pane(0, 0.0, "[0.9,0.1,0.1]", a_near), far_alone = pane(0, 1.0, "[0.1,0.9,0.2]", a_far);
  const glm::dvec3 p_near = render_centre(near), p_far = render_centre(far_alone);
  // Premultiplied colour of each pane, from its render over L.
  const glm::dvec3 c_near = p_near - (1 - a_near) * kL, c_far = p_far - (1 - a_far) * kL;
  const glm::dvec3 want = c_near + (1 - a_near) * (c_far + (1 - a_far) * kL);
  const glm::dvec3 wrong = c_far + (1 - a_far) * (c_near + (1 - a_near) * kL);
  ASSERT_GT(max_abs(want - wrong), 0.02) << "the panes do not tell the orders apart";
  // Listed near first: the pass must sort.
  const glm::dvec3 got = render_centre(join(near, pane(1, 1.0, "[0.1,0.9,0.2]", a_far)));
  std::printf("  got (%.4f %.4f %.4f) want (%.4f %.4f %.4f) wrong order (%.4f %.4f %.4f)\n", got.x, got.y, got.z,
              want.x, want.y, want.z, wrong.x, wrong.y, wrong.z);
  EXPECT_LT(max_abs(got - want), 1e-4);
}

TEST_F(TransparencyGpuTest, AdditivePaneAddsItsLight) {
  const auto glow = pane(0, 0.0, "[1.0,0.6,0.2]", 0.7, "additive");
  const glm::dvec3 added = render_centre(glow) - kL;
  ASSERT_GT(max_abs(added), 0.05);
  const auto behind = pane(1, 1.0, "[0.1,0.2,0.9]", 0.5);
  const glm::dvec3 under = render_centre(pane(0, 1.0, "[0.1,0.2,0.9]", 0.5));
  EXPECT_LT(max_abs(render_centre(join(glow, behind)) - (under + added)), 1e-4);
}

// A 16 x 1 white texture whose alpha rises from 0 to 1 across u. It is
// magnified on the pane (16 texels over about 43 pixels), so only its first
// mip level is sampled.
class Ramp {
public:
  Ramp() : path_(std::filesystem::temp_directory_path() / ("snell_ramp_" + std::to_string(::getpid()) + ".png")) {
    std::vector<uint8_t> rgba(16 * 4, 255);
    for (int x = 0; x < 16; ++x) rgba[x * 4 + 3] = uint8_t(std::lround(255.0 * x / 15.0));
    image::write_png_srgb8(path_, 16, 1, rgba);
  }
  ~Ramp() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }
  // The texture's alpha at u (bilinear between texel centres), inside (0.05, 0.95).
  static double alpha(double u) { return std::clamp((u * 16 - 0.5) / 15, 0.0, 1.0); }

private:
  std::filesystem::path path_;
};

// u of the ramp pane at pixel (x, y): the pane spans x in [-1, 1] at z = 0, u = 0.5 + x / 2.
std::optional<double> ramp_u(int x, int y) {
  const glm::dvec3 d = pixel_ray(kEye, kTarget, kUp, kFov, kW, kH, x, y);
  const glm::dvec3 p = kEye + d * (-kEye.z / d.z);
  if (std::abs(p.x) > 0.9 || std::abs(p.y) > 0.9) return std::nullopt;
  return 0.5 + p.x / 2;
}

std::vector<std::string> ramp_pane(const std::string& texture, const std::string& mode, bool coverage) {
  return {"objects.0.shape=plane", "objects.0.size=[2,2]", "objects.0.rotation_deg=[-90,0,0]",
          "objects.0.material.type=transparent", "objects.0.material.base_color=[0.2,0.9,0.3]",
          "objects.0.material.roughness=1", "objects.0.material.texture=" + texture,
          "objects.0.material.alpha_mode=" + mode, "objects.0.material.alpha_cutoff=0.5",
          std::string("objects.0.material.alpha_to_coverage=") + (coverage ? "true" : "false")};
}

TEST_F(TransparencyGpuTest, AlphaTestCutsAtTheCutoff) {
  const Ramp ramp;
  const auto img = render(ramp_pane(ramp.path(), "mask", false));
  int cut = 0, kept = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const auto u = ramp_u(x, y);
      if (!u) continue;
      const double a = Ramp::alpha(*u), d = max_abs(pixel(img, x, y) - kL);
      if (a < 0.45) {
        EXPECT_LT(d, 1e-5) << "alpha " << a << " at " << x << "," << y << " was drawn";
        ++cut;
      }
      if (a > 0.55) {
        EXPECT_GT(d, 0.05) << "alpha " << a << " at " << x << "," << y << " was cut";
        ++kept;
      }
    }
  EXPECT_GT(cut, 100);
  EXPECT_GT(kept, 100);
}

TEST_F(TransparencyGpuTest, AlphaToCoverageCoversTheAlphaFractionOfSamples) {
  const Ramp ramp;
  const auto covered = render(ramp_pane(ramp.path(), "mask", true), 4);
  const auto solid = render(ramp_pane(ramp.path(), "opaque", false), 4);  // the pane's colour, every sample
  const bool lavapipe = ctx().device_name().find("llvmpipe") != std::string::npos;
  double worst = 0;
  int tested = 0;
  for (int y = kH / 4; y < 3 * kH / 4; y += 4) {
    double last_f = -1, last_u = -1;
    for (int x = kW - 1; x >= 0; --x) {  // +X is on the left: u grows right to left
      const auto u = ramp_u(x, y);
      if (!u || *u < 0.05 || *u > 0.95) continue;
      const glm::dvec3 c = pixel(solid, x, y), p = pixel(covered, x, y);
      int ch = 0;
      for (int k = 1; k < 3; ++k)
        if (std::abs(c[k] - kL[k]) > std::abs(c[ch] - kL[ch])) ch = k;
      ASSERT_GT(std::abs(c[ch] - kL[ch]), 0.1);
      const double f = (p[ch] - kL[ch]) / (c[ch] - kL[ch]), a = Ramp::alpha(*u);
      worst = std::max(worst, std::abs(f - a));
      EXPECT_NEAR(f, a, 0.25 + 0.03) << "u " << *u << " at " << x << "," << y;
      // Away from the steps, lavapipe's rule: its steps sit at each quarter or
      // just above it (measured: alpha 0.774 still covers 3 samples, 0.798 all 4).
      if (lavapipe && std::abs(a * 4 - std::round(a * 4)) > 0.15) {
        EXPECT_NEAR(f, std::ceil(a * 4) / 4, 1e-3) << "alpha " << a << " u " << *u << " at " << x << "," << y;
      }
      if (last_u >= 0 && *u > last_u) {
        EXPECT_GE(f, last_f - 1e-4) << "coverage fell along the ramp at x " << x;
      }
      last_f = f, last_u = *u;
      ++tested;
    }
  }
  std::printf("  %d pixels, worst |covered fraction - alpha| %.3f (one sample: 0.25)\n", tested, worst);
  EXPECT_GT(tested, 50);
}

} // namespace
} // namespace snell::test::transparency
