// The per-pass-submit profiling mode (engine/render/frame_submit.hpp): its
// per-pass times add up to the wall clock of the same frame submitted whole,
// and each matches its pass timed alone: the rules that make them honest on
// CPU drivers. Medians over frames, the two
// modes interleaved so that machine load hits both alike.
//
// At 1280x720 on lavapipe the sum is within 1-6% of the whole frame. At small
// sizes it is not: each separate submission costs ~0.8 ms that one submission
// hides (llvmpipe bins the next scene while it rasterizes the last, and runs
// independent compute beside it), 17% of a 640x360 frame. So the rule is
// checked where passes, not submissions, dominate.
#include "engine/core/median.hpp"
#include "engine/render/renderer.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

namespace snell::test {
namespace {

class ProfileTest : public VulkanTest {};

TEST_F(ProfileTest, PerPassTimesSumToTheFrameWallClock) {
  render::Renderer r(ctx(), default_scene(1280, 720));
  // Each pair (whole frame, then the same frame profiled) runs back to back, so
  // a noisy machine slows both alike; the median of the pairs' ratios is the figure.
  std::vector<double> ratios;
  for (int i = 0; i < 17; ++i) {
    const double t = 1.0 + i / 60.0;
    auto a = r.capture(t, render::PassTimingMode::Timestamps);
    auto b = r.capture(t, render::PassTimingMode::PerPassSubmit);
    EXPECT_EQ(b.timing, render::PassTimingMode::PerPassSubmit);
    ASSERT_EQ(a.passes.size(), b.passes.size());
    double s = 0;
    for (const auto& p : b.passes) {
      EXPECT_GT(p.gpu_ms, 0.0) << p.name << ": every pass is timed";
      s += p.gpu_ms;
    }
    // Within one profiled frame the passes account for its wall clock.
    EXPECT_LE(s, b.frame_ms * 1.0001);
    if (i >= 2) ratios.push_back(s / a.frame_ms);  // after warm-up
  }
  EXPECT_NEAR(median(ratios), 1.0, 0.10) << "median of (sum of per-pass times / whole-frame wall clock)";
}

// Splitting the frame at every pass must not change what a pass costs: each
// pass's per-pass-submit time matches the same pass timed alone (the passes
// before it in one submission, it in its own, the rest in a third) within 20%.
// Medians of back-to-back pairs, as above.
TEST_F(ProfileTest, EachPassMatchesItselfTimedAlone) {
  render::Renderer r(ctx(), default_scene(1280, 720));
  for (int i = 0; i < 2; ++i) r.capture(1.0, render::PassTimingMode::PerPassSubmit);  // warm-up
  const size_t n = r.capture(1.0, render::PassTimingMode::PerPassSubmit).passes.size();
  ASSERT_GT(n, 2u);
  for (uint32_t k = 0; k < n; ++k) {
    std::vector<double> split, alone, ratios;
    std::string name;
    for (int i = 0; i < 9; ++i) {
      const double t = 1.0 + i / 60.0;
      auto a = r.capture(t, render::PassTimingMode::PerPassSubmit);
      auto b = r.capture(t, render::PassTimingMode::PerPassSubmit, k);
      name = b.passes[k].name;
      for (uint32_t j = 0; j < n; ++j)
        if (j != k) {
          EXPECT_EQ(b.passes[j].gpu_ms, 0.0) << b.passes[j].name << ": only the lone pass is timed";
        }
      ASSERT_GT(b.passes[k].gpu_ms, 0.0) << name;
      split.push_back(a.passes[k].gpu_ms);
      alone.push_back(b.passes[k].gpu_ms);
      ratios.push_back(a.passes[k].gpu_ms / b.passes[k].gpu_ms);
    }
    const double m = median(ratios);
    std::printf("  %-16s per-pass-submit %7.3f ms, alone %7.3f ms, ratio %.3f\n", name.c_str(), median(split),
                median(alone), m);
    EXPECT_NEAR(m, 1.0, 0.20) << name << ": median of (per-pass-submit time / time alone)";
  }
}

TEST_F(ProfileTest, CpuDriversProfileByPerPassSubmission) {
  const bool cpu = ctx().properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  EXPECT_EQ(render::profiling_mode_for(ctx()) == render::PassTimingMode::PerPassSubmit,
            cpu || !ctx().features().timestamps);
  EXPECT_STREQ(render::to_string(render::PassTimingMode::PerPassSubmit), "per-pass-submit");
  EXPECT_STREQ(render::to_string(render::PassTimingMode::Timestamps), "timestamps");
}

} // namespace
} // namespace snell::test
