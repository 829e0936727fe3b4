// Golden images of the default scene, stored per device under
// tests/golden/<device-key>/. Regenerate with `cmake --build build --target
// update-golden` (runs this test with SNELL_UPDATE_GOLDEN=1).
// Tolerances (linear radiance): max |diff| <= 0.05, at most 0.1% of the
// channels differ by more than 0.01, RMSE <= 0.002.
#include "engine/image/exr_read.hpp"
#include "engine/image/exr_write.hpp"
#include "engine/render/renderer.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cctype>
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

void check_golden(vk::Context& ctx, const std::string& name, const std::vector<std::string>& overrides) {
  render::Renderer r(ctx, default_scene(160, 90, overrides));
  auto img = r.capture(0.5).radiance;
  const std::filesystem::path dir = std::filesystem::path(SNELL_SOURCE_DIR) / "tests/golden" / device_key(ctx.device_name());
  const auto file = dir / (name + ".exr");
  if (const char* u = std::getenv("SNELL_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    std::filesystem::create_directories(dir);
    image::write_exr_rgba(file, img);
    GTEST_SKIP() << "wrote " << file;
  }
  if (!std::filesystem::exists(file))
    GTEST_SKIP() << "no golden image for device '" << ctx.device_name() << "' (" << file
                 << "); create it with: cmake --build build --target update-golden";
  auto ref = image::read_exr_rgba(file);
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
        failing += d > 0.01;
        ++n;
      }
  EXPECT_LE(max_diff, 0.05) << name;
  EXPECT_LE(double(failing) / n, 0.001) << name;
  EXPECT_LE(std::sqrt(se / n), 0.002) << name;
}

TEST_F(GoldenTest, DefaultSines) { check_golden(ctx(), "default-sines-160x90", {}); }
TEST_F(GoldenTest, DefaultGerstner) { check_golden(ctx(), "default-gerstner-160x90", {"water.model=gerstner"}); }

} // namespace
} // namespace snell::test
