#pragma once
// Unique<T>: RAII owner of one device-child Vulkan handle. Move-only.
// live_objects() counts the handles currently owned this way (the soak run
// checks that it does not grow from frame to frame).
#include <atomic>
#include <cstdint>
#include <utility>
#include <vulkan/vulkan.h>

namespace snell::vk {

inline std::atomic<int64_t>& live_objects() {
  static std::atomic<int64_t> n{0};
  return n;
}

template <typename T, void (*Destroy)(VkDevice, T, const VkAllocationCallbacks*)>
class Unique {
public:
  Unique() = default;
  Unique(VkDevice device, T handle) : device_(device), handle_(handle) {
    if (handle_ != VK_NULL_HANDLE) ++live_objects();
  }
  Unique(Unique&& o) noexcept { *this = std::move(o); }
  Unique& operator=(Unique&& o) noexcept {
    if (this != &o) {
      reset();
      device_ = std::exchange(o.device_, VK_NULL_HANDLE);
      handle_ = std::exchange(o.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  Unique(const Unique&) = delete;
  Unique& operator=(const Unique&) = delete;
  ~Unique() { reset(); }

  void reset() {
    if (handle_ != VK_NULL_HANDLE) {
      Destroy(device_, handle_, nullptr);
      --live_objects();
    }
    handle_ = VK_NULL_HANDLE;
  }
  T get() const { return handle_; }
  operator T() const { return handle_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

private:
  VkDevice device_ = VK_NULL_HANDLE;
  T handle_ = VK_NULL_HANDLE;
};

using UniqueShaderModule = Unique<VkShaderModule, vkDestroyShaderModule>;
using UniquePipeline = Unique<VkPipeline, vkDestroyPipeline>;
using UniquePipelineLayout = Unique<VkPipelineLayout, vkDestroyPipelineLayout>;
using UniqueDescriptorSetLayout = Unique<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using UniqueSampler = Unique<VkSampler, vkDestroySampler>;
using UniqueImageView = Unique<VkImageView, vkDestroyImageView>;
using UniqueImageHandle = Unique<VkImage, vkDestroyImage>;
using UniqueBufferHandle = Unique<VkBuffer, vkDestroyBuffer>;
using UniqueMemory = Unique<VkDeviceMemory, vkFreeMemory>;
using UniqueCommandPool = Unique<VkCommandPool, vkDestroyCommandPool>;
using UniqueFence = Unique<VkFence, vkDestroyFence>;
using UniqueSemaphore = Unique<VkSemaphore, vkDestroySemaphore>;
using UniqueQueryPool = Unique<VkQueryPool, vkDestroyQueryPool>;

} // namespace snell::vk
