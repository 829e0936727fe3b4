#pragma once
// Context: the Vulkan 1.3 instance, the chosen physical device, one logical
// device with a graphics+compute queue, debug-utils naming and the
// validation-message log. Everything it creates is released in ~Context().
#include "engine/vk/unique.hpp"
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>
#include <vulkan/vulkan.h>

namespace snell::vk {

struct ContextOptions {
  bool validate = false;   // Khronos validation layer + synchronization validation
  std::string device;      // "" = best device; else an index or a case-insensitive name substring
  bool echo_validation = true; // print each validation message to stderr as it arrives
  std::vector<std::string> instance_extensions; // e.g. what GLFW needs for a surface
  bool swapchain = false;  // enable VK_KHR_swapchain (the desktop demo)
};

struct DeviceInfo {
  uint32_t index;
  std::string name;
  VkPhysicalDeviceType type;
  uint32_t api_version;
};

// What the device offers beyond the required Vulkan 1.3 core set.
struct DeviceFeatures {
  bool multiview = false;
  uint32_t max_multiview_views = 0;
  bool host_query_reset = false;
  bool timestamps = false;
  double timestamp_period_ns = 1.0;
};

class Context {
public:
  explicit Context(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  static std::vector<DeviceInfo> list_devices();

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const DeviceFeatures& features() const { return features_; }
  std::string device_name() const { return properties_.deviceName; }
  bool validation_enabled() const { return validate_; }

  // Validation messages seen so far (warnings and errors from any layer).
  size_t validation_message_count() const;
  std::vector<std::string> validation_messages() const;

  // Debug-utils object names (no-op when the extension is absent).
  void set_name(VkObjectType type, uint64_t handle, std::string_view name) const;
  template <typename T> void name(T handle, VkObjectType type, std::string_view n) const {
    set_name(type, reinterpret_cast<uint64_t>(handle), n);
  }

  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const;

  // Records with `record` into a fresh command buffer, submits and waits.
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const;

  PFN_vkCmdPushDescriptorSetKHR cmd_push_descriptor_set = nullptr;

  void on_validation_message(std::string message);

private:
  void create_instance(const ContextOptions& o);
  void pick_device(const std::string& selector, bool swapchain);
  void create_device(bool swapchain);
  void release();

  bool validate_ = false;
  bool echo_ = true;
  bool debug_utils_ = false;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  DeviceFeatures features_{};
  UniqueCommandPool pool_;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;

  mutable std::mutex log_mutex_;
  std::vector<std::string> log_;
};

} // namespace snell::vk
