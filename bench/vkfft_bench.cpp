#include "bench/fft_benches.hpp"
#include "engine/vk/memory.hpp"

#include <fmt/format.h>

#ifdef SNELL_HAVE_VKFFT
#include "bench/vkfft_adapter.hpp"
#endif

namespace snell::bench {

#ifdef SNELL_HAVE_VKFFT

std::string vkfft_version() {
  const int v = VkFFTGetVersion();
  return fmt::format("{}.{}.{}", v / 10000, (v / 100) % 100, v % 100);
}

VkfftResult bench_vkfft(const vk::Context& ctx, uint32_t n, uint32_t fields, bool inverse, VkfftFields how,
                        const BenchOptions& o) {
  SubmitTimer timer(ctx);
  uint64_t bytes = uint64_t(fields) * n * n * 2 * sizeof(float);
  vk::Buffer buffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                    VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                    vk::MemoryUse::DeviceLocal, "bench vkfft data");
  ctx.submit_and_wait([&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, buffer.get(), 0, VK_WHOLE_SIZE, 0); });

  // VkFFT keeps these pointers for the application's lifetime.
  VkPhysicalDevice physical = ctx.physical_device();
  VkDevice device = ctx.device();
  VkQueue queue = ctx.queue();
  VkCommandPool pool = timer.pool();
  VkFence fence = timer.fence();
  VkBuffer buf = buffer.get();

  VkFFTConfiguration cfg{};
  cfg.FFTdim = 2;
  cfg.size[0] = n;
  cfg.size[1] = n;
  if (how == VkfftFields::Batches)
    cfg.numberBatches = fields;
  else
    cfg.coordinateFeatures = fields;
  cfg.physicalDevice = &physical;
  cfg.device = &device;
  cfg.queue = &queue;
  cfg.commandPool = &pool;
  cfg.fence = &fence;
  cfg.buffer = &buf;
  cfg.bufferSize = &bytes;
  VkFFTApplication app{};
  if (VkFFTResult r = initializeVkFFT(&app, cfg); r != VKFFT_SUCCESS)
    return {std::nullopt, fmt::format("initializeVkFFT failed: VkFFTResult {}", int(r))};
  struct Guard {
    VkFFTApplication* a;
    ~Guard() { deleteVkFFT(a); }
  } guard{&app};
  // initializeVkFFT may have used (and left signalled) the fence.
  vkResetFences(device, 1, &fence);

  VkFFTResult append = VKFFT_SUCCESS;
  timer.record([&](VkCommandBuffer cmd) {
    VkFFTLaunchParams lp{};
    lp.commandBuffer = &cmd;
    lp.buffer = &buf;
    append = VkFFTAppend(&app, inverse ? 1 : -1, &lp);  // -1: forward, 1: inverse (unnormalised)
  });
  if (append != VKFFT_SUCCESS) return {std::nullopt, fmt::format("VkFFTAppend failed: VkFFTResult {}", int(append))};
  return {median_time(timer, o.warmup, o.runs), {}};
}

#else

std::string vkfft_version() { return "unavailable"; }
VkfftResult bench_vkfft(const vk::Context&, uint32_t, uint32_t, bool, VkfftFields, const BenchOptions&) {
  return {std::nullopt, "built without VkFFT (vkFFT.h or glslang not found at configure time)"};
}

#endif

} // namespace snell::bench
