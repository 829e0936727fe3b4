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
                            const graph::CompiledGraph& c, PassTimingMode mode, std::optional<uint32_t> alone) {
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
  // One submission per timed span of passes; begin() and finish() ride with
  // the first and last. Every pass is its own span unless one pass is timed alone.
  std::vector<uint32_t> span_end;  // one past each span's last pass
  if (alone && *alone < n) {
    if (*alone > 0) span_end.push_back(*alone);
    span_end.push_back(*alone + 1);
    if (*alone + 1 < n) span_end.push_back(n);
  } else {
    for (uint32_t i = 1; i <= n; ++i) span_end.push_back(i);
  }
  std::vector<double> wall(n, 0.0);
  uint32_t first = 0;
  for (uint32_t end : span_end) {
    const auto p0 = clock::now();
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      if (first == 0) executor.begin(g, c, cmd, false);
      for (uint32_t i = first; i < end; ++i) executor.record_pass(i, cmd);
      if (end == n) executor.finish(cmd);
    });
    if (end - first == 1 && (!alone || first == *alone)) wall[first] = ms_since(p0);
    first = end;
  }
  out.frame_ms = ms_since(t0);
  out.passes = executor.timings();
  for (uint32_t i = 0; i < n; ++i) out.passes[i].gpu_ms = wall[i];
  return out;
}

} // namespace snell::render
