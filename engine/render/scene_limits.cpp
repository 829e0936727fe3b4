#include "engine/render/scene_limits.hpp"
#include "engine/core/error.hpp"
#include "passes/fft_pass.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace snell::render {
namespace {

struct AllocationLimits {
  uint64_t max_allocation = 0;  // maxMemoryAllocationSize (Vulkan 1.1)
  uint64_t max_buffer = 0;      // maxBufferSize (Vulkan 1.3)
  uint64_t largest_heap = 0;    // the largest device-local heap
};

AllocationLimits allocation_limits(const vk::Context& ctx) {
  VkPhysicalDeviceVulkan13Properties p13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_PROPERTIES};
  VkPhysicalDeviceVulkan11Properties p11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES, &p13};
  VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &p11};
  vkGetPhysicalDeviceProperties2(ctx.physical_device(), &p2);
  VkPhysicalDeviceMemoryProperties mem{};
  vkGetPhysicalDeviceMemoryProperties(ctx.physical_device(), &mem);
  AllocationLimits out{p11.maxMemoryAllocationSize, p13.maxBufferSize, 0};
  for (uint32_t i = 0; i < mem.memoryHeapCount; ++i)
    if (mem.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      out.largest_heap = std::max<uint64_t>(out.largest_heap, mem.memoryHeaps[i].size);
  return out;
}

std::string gib(uint64_t bytes) { return fmt::format("{:.2f} GiB", double(bytes) / double(1ull << 30)); }

void check_render_size(const vk::Context& ctx, const scene::Scene& s, const std::string& origin) {
  const auto& lim = ctx.properties().limits;
  const uint64_t w = uint64_t(s.render.width), h = uint64_t(s.render.height);
  const uint64_t max_side = std::min({uint64_t(lim.maxImageDimension2D), uint64_t(lim.maxFramebufferWidth),
                                      uint64_t(lim.maxFramebufferHeight)});
  if (w > max_side || h > max_side)
    fail(ErrorKind::Unsupported,
         "{}: render.width x render.height = {} x {} exceeds '{}''s largest render target side {} "
         "(maxImageDimension2D {}, maxFramebufferWidth/Height {}/{})",
         origin, w, h, ctx.device_name(), max_side, lim.maxImageDimension2D, lim.maxFramebufferWidth,
         lim.maxFramebufferHeight);
  // The largest single allocations of a frame are the RGBA32F HDR target and
  // its host readback buffer, 16 bytes a pixel each.
  const auto a = allocation_limits(ctx);
  const uint64_t target = w * h * 16;
  const uint64_t single = std::min(a.max_allocation, a.max_buffer);
  if (target > single)
    fail(ErrorKind::Unsupported,
         "{}: render.width x render.height = {} x {} needs a {} HDR target (RGBA32F) and readback buffer, more than "
         "'{}' allows in one allocation ({}: maxMemoryAllocationSize {}, maxBufferSize {})",
         origin, w, h, gib(target), ctx.device_name(), gib(single), gib(a.max_allocation), gib(a.max_buffer));
  const uint64_t frame = w * h * (16 + 16 + 4 + 4);  // HDR, readback, depth, display
  if (a.largest_heap && frame > a.largest_heap)
    fail(ErrorKind::Unsupported,
         "{}: render.width x render.height = {} x {} needs about {} of device memory per frame, more than the "
         "largest device-local heap of '{}' ({})",
         origin, w, h, gib(frame), ctx.device_name(), gib(a.largest_heap));
}

// The sample counts the device renders both colour and depth with, and their
// list ("1, 4") for messages.
VkSampleCountFlags scene_sample_counts(const vk::Context& ctx) {
  const auto& lim = ctx.properties().limits;
  return lim.framebufferColorSampleCounts & lim.framebufferDepthSampleCounts;
}
std::string sample_counts_text(VkSampleCountFlags counts, const char* separator) {
  std::string have;
  for (uint32_t n = 1; n <= 64; n *= 2)
    if (counts & n) have += (have.empty() ? "" : separator) + std::to_string(n);
  return have;
}

void check_samples(const vk::Context& ctx, const scene::Scene& s, const std::string& origin) {
  const VkSampleCountFlags both = scene_sample_counts(ctx);
  if (!(both & VkSampleCountFlags(s.render.msaa)))
    fail(ErrorKind::Unsupported,
         "{}: render.msaa = {}: '{}' renders colour and depth with {} samples per pixel only "
         "(framebufferColorSampleCounts & framebufferDepthSampleCounts)",
         origin, s.render.msaa, ctx.device_name(), sample_counts_text(both, ", "));
}

void check_ocean(const vk::Context& ctx, const scene::Scene& s, const std::string& origin) {
  if (!s.water.enabled || s.water.model != scene::Water::Model::Fft) return;
  const uint32_t n = uint32_t(s.water.resolution);
  // Host memory first: it does not depend on the device, so the same scene gets the same answer everywhere.
  const uint64_t host = uint64_t(n) * n * uint64_t(s.water.cascades) * kOceanHostBytesPerCell;
  if (host > kCpuMemoryCap)
    fail(ErrorKind::Unsupported,
         "{}: water.resolution = {} with water.cascades = {} needs about {} of host memory to build the spectra "
         "({} bytes per cell and cascade), over snell's cap of {}",
         origin, n, s.water.cascades, gib(host), kOceanHostBytesPerCell, gib(kCpuMemoryCap));
  if (auto why = passes::FftPass::unsupported_reason(ctx, n, 2); !why.empty())
    fail(ErrorKind::Unsupported, "{}: water.resolution = {}: {}", origin, n, why);
}

} // namespace

std::string origin_of(const scene::Scene& s) { return s.source.empty() ? std::string("scene") : s.source.string(); }
void check_render_limits(const vk::Context& ctx, const scene::Scene& s) {
  check_render_size(ctx, s, origin_of(s));
  check_samples(ctx, s, origin_of(s));
}
void check_ocean_limits(const vk::Context& ctx, const scene::Scene& s) { check_ocean(ctx, s, origin_of(s)); }
void check_scene_limits(const vk::Context& ctx, const scene::Scene& s) {
  check_render_limits(ctx, s);
  check_ocean_limits(ctx, s);
}

std::vector<DeviceLimitRow> device_limit_rows(const vk::Context& ctx) {
  const auto& lim = ctx.properties().limits;
  const auto a = allocation_limits(ctx);
  const uint64_t side = std::min({uint64_t(lim.maxImageDimension2D), uint64_t(lim.maxFramebufferWidth),
                                  uint64_t(lim.maxFramebufferHeight)});
  uint32_t max_n = 0;
  for (uint32_t n = 16; n <= 4096; n *= 2)
    if (passes::FftPass::unsupported_reason(ctx, n, 2).empty()) max_n = n;
  const uint64_t single = std::min(a.max_allocation, a.max_buffer);
  return {
      {"render.width, render.height",
       fmt::format("each <= {} (render target side); width x height x 16 B <= {} (one allocation)", side, gib(single))},
      {"render.msaa", sample_counts_text(scene_sample_counts(ctx), " | ") +
                          " (framebufferColorSampleCounts & framebufferDepthSampleCounts)"},
      {"water.resolution (fft)",
       fmt::format("<= {} (FFT: maxComputeSharedMemorySize {} B)", max_n, lim.maxComputeSharedMemorySize)},
      {"water.resolution x water.cascades (fft)",
       fmt::format("resolution^2 x cascades x {} B <= {} of host memory", kOceanHostBytesPerCell, gib(kCpuMemoryCap))},
  };
}

} // namespace snell::render
