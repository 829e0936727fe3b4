// Instance creation, the validation layer (with synchronization validation)
// and the debug-utils messenger that records every message it reports.
#include "engine/core/error.hpp"
#include "engine/vk/check.hpp"
#include "engine/vk/context.hpp"

#include <cstdio>
#include <cstring>

namespace snell::vk {
namespace {

bool has_layer(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

bool has_instance_extension(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> ext(n);
  vkEnumerateInstanceExtensionProperties(nullptr, &n, ext.data());
  for (auto& e : ext)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT,
                                          const VkDebugUtilsMessengerCallbackDataEXT* data,
                                          void* user) {
  const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
  std::string msg = fmt::format("[validation {}] {}", level, data && data->pMessage ? data->pMessage : "?");
  static_cast<Context*>(user)->on_validation_message(std::move(msg));
  return VK_FALSE;
}

} // namespace

void Context::on_validation_message(std::string message) {
  if (echo_) std::fprintf(stderr, "%s\n", message.c_str());
  std::lock_guard lock(log_mutex_);
  log_.push_back(std::move(message));
}

size_t Context::validation_message_count() const {
  std::lock_guard lock(log_mutex_);
  return log_.size();
}

std::vector<std::string> Context::validation_messages() const {
  std::lock_guard lock(log_mutex_);
  return log_;
}

void Context::create_instance(const ContextOptions& o) {
  uint32_t api = 0;
  vkEnumerateInstanceVersion(&api);
  if (api < VK_API_VERSION_1_3)
    fail(ErrorKind::Unsupported, "the Vulkan loader offers version {}.{}, snell needs 1.3",
         VK_API_VERSION_MAJOR(api), VK_API_VERSION_MINOR(api));

  std::vector<const char*> layers;
  std::vector<const char*> exts;
  const char* kValidation = "VK_LAYER_KHRONOS_validation";
  if (validate_) {
    if (!has_layer(kValidation))
      fail(ErrorKind::Unsupported,
           "--validate needs the layer {} (Debian package vulkan-validationlayers), which is not installed",
           kValidation);
    layers.push_back(kValidation);
  }
  debug_utils_ = has_instance_extension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (debug_utils_) exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  for (const auto& e : o.instance_extensions) exts.push_back(e.c_str());

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "snell";
  app.pEngineName = "snell";
  app.apiVersion = VK_API_VERSION_1_3;

  VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;

  VkDebugUtilsMessengerCreateInfoEXT mci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  mci.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  mci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  mci.pfnUserCallback = on_message;
  mci.pUserData = this;

  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ci.pApplicationInfo = &app;
  ci.enabledLayerCount = uint32_t(layers.size());
  ci.ppEnabledLayerNames = layers.data();
  ci.enabledExtensionCount = uint32_t(exts.size());
  ci.ppEnabledExtensionNames = exts.data();
  if (validate_) {
    features.pNext = debug_utils_ ? &mci : nullptr;
    ci.pNext = &features;
  }
  SNELL_VK(vkCreateInstance(&ci, nullptr, &instance_));

  if (debug_utils_) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
    if (validate_ && create) SNELL_VK(create(instance_, &mci, nullptr, &messenger_));
  }
}

void Context::set_name(VkObjectType type, uint64_t handle, std::string_view name) const {
  if (!set_object_name_ || handle == 0) return;
  std::string n(name);
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = n.c_str();
  set_object_name_(device_, &info);
}

} // namespace snell::vk
