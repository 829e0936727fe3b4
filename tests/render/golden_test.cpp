// Golden images (the default scene with sines and Gerstner waves, the FFT
// ocean, an EXR lat-long environment, the metals scene with Schlick and with
// the exact conductor Fresnel, the transparency scene at 4x MSAA, three glTF
// models from the shared assets), stored per device under
// tests/golden/<device-key>/. Regenerate with `cmake --build build --target
// update-golden` (runs this test with SNELL_UPDATE_GOLDEN=1).
// Tolerances (linear radiance), same device: max |diff| <= 0.05, at most 0.1%
// of the channels differ by more than 0.01, RMSE <= 0.002.
// A device with no goldens of its own is compared with lavapipe's
// (kReferenceDevice), looser: other rasterisers and math libraries move
// edges by a pixel and sun glints by more, so at most 2% of the channels may
// differ by more than 0.05 and RMSE <= 0.05; max |diff| is not bounded.
#include "engine/image/exr_read.hpp"
#include "engine/image/exr_write.hpp"
#include "engine/render/renderer.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/assets_required.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace snell::test {
namespace {

std::string device_key(const std::string& name) {
  std::string k;
  for (char c : name) k += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  while (k.find("--") != std::string::npos) k.erase(k.find("--"), 1);
  while (!k.empty() && k.back() == '-') k.pop_back();
  return k;
}

class GoldenTest : public VulkanTest {};

constexpr const char* kReferenceDevice = "llvmpipe-LLVM-15-0-6-256-bits";

struct Tolerance {
  double max_diff, big_diff, big_fraction, rmse;
};

void check_golden(vk::Context& ctx, const std::string& name, const std::vector<std::string>& overrides,
                  const char* scene_file = SNELL_SOURCE_DIR "/scenes/default.json") {
  auto o = overrides;
  o.push_back("render.width=160");
  o.push_back("render.height=90");
  render::Renderer r(ctx, scene::load_scene(scene_file, o));
  auto img = r.capture(0.5).radiance;
  const std::filesystem::path dir = std::filesystem::path(SNELL_SOURCE_DIR) / "tests/golden" / device_key(ctx.device_name());
  const auto file = dir / (name + ".exr");
  if (const char* u = std::getenv("SNELL_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    std::filesystem::create_directories(dir);
    image::write_exr_rgba(file, img);
    GTEST_SKIP() << "wrote " << file;
  }
  auto ref_file = file;
  Tolerance tol{0.05, 0.01, 0.001, 0.002};
  if (!std::filesystem::exists(file)) {
    ref_file = std::filesystem::path(SNELL_SOURCE_DIR) / "tests/golden" / kReferenceDevice / (name + ".exr");
    tol = {1e30, 0.05, 0.02, 0.05};
    std::printf("no golden image for device '%s' (%s): comparing with %s at the looser cross-device tolerance\n",
                ctx.device_name().c_str(), file.c_str(), ref_file.c_str());
  }
  auto ref = image::read_exr_rgba(ref_file);
  ASSERT_EQ(ref.width, img.width);
  ASSERT_EQ(ref.height, img.height);
  double max_diff = 0, se = 0;
  size_t failing = 0, n = 0;
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x)
      for (uint32_t c = 0; c < 3; ++c) {
        double d = std::abs(double(img.at(x, y, c)) - ref.at(x, y, c));
        max_diff = std::max(max_diff, d);
        se += d * d;
        failing += d > tol.big_diff;
        ++n;
      }
  EXPECT_LE(max_diff, tol.max_diff) << name;
  EXPECT_LE(double(failing) / n, tol.big_fraction) << name;
  EXPECT_LE(std::sqrt(se / n), tol.rmse) << name;
  std::printf("%s: max |diff| %.3g, %.4f%% of channels over %.3g, RMSE %.3g\n", name.c_str(), max_diff,
              100.0 * double(failing) / n, tol.big_diff, std::sqrt(se / n));
}

TEST_F(GoldenTest, DefaultSines) { check_golden(ctx(), "default-sines-160x90", {}); }
TEST_F(GoldenTest, DefaultGerstner) { check_golden(ctx(), "default-gerstner-160x90", {"water.model=gerstner"}); }
TEST_F(GoldenTest, FftOcean) {
  check_golden(ctx(), "fft-ocean-160x90", {"water.resolution=64", "water.cascades=2"},
               SNELL_SOURCE_DIR "/scenes/fft-ocean.json");
}
TEST_F(GoldenTest, LookingThrough) {  // glass refracting the gold ball behind it in screen space
  check_golden(ctx(), "looking-through-160x90", {}, SNELL_SOURCE_DIR "/scenes/looking-through.json");
}
TEST_F(GoldenTest, RoughMirrors) {
  check_golden(ctx(), "rough-mirrors-160x90", {}, SNELL_SOURCE_DIR "/scenes/rough-mirrors.json");
}
TEST_F(GoldenTest, Metals) { check_golden(ctx(), "metals-160x90", {}, SNELL_SOURCE_DIR "/scenes/metals.json"); }
TEST_F(GoldenTest, MetalsExactFresnel) {
  check_golden(ctx(), "metals-exact-160x90", {"techniques.fresnel=exact"}, SNELL_SOURCE_DIR "/scenes/metals.json");
}
TEST_F(GoldenTest, Transparency) {
  check_golden(ctx(), "transparency-160x90", {}, SNELL_SOURCE_DIR "/scenes/transparency.json");
}
TEST_F(GoldenTest, Shallows) {  // the water's reflection and refraction of the objects
  check_golden(ctx(), "shallows-160x90", {}, SNELL_SOURCE_DIR "/scenes/shallows.json");
}
TEST_F(GoldenTest, Glass) {  // single refraction with absorption, in the Kerner map
  if (assets_dir_or_empty().empty()) SNELL_ASSETS_MISSING("shared assets not found (set SNELL_ASSETS_DIR)");
  check_golden(ctx(), "glass-160x90", {}, SNELL_SOURCE_DIR "/scenes/glass.json");
}
TEST_F(GoldenTest, Harbor) {  // water, glass, metal and a mirror together
  check_golden(ctx(), "harbor-160x90", {}, SNELL_SOURCE_DIR "/scenes/harbor.json");
}
TEST_F(GoldenTest, Underwater) {  // Snell's window from below, with objects
  check_golden(ctx(), "underwater-160x90", {}, SNELL_SOURCE_DIR "/scenes/underwater.json");
}
TEST_F(GoldenTest, CubeMaps) {  // dynamic cube maps: the balls reflect the boxes, the water and each other
  check_golden(ctx(), "cube-maps-160x90", {}, SNELL_SOURCE_DIR "/scenes/cube-maps.json");
}
TEST_F(GoldenTest, GltfModels) {
  if (assets_dir_or_empty().empty()) SNELL_ASSETS_MISSING("shared assets not found (set SNELL_ASSETS_DIR)");
  check_golden(ctx(), "gltf-models-160x90", {}, SNELL_SOURCE_DIR "/scenes/gltf-models.json");
}
TEST_F(GoldenTest, GltfTextureTransform) {
  if (assets_dir_or_empty().empty()) SNELL_ASSETS_MISSING("shared assets not found (set SNELL_ASSETS_DIR)");
  check_golden(ctx(), "gltf-texture-transform-160x90", {}, SNELL_SOURCE_DIR "/scenes/gltf-texture-transform.json");
}
// One scene for each further sample model that renders well (scenes/gltf-*.json).
TEST_F(GoldenTest, GltfClearcoat) {
  if (assets_dir_or_empty().empty()) SNELL_ASSETS_MISSING("shared assets not found (set SNELL_ASSETS_DIR)");
  check_golden(ctx(), "gltf-clearcoat-160x90", {}, SNELL_SOURCE_DIR "/scenes/gltf-clearcoat.json");
}
TEST_F(GoldenTest, GltfMorph) {
  if (assets_dir_or_empty().empty()) SNELL_ASSETS_MISSING("shared assets not found (set SNELL_ASSETS_DIR)");
  check_golden(ctx(), "gltf-morph-160x90", {}, SNELL_SOURCE_DIR "/scenes/gltf-morph.json");
}
TEST_F(GoldenTest, GltfCameras) {
  if (assets_dir_or_empty().empty()) SNELL_ASSETS_MISSING("shared assets not found (set SNELL_ASSETS_DIR)");
  check_golden(ctx(), "gltf-cameras-160x90", {}, SNELL_SOURCE_DIR "/scenes/gltf-cameras.json");
}
TEST_F(GoldenTest, Wake) {  // interactive ripples behind a moving ball and round a bobbing buoy
  check_golden(ctx(), "wake-160x90", {}, SNELL_SOURCE_DIR "/scenes/wake.json");
}
TEST_F(GoldenTest, ExrLatLongEnvironment) {
  if (assets_dir_or_empty().empty()) SNELL_ASSETS_MISSING("shared assets not found (set SNELL_ASSETS_DIR)");
  check_golden(ctx(), "kerner-latlong-160x90", {}, SNELL_SOURCE_DIR "/scenes/kerner-latlong.json");
}

} // namespace
} // namespace snell::test
