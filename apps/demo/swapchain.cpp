#include "apps/demo/swapchain.hpp"
#include "engine/core/error.hpp"
#include "engine/vk/check.hpp"
#include "engine/vk/context.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace snell::demo {

constexpr VkImageUsageFlags kUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;

VkSurfaceFormatKHR Swapchain::choose_format(const vk::Context& ctx, VkSurfaceKHR surface) {
  uint32_t n = 0;
  SNELL_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface, &n, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(n);
  SNELL_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface, &n, formats.data()));
  // _SRGB first: the attachment encodes on store (cheaper than the tonemap shader doing it).
  for (VkFormat want : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_B8G8R8A8_UNORM,
                        VK_FORMAT_R8G8B8A8_UNORM})
    for (const auto& f : formats)
      if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
  std::vector<int> offered;
  for (const auto& f : formats) offered.push_back(int(f.format));
  fail(ErrorKind::Unsupported,
       "device '{}' offers no B8G8R8A8 or R8G8B8A8 (_SRGB or _UNORM) sRGB-nonlinear surface format (offered VkFormat {})",
       ctx.device_name(), fmt::join(offered, ", "));
}

Swapchain::Swapchain(const vk::Context& ctx, VkSurfaceKHR surface, uint32_t fallback_width, uint32_t fallback_height)
    : ctx_(ctx), surface_(surface), format_(choose_format(ctx, surface)) {
  recreate(fallback_width, fallback_height);
}

Swapchain::~Swapchain() { destroy(swapchain_); }

void Swapchain::destroy(VkSwapchainKHR s) {
  if (s != VK_NULL_HANDLE) vkDestroySwapchainKHR(ctx_.device(), s, nullptr);
}

vk::ImageSpec Swapchain::spec() const {
  vk::ImageSpec s;
  s.format = format_.format;
  s.width = extent_.width;
  s.height = extent_.height;
  s.usage = kUsage;
  return s;
}

bool Swapchain::recreate(uint32_t fallback_width, uint32_t fallback_height) {
  VkSurfaceCapabilitiesKHR caps{};
  SNELL_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physical_device(), surface_, &caps));
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    extent.width = std::clamp(fallback_width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(fallback_height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  render_finished_.clear();
  images_.clear();
  if (extent.width == 0 || extent.height == 0) {
    destroy(std::exchange(swapchain_, VK_NULL_HANDLE));
    extent_ = extent;
    return false;
  }
  if ((caps.supportedUsageFlags & kUsage) != kUsage)
    fail(ErrorKind::Unsupported, "swapchain images on '{}' cannot be colour attachments", ctx_.device_name());

  uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = surface_;
  ci.minImageCount = count;
  ci.imageFormat = format_.format;
  ci.imageColorSpace = format_.colorSpace;
  ci.imageExtent = extent;
  ci.imageArrayLayers = 1;
  ci.imageUsage = kUsage;
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                        ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                        : caps.currentTransform;
  ci.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                          ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                          : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  ci.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always available, vsync
  ci.clipped = VK_TRUE;
  ci.oldSwapchain = swapchain_;
  VkSwapchainKHR fresh = VK_NULL_HANDLE;
  SNELL_VK(vkCreateSwapchainKHR(ctx_.device(), &ci, nullptr, &fresh));
  destroy(std::exchange(swapchain_, fresh));
  extent_ = extent;
  ctx_.name(swapchain_, VK_OBJECT_TYPE_SWAPCHAIN_KHR, "demo swapchain");

  uint32_t n = 0;
  SNELL_VK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &n, nullptr));
  images_.resize(n);
  SNELL_VK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &n, images_.data()));
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (uint32_t i = 0; i < n; ++i) {
    ctx_.name(images_[i], VK_OBJECT_TYPE_IMAGE, fmt::format("swapchain image {}", i));
    VkSemaphore s = VK_NULL_HANDLE;
    SNELL_VK(vkCreateSemaphore(ctx_.device(), &si, nullptr, &s));
    render_finished_.emplace_back(ctx_.device(), s);
    ctx_.name(s, VK_OBJECT_TYPE_SEMAPHORE, fmt::format("render finished {}", i));
  }
  return true;
}

} // namespace snell::demo
