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

namespace {

// VkFFT keeps pointers to the handles below for the application's lifetime,
// so a VkfftRun stays where it was made (held by its unique_ptr).
class VkfftRun final : public Contender {
public:
  VkfftRun(const vk::Context& ctx, uint32_t n, uint32_t fields)
      : timer_(ctx), bytes_(uint64_t(fields) * n * n * 2 * sizeof(float)),
        buffer_(ctx, bytes_, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                vk::MemoryUse::DeviceLocal, "bench vkfft data"),
        physical_(ctx.physical_device()), device_(ctx.device()), queue_(ctx.queue()), pool_(timer_.pool()),
        fence_(timer_.fence()), buf_(buffer_.get()) {
    ctx.submit_and_wait([&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, buffer_.get(), 0, VK_WHOLE_SIZE, 0); });
  }
  VkfftRun(const VkfftRun&) = delete;
  VkfftRun& operator=(const VkfftRun&) = delete;
  ~VkfftRun() override {
    if (initialised_) deleteVkFFT(&app_);
  }

  // Empty on success, else why not.
  std::string init(uint32_t n, uint32_t fields, bool inverse, VkfftFields how) {
    VkFFTConfiguration cfg{};
    cfg.FFTdim = 2;
    cfg.size[0] = n;
    cfg.size[1] = n;
    if (how == VkfftFields::Batches)
      cfg.numberBatches = fields;
    else
      cfg.coordinateFeatures = fields;
    cfg.physicalDevice = &physical_;
    cfg.device = &device_;
    cfg.queue = &queue_;
    cfg.commandPool = &pool_;
    cfg.fence = &fence_;
    cfg.buffer = &buf_;
    cfg.bufferSize = &bytes_;
    if (VkFFTResult r = initializeVkFFT(&app_, cfg); r != VKFFT_SUCCESS)
      return fmt::format("initializeVkFFT failed: VkFFTResult {}", int(r));
    initialised_ = true;
    // initializeVkFFT may have used (and left signalled) the fence.
    vkResetFences(device_, 1, &fence_);
    VkFFTResult append = VKFFT_SUCCESS;
    timer_.record([&](VkCommandBuffer cmd) {
      VkFFTLaunchParams lp{};
      lp.commandBuffer = &cmd;
      lp.buffer = &buf_;
      append = VkFFTAppend(&app_, inverse ? 1 : -1, &lp);  // -1: forward, 1: inverse (unnormalised)
    });
    if (append != VKFFT_SUCCESS) return fmt::format("VkFFTAppend failed: VkFFTResult {}", int(append));
    return {};
  }
  RunTime run() override { return timer_.run(); }

private:
  SubmitTimer timer_;
  uint64_t bytes_;
  vk::Buffer buffer_;
  VkPhysicalDevice physical_;
  VkDevice device_;
  VkQueue queue_;
  VkCommandPool pool_;
  VkFence fence_;
  VkBuffer buf_;
  VkFFTApplication app_{};
  bool initialised_ = false;
};

} // namespace

VkfftPrepared prepare_vkfft(const vk::Context& ctx, uint32_t n, uint32_t fields, bool inverse, VkfftFields how) {
  auto run = std::make_unique<VkfftRun>(ctx, n, fields);
  if (std::string error = run->init(n, fields, inverse, how); !error.empty()) return {nullptr, error};
  return {std::move(run), {}};
}

#else

std::string vkfft_version() { return "unavailable"; }
VkfftPrepared prepare_vkfft(const vk::Context&, uint32_t, uint32_t, bool, VkfftFields) {
  return {nullptr, "built without VkFFT (vkFFT.h or glslang not found at configure time)"};
}

#endif

} // namespace snell::bench
