#include "engine/render/frame_submit.hpp"


#include "engine/render/timed_submissions.hpp"

namespace snell::render {

const char* to_string(PassTimingMode m) {
  switch (m) {
    case PassTimingMode::None: return "none";
    case PassTimingMode::Timestamps: return "timestamps";
    case PassTimingMode::PerPassSubmit: return "per-pass-submit";
  }
  return "?";
}

PassTimingMode profiling_mode_for(const vk::Context& ctx) {
  const bool cpu = ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  return cpu || !ctx.features().timestamps ? PassTimingMode::PerPassSubmit : PassTimingMode::Timestamps;
}

PassTimingMode whole_frame_mode_for(const vk::Context& ctx) {
  return profiling_mode_for(ctx) == PassTimingMode::Timestamps ? PassTimingMode::Timestamps : PassTimingMode::None;
}

SubmittedFrame submit_frame(const vk::Context& ctx, Executor& executor, const graph::Graph& g,
                            const graph::CompiledGraph& c, PassTimingMode mode, std::optional<uint32_t> alone) {
  SubmittedFrame out;
  const uint32_t n = uint32_t(c.passes.size());
  if (mode != PassTimingMode::PerPassSubmit || n == 0) {
    TimedSubmissions one(ctx, 1);
    one.record(0, [&](VkCommandBuffer cmd) { executor.record(g, c, cmd, mode == PassTimingMode::Timestamps); });
    out.frame_ms = one.submit(0);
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
  const uint32_t spans = uint32_t(span_end.size());
  TimedSubmissions subs(ctx, spans);
  for (uint32_t s = 0, first = 0; s < spans; first = span_end[s++]) {
    subs.record(s, [&](VkCommandBuffer cmd) {
      if (first == 0) executor.begin(g, c, cmd, false);
      for (uint32_t i = first; i < span_end[s]; ++i) executor.record_pass(i, cmd);
      if (span_end[s] == n) executor.finish(cmd);
    });
  }
  std::vector<double> wall(n, 0.0);
  for (uint32_t s = 0, first = 0; s < spans; first = span_end[s++]) {
    const double ms = subs.submit(s);
    out.frame_ms += ms;
    if (span_end[s] - first == 1 && (!alone || first == *alone)) wall[first] = ms;
  }
  out.passes = executor.timings();
  for (uint32_t i = 0; i < n; ++i) out.passes[i].gpu_ms = wall[i];
  return out;
}

} // namespace snell::render
