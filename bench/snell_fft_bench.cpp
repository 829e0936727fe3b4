#include "bench/fft_benches.hpp"
#include "engine/core/median.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/frame_submit.hpp"
#include "engine/vk/memory.hpp"
#include "passes/fft_pass.hpp"

#include <cstdio>
#include <vector>

namespace snell::bench {
namespace {

// 1 field: vec2 elements; 2 or 4: vec4 elements (two fields each) in 1 or 2 layers.
class SnellFft final : public Contender {
public:
  SnellFft(const vk::Context& ctx, uint32_t n, uint32_t fields, bool inverse)
      : ctx_(ctx), per_(fields == 1 ? 1 : 2), layers_(fields / per_), fft_(ctx, n, per_),
        data_(ctx, fft_.bytes(layers_), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
              vk::MemoryUse::DeviceLocal, "bench fft data"),
        exec_(ctx), timer_(ctx) {
    // Zeros: repeated unscaled transforms of real data would overflow to inf.
    ctx.submit_and_wait([&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, data_.get(), 0, VK_WHOLE_SIZE, 0); });
    const graph::ExternalState state{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    in_ = g_.import_buffer("bench_fft_data", {fft_.bytes(layers_)}, state, state, true);
    fft_.add(g_, in_, layers_, inverse, "fft");
    compiled_ = g_.compile();
    timer_.record([&](VkCommandBuffer cmd) {
      exec_.bind_buffer(in_, data_.get());
      exec_.record(g_, compiled_, cmd);
    });
  }
  RunTime run() override { return timer_.run(); }

  // Each pass's median over the runs after the warm-up, in the device's true profiling mode.
  void print_passes(uint32_t n, uint32_t fields, const BenchOptions& o) {
    const auto mode = render::profiling_mode_for(ctx_);
    std::vector<std::vector<double>> ms;
    std::vector<std::string> names;
    for (int i = 0; i < o.warmup + o.runs; ++i) {
      exec_.bind_buffer(in_, data_.get());
      auto f = render::submit_frame(ctx_, exec_, g_, compiled_, mode);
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

private:
  const vk::Context& ctx_;
  uint32_t per_, layers_;
  passes::FftPass fft_;
  vk::Buffer data_;
  render::Executor exec_;
  graph::Graph g_;
  graph::BufferHandle in_;
  graph::CompiledGraph compiled_;
  SubmitTimer timer_;
};

} // namespace

std::unique_ptr<Contender> prepare_snell_fft(const vk::Context& ctx, uint32_t n, uint32_t fields, bool inverse) {
  return std::make_unique<SnellFft>(ctx, n, fields, inverse);
}

void print_snell_fft_passes(const vk::Context& ctx, uint32_t n, uint32_t fields, bool inverse, const BenchOptions& o) {
  SnellFft(ctx, n, fields, inverse).print_passes(n, fields, o);
}

} // namespace snell::bench
