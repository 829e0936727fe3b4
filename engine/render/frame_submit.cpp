#include "engine/render/frame_submit.hpp"

#include <chrono>

namespace snell::render {

const char* to_string(PassTimingMode m) {
  return m == PassTimingMode::PerPassSubmit ? "per-pass-submit" : "timestamps";
}

PassTimingMode profiling_mode_for(const vk::Context& ctx) {
  const bool cpu = ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  return cpu || !ctx.features().timestamps ? PassTimingMode::PerPassSubmit : PassTimingMode::Timestamps;
}

SubmittedFrame submit_frame(const vk::Context& ctx, Executor& executor, const graph::Graph& g,
                            const graph::CompiledGraph& c, PassTimingMode mode) {
  using clock = std::chrono::steady_clock;
  auto ms_since = [](clock::time_point t) { return std::chrono::duration<double, std::milli>(clock::now() - t).count(); };
  SubmittedFrame out;
  const auto t0 = clock::now();
  const uint32_t n = uint32_t(c.passes.size());
  if (mode == PassTimingMode::Timestamps || n == 0) {
    ctx.submit_and_wait([&](VkCommandBuffer cmd) { executor.record(g, c, cmd); });
    out.frame_ms = ms_since(t0);
    out.passes = executor.timings();
    return out;
  }
  // One submission per pass; begin() and finish() ride with the first and last.
  std::vector<double> wall(n, 0.0);
  for (uint32_t i = 0; i < n; ++i) {
    const auto p0 = clock::now();
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      if (i == 0) executor.begin(g, c, cmd, false);
      executor.record_pass(i, cmd);
      if (i + 1 == n) executor.finish(cmd);
    });
    wall[i] = ms_since(p0);
  }
  out.frame_ms = ms_since(t0);
  out.passes = executor.timings();
  for (uint32_t i = 0; i < n; ++i) out.passes[i].gpu_ms = wall[i];
  return out;
}

} // namespace snell::render
