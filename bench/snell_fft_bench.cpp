#include "bench/fft_benches.hpp"
#include "engine/core/median.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/frame_submit.hpp"
#include "engine/render/upload.hpp"
#include "engine/vk/memory.hpp"
#include "passes/fft_pass.hpp"

#include <cstdio>
#include <vector>

namespace snell::bench {

RunTime bench_snell_fft(const vk::Context& ctx, uint32_t n, uint32_t layers, bool inverse, const BenchOptions& o) {
  passes::FftPass fft(ctx, n);
  const vk::ImageSpec spec{VK_FORMAT_R32G32B32A32_SFLOAT, n, n, layers, 1, VK_SAMPLE_COUNT_1_BIT, false,
                           VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
  vk::Image image(ctx, spec, "bench fft data");
  render::Executor exec(ctx);
  // Zeros: repeated unscaled transforms of real data would overflow to inf.
  const graph::ExternalState state{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                   VK_IMAGE_LAYOUT_GENERAL};
  std::vector<float> zeros(size_t(layers) * n * n * 4, 0.0f);
  render::upload_image(ctx, exec, image, zeros.data(), zeros.size() * sizeof(float), state);

  graph::Graph g;
  auto in = g.import_image("bench_fft_data", {spec.format, n, n, layers}, state, state, true);
  fft.add(g, in, layers, inverse, "fft");
  auto compiled = g.compile();
  SubmitTimer timer(ctx);
  timer.record([&](VkCommandBuffer cmd) {
    exec.bind_image(in, image.get(), spec);
    exec.record(g, compiled, cmd);
  });
  auto t = median_time(timer, o.warmup, o.runs);
  if (o.per_pass) {
    // The profiling mode that is true on this device (per-pass submission on CPU drivers), medians.
    const auto mode = render::profiling_mode_for(ctx);
    std::vector<std::vector<double>> ms;
    std::vector<std::string> names;
    for (int i = 0; i < o.warmup + o.runs; ++i) {
      exec.bind_image(in, image.get(), spec);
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
      std::fprintf(stderr, "  n=%u layers=%u %s %.3f ms (%s, median)\n", n, layers, names[k].c_str(), median(ms[k]),
                   render::to_string(mode));
  }
  return t;
}

} // namespace snell::bench
