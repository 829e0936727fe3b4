// The display pass (shaders/tonemap.frag) read back from the GPU: every
// display pixel is sRGB(ACES(exposure x HDR)) of the captured HDR pixel, with
// the ACES fit (Narkowicz 2015) and the sRGB curve (IEC 61966-2-1) written
// out here in double. For an _UNORM display the shader encodes; for an _SRGB
// one the attachment does (kEncodeSrgb = false). Tolerance: one 8-bit step
// (rounding of a float result; measured at most 1).
#include "engine/render/external_states.hpp"
#include "engine/render/renderer.hpp"
#include "passes/capture_pass.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace snell::test {
namespace {

double aces(double x) {
  const double a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
  return std::clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
}
double srgb(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }

class TonemapGpu : public VulkanTest {
protected:
  // Worst |display - expected| in 8-bit steps over the frame.
  int worst_step(VkFormat format, double exposure) {
    const uint32_t w = 96, h = 54;
    auto sc = default_scene(int(w), int(h), {fmt::format("render.exposure={}", exposure)});
    render::Renderer r(ctx(), sc, format);
    const auto hdr = r.capture(0.5).radiance;

    vk::ImageSpec spec{format, w, h};
    spec.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    vk::Image display(ctx(), spec, "test display");
    const render::DisplayTarget target{display.get(), spec,
                                       {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0, VK_IMAGE_LAYOUT_UNDEFINED},
                                       {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL}};
    r.display_frame(0.5, target, render::PassTimingMode::None);
    // Read the display back through the graph (capture pass, host-read final state).
    vk::Buffer rb(ctx(), VkDeviceSize(w) * h * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback,
                  "test display readback");
    graph::Graph g;
    auto img = g.import_image("display", {format, w, h}, target.final_state, target.final_state, false);
    auto buf = g.import_buffer("display_readback", {rb.size()}, {}, render::kHostRead, true);
    passes::add_capture_pass(g, img, buf, w, h);
    const auto compiled = g.compile();
    render::Executor ex(ctx());
    ex.bind_image(img, display.get(), spec);
    ex.bind_buffer(buf, rb.get());
    ctx().submit_and_wait([&](VkCommandBuffer cmd) { ex.record(g, compiled, cmd); });
    rb.invalidate();
    std::vector<uint8_t> px(size_t(w) * h * 4);
    std::memcpy(px.data(), rb.mapped(), px.size());
    const bool bgr = format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM;
    int worst = 0;
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x)
        for (uint32_t c = 0; c < 3; ++c) {
          const double expected = 255.0 * srgb(aces(exposure * hdr.at(x, y, c)));
          const uint32_t slot = bgr ? 2 - c : c;
          worst = std::max(worst, int(std::ceil(std::abs(px[(size_t(y) * w + x) * 4 + slot] - expected) - 0.5)));
        }
    return worst;
  }
};

TEST_F(TonemapGpu, UnormDisplayEncodesInTheShader) {
  for (double exposure : {1.0, 0.25}) {
    const int worst = worst_step(VK_FORMAT_R8G8B8A8_UNORM, exposure);
    std::printf("R8G8B8A8_UNORM, exposure %.2f: worst %d step(s)\n", exposure, worst);
    EXPECT_LE(worst, 1) << "exposure " << exposure;
  }
}

TEST_F(TonemapGpu, SrgbDisplayEncodesInTheAttachment) {
  const int worst = worst_step(VK_FORMAT_B8G8R8A8_SRGB, 1.0);
  std::printf("B8G8R8A8_SRGB: worst %d step(s)\n", worst);
  EXPECT_LE(worst, 1);
}

} // namespace
} // namespace snell::test
