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
  // a noisy machine slows both alike; the median of the pairs' ratios is the
  // figure. Outside 10% it is measured once more: a 2-core CI machine's
  // neighbours can load it for a whole measurement. A real difference fails both.
  auto measure = [&] {
    std::vector<double> ratios;
    for (int i = 0; i < 21; ++i) {
      const double t = 1.0 + i / 60.0;
      auto a = r.capture(t, render::whole_frame_mode_for(ctx()));
      auto b = r.capture(t, render::PassTimingMode::PerPassSubmit);
      EXPECT_EQ(b.timing, render::PassTimingMode::PerPassSubmit);
      EXPECT_EQ(a.passes.size(), b.passes.size());
      double s = 0;
      for (const auto& p : b.passes) {
        EXPECT_GT(p.gpu_ms, 0.0) << p.name << ": every pass is timed";
        s += p.gpu_ms;
      }
      if (i >= 2) ratios.push_back(s / a.frame_ms);  // after warm-up
    }
    std::printf("  sum of per-pass times / whole frame: %.3f (median)\n", median(ratios));
    return median(ratios);
  };
  double m = measure();
  if (std::abs(m - 1.0) > 0.10) m = measure();
  EXPECT_NEAR(m, 1.0, 0.10) << "median of (sum of per-pass times / whole-frame wall clock), measured twice";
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
  // Median of 15 back-to-back pairs; a pass outside 20% is measured up to twice
  // more, because a 2-core CI machine's neighbours can slow a pass for a whole
  // measurement (seen: 0.78, then 1.23 for the same pass). A real difference
  // fails all three.
  auto measure = [&](uint32_t k, std::string& name) {
    std::vector<double> split, alone, ratios;
    for (int i = 0; i < 15; ++i) {
      const double t = 1.0 + i / 60.0;
      auto a = r.capture(t, render::PassTimingMode::PerPassSubmit);
      auto b = r.capture(t, render::PassTimingMode::PerPassSubmit, k);
      name = b.passes[k].name;
      for (uint32_t j = 0; j < n; ++j) {
        if (j != k) {
          EXPECT_EQ(b.passes[j].gpu_ms, 0.0) << b.passes[j].name << ": only the lone pass is timed";
        }
      }
      EXPECT_GT(b.passes[k].gpu_ms, 0.0) << name;
      split.push_back(a.passes[k].gpu_ms);
      alone.push_back(b.passes[k].gpu_ms);
      ratios.push_back(a.passes[k].gpu_ms / std::max(b.passes[k].gpu_ms, 1e-9));
    }
    const double m = median(ratios);
    std::printf("  %-16s per-pass-submit %7.3f ms, alone %7.3f ms, ratio %.3f\n", name.c_str(), median(split),
                median(alone), m);
    return m;
  };
  for (uint32_t k = 0; k < n; ++k) {
    std::string name;
    double m = measure(k, name);
    for (int again = 0; again < 2 && std::abs(m - 1.0) > 0.20; ++again) m = measure(k, name);
    EXPECT_NEAR(m, 1.0, 0.20) << name << ": median of (per-pass-submit time / time alone), measured three times";
  }
}

TEST_F(ProfileTest, CpuDriversProfileByPerPassSubmission) {
  const bool cpu = ctx().properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  EXPECT_EQ(render::profiling_mode_for(ctx()) == render::PassTimingMode::PerPassSubmit,
            cpu || !ctx().features().timestamps);
  EXPECT_STREQ(render::to_string(render::PassTimingMode::PerPassSubmit), "per-pass-submit");
  EXPECT_STREQ(render::to_string(render::PassTimingMode::Timestamps), "timestamps");
  EXPECT_STREQ(render::to_string(render::PassTimingMode::None), "none");
  // An ordinary frame records queries only where they are GPU times.
  EXPECT_EQ(render::whole_frame_mode_for(ctx()),
            cpu || !ctx().features().timestamps ? render::PassTimingMode::None : render::PassTimingMode::Timestamps);
}

} // namespace
} // namespace snell::test
