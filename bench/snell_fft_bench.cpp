#include "bench/fft_benches.hpp"
#include "engine/core/median.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/frame_submit.hpp"
#include "engine/vk/memory.hpp"
#include "passes/fft_pass.hpp"

#include <cstdio>
#include <vector>

namespace snell::bench {

RunTime bench_snell_fft(const vk::Context& ctx, uint32_t n, uint32_t fields, bool inverse, const BenchOptions& o) {
  // 1 field: vec2 elements; 2 or 4: vec4 elements (two fields each) in 1 or 2 layers.
  const uint32_t per = fields == 1 ? 1 : 2, layers = fields / per;
  passes::FftPass fft(ctx, n, per);
  const VkDeviceSize bytes = fft.bytes(layers);
  vk::Buffer data(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                  vk::MemoryUse::DeviceLocal, "bench fft data");
  // Zeros: repeated unscaled transforms of real data would overflow to inf.
  ctx.submit_and_wait([&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, data.get(), 0, VK_WHOLE_SIZE, 0); });
  render::Executor exec(ctx);
  const graph::ExternalState state{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};

  graph::Graph g;
  auto in = g.import_buffer("bench_fft_data", {bytes}, state, state, true);
  fft.add(g, in, layers, inverse, "fft");
  auto compiled = g.compile();
  SubmitTimer timer(ctx);
  timer.record([&](VkCommandBuffer cmd) {
    exec.bind_buffer(in, data.get());
    exec.record(g, compiled, cmd);
  });
  auto t = median_time(timer, o.warmup, o.runs);
  if (o.per_pass) {
    // The profiling mode that is true on this device (per-pass submission on CPU drivers), medians.
    const auto mode = render::profiling_mode_for(ctx);
    std::vector<std::vector<double>> ms;
    std::vector<std::string> names;
    for (int i = 0; i < o.warmup + o.runs; ++i) {
      exec.bind_buffer(in, data.get());
      auto f = render::submit_frame(ctx, exec, g, compiled, mode);
      if (i < o.warmup) continue;
      ms.resize(f.passes.size());
      names.resize(f.passes.size());
      for (size_t k = 0; k < f.passes.size(); ++k) {
        ms[k].push_back(f.passes[k].gpu_ms);
        names[k] = f.passes[k].name;
      }
    }
    for (size_t k = 0; k < ms.size(); ++k)
      std::fprintf(stderr, "  n=%u fields=%u %s %.3f ms (%s, median)\n", n, fields, names[k].c_str(), median(ms[k]),
                   render::to_string(mode));
  }
  return t;
}

} // namespace snell::bench
