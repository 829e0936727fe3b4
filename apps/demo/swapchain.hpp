#pragma once
// Swapchain: the window's presentable images (FIFO, 8-bit UNORM: the tonemap
// shader writes sRGB-encoded values itself), one render-finished semaphore
// per image, and recreation on resize / out-of-date. Move-less, RAII.
#include "engine/vk/memory.hpp"
#include "engine/vk/unique.hpp"

#include <vector>
#include <vulkan/vulkan.h>

namespace snell::vk { class Context; }

namespace snell::demo {

class Swapchain {
public:
  // fallback_width/height: used when the surface leaves the extent to us.
  Swapchain(const vk::Context& ctx, VkSurfaceKHR surface, uint32_t fallback_width, uint32_t fallback_height);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Builds a new swapchain (the old one is handed over as oldSwapchain and
  // then destroyed). The caller makes sure the device is idle. Returns false
  // while the surface has a zero extent (minimised): nothing is created.
  bool recreate(uint32_t fallback_width, uint32_t fallback_height);

  // The format the surface will get, chosen before any swapchain exists.
  static VkSurfaceFormatKHR choose_format(const vk::Context& ctx, VkSurfaceKHR surface);

  VkSwapchainKHR get() const { return swapchain_; }
  bool valid() const { return swapchain_ != VK_NULL_HANDLE; }
  VkFormat format() const { return format_.format; }
  VkExtent2D extent() const { return extent_; }
  uint32_t image_count() const { return uint32_t(images_.size()); }
  VkImage image(uint32_t i) const { return images_.at(i); }
  // The spec the render graph gets for image i (colour attachment usage).
  vk::ImageSpec spec() const;
  VkSemaphore render_finished(uint32_t i) const { return render_finished_.at(i).get(); }

private:
  void destroy(VkSwapchainKHR s);

  const vk::Context& ctx_;
  VkSurfaceKHR surface_;
  VkSurfaceFormatKHR format_{};
  VkExtent2D extent_{};
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  std::vector<VkImage> images_;  // owned by the swapchain
  std::vector<vk::UniqueSemaphore> render_finished_;
};

} // namespace snell::demo
