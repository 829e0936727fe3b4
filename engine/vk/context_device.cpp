// Physical-device choice (GPU first, lavapipe as the fallback, or --device),
// the logical device with the Vulkan 1.3 features snell relies on, and the
// small services the rest of the engine uses (memory types, one-off submits).
#include "engine/core/error.hpp"
#include "engine/vk/check.hpp"
#include "engine/vk/context.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>

namespace snell::vk {
namespace {

const char* type_name(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

int type_rank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool has_device_extension(VkPhysicalDevice pd, const char* name) {
  uint32_t n = 0;
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> ext(n);
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, ext.data());
  for (auto& e : ext)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

// Returns "" when the device has everything snell requires, else what is missing.
std::string missing_requirements(VkPhysicalDevice pd, bool swapchain) {
  VkPhysicalDeviceProperties p;
  vkGetPhysicalDeviceProperties(pd, &p);
  std::vector<std::string> missing;
  if (p.apiVersion < VK_API_VERSION_1_3)
    missing.push_back(fmt::format("Vulkan 1.3 (device offers {}.{})", VK_API_VERSION_MAJOR(p.apiVersion),
                                  VK_API_VERSION_MINOR(p.apiVersion)));
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
  if (p.apiVersion >= VK_API_VERSION_1_3) {
    vkGetPhysicalDeviceFeatures2(pd, &f2);
    if (!f13.dynamicRendering) missing.push_back("feature dynamicRendering");
    if (!f13.synchronization2) missing.push_back("feature synchronization2");
  }
  if (!has_device_extension(pd, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME))
    missing.push_back(VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
  if (swapchain && !has_device_extension(pd, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
    missing.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  uint32_t nq = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &nq, nullptr);
  std::vector<VkQueueFamilyProperties> q(nq);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &nq, q.data());
  bool gc = std::any_of(q.begin(), q.end(), [](auto& f) {
    return (f.queueFlags & VK_QUEUE_GRAPHICS_BIT) && (f.queueFlags & VK_QUEUE_COMPUTE_BIT);
  });
  if (!gc) missing.push_back("a queue family with graphics and compute");
  std::string out;
  for (auto& m : missing) out += (out.empty() ? "" : ", ") + m;
  return out;
}

std::string describe(const std::vector<DeviceInfo>& devs) {
  std::string s;
  for (auto& d : devs) s += fmt::format("\n  [{}] {} ({})", d.index, d.name, type_name(d.type));
  return s.empty() ? "\n  (none)" : s;
}

std::vector<VkPhysicalDevice> physical_devices(VkInstance inst) {
  uint32_t n = 0;
  vkEnumeratePhysicalDevices(inst, &n, nullptr);
  std::vector<VkPhysicalDevice> pds(n);
  vkEnumeratePhysicalDevices(inst, &n, pds.data());
  return pds;
}

std::vector<DeviceInfo> infos(VkInstance inst) {
  std::vector<DeviceInfo> out;
  uint32_t i = 0;
  for (auto pd : physical_devices(inst)) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(pd, &p);
    out.push_back({i++, p.deviceName, p.deviceType, p.apiVersion});
  }
  return out;
}

} // namespace

std::vector<DeviceInfo> Context::list_devices() {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ci.pApplicationInfo = &app;
  VkInstance inst = VK_NULL_HANDLE;
  SNELL_VK(vkCreateInstance(&ci, nullptr, &inst));
  auto out = infos(inst);
  vkDestroyInstance(inst, nullptr);
  return out;
}

void Context::pick_device(const std::string& selector, bool swapchain) {
  auto pds = physical_devices(instance_);
  auto devs = infos(instance_);
  if (pds.empty())
    fail(ErrorKind::Unsupported,
         "no Vulkan device found (install mesa-vulkan-drivers for lavapipe, or a GPU driver)");

  int chosen = -1;
  if (!selector.empty()) {
    uint32_t idx = 0;
    auto [ptr, ec] = std::from_chars(selector.data(), selector.data() + selector.size(), idx);
    if (ec == std::errc() && ptr == selector.data() + selector.size()) {
      if (idx >= pds.size())
        fail(ErrorKind::Unsupported, "--device {}: there are only {} devices:{}", selector, pds.size(),
             describe(devs));
      chosen = int(idx);
    } else {
      for (auto& d : devs)
        if (lower(d.name).find(lower(selector)) != std::string::npos) { chosen = int(d.index); break; }
      if (chosen < 0)
        fail(ErrorKind::Unsupported, "--device '{}' matches no device; available:{}", selector, describe(devs));
    }
    std::string miss = missing_requirements(pds[chosen], swapchain);
    if (!miss.empty())
      fail(ErrorKind::Unsupported, "device '{}' lacks what snell needs: {}", devs[chosen].name, miss);
  } else {
    int best_rank = -1;
    std::string why;
    for (auto& d : devs) {
      std::string miss = missing_requirements(pds[d.index], swapchain);
      if (!miss.empty()) { why += fmt::format("\n  {}: lacks {}", d.name, miss); continue; }
      if (type_rank(d.type) > best_rank) { best_rank = type_rank(d.type); chosen = int(d.index); }
    }
    if (chosen < 0) fail(ErrorKind::Unsupported, "no Vulkan device has what snell needs:{}", why);
  }
  physical_ = pds[chosen];
  vkGetPhysicalDeviceProperties(physical_, &properties_);
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
}

void Context::create_device(bool swapchain) {
  uint32_t nq = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &nq, nullptr);
  std::vector<VkQueueFamilyProperties> q(nq);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &nq, q.data());
  for (uint32_t i = 0; i < nq; ++i)
    if ((q[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (q[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) {
      queue_family_ = i;
      break;
    }
  features_.timestamps = q[queue_family_].timestampValidBits > 0;
  features_.timestamp_period_ns = properties_.limits.timestampPeriod;

  VkPhysicalDeviceVulkan11Features a11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceVulkan12Features a12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &a11};
  VkPhysicalDeviceVulkan13Features a13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES, &a12};
  VkPhysicalDeviceFeatures2 avail{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &a13};
  vkGetPhysicalDeviceFeatures2(physical_, &avail);

  VkPhysicalDeviceVulkan11Features e11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceVulkan12Features e12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &e11};
  VkPhysicalDeviceVulkan13Features e13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES, &e12};
  VkPhysicalDeviceFeatures2 en{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &e13};
  e13.dynamicRendering = VK_TRUE;
  e13.synchronization2 = VK_TRUE;
  e13.maintenance4 = a13.maintenance4;
  e12.hostQueryReset = a12.hostQueryReset;
  e12.scalarBlockLayout = a12.scalarBlockLayout;
  e12.shaderFloat16 = a12.shaderFloat16;
  e11.multiview = a11.multiview;
  en.features.imageCubeArray = avail.features.imageCubeArray;
  en.features.independentBlend = avail.features.independentBlend;
  en.features.sampleRateShading = avail.features.sampleRateShading;
  en.features.shaderStorageImageWriteWithoutFormat = avail.features.shaderStorageImageWriteWithoutFormat;
  en.features.shaderFloat64 = avail.features.shaderFloat64;
  en.features.fillModeNonSolid = avail.features.fillModeNonSolid;
  features_.multiview = a11.multiview;
  features_.host_query_reset = a12.hostQueryReset;
  if (a11.multiview) {
    VkPhysicalDeviceMultiviewProperties mv{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MULTIVIEW_PROPERTIES};
    VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &mv};
    vkGetPhysicalDeviceProperties2(physical_, &p2);
    features_.max_multiview_views = mv.maxMultiviewViewCount;
  }

  std::vector<const char*> exts = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
  if (swapchain) exts.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);

  float prio = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = queue_family_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &prio;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &en};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = uint32_t(exts.size());
  dci.ppEnabledExtensionNames = exts.data();
  SNELL_VK(vkCreateDevice(physical_, &dci, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
  cmd_push_descriptor_set = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
      vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));

  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = queue_family_;
  VkCommandPool pool;
  SNELL_VK(vkCreateCommandPool(device_, &pci, nullptr, &pool));
  pool_ = UniqueCommandPool(device_, pool);
  name(device_, VK_OBJECT_TYPE_DEVICE, "snell device");
  name(queue_, VK_OBJECT_TYPE_QUEUE, "snell queue");
  name(pool, VK_OBJECT_TYPE_COMMAND_POOL, "snell one-off pool");
}

Context::Context(const ContextOptions& o) : validate_(o.validate), echo_(o.echo_validation) {
  try {
    create_instance(o);
    pick_device(o.device, o.swapchain);
    create_device(o.swapchain);
  } catch (...) {
    release();
    throw;
  }
}

Context::~Context() { release(); }

void Context::release() {
  pool_.reset();
  if (device_) { vkDestroyDevice(device_, nullptr); device_ = VK_NULL_HANDLE; }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_) { vkDestroyInstance(instance_, nullptr); instance_ = VK_NULL_HANDLE; }
}

uint32_t Context::memory_type(uint32_t bits, VkMemoryPropertyFlags required) const {
  for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & required) == required) return i;
  fail(ErrorKind::Unsupported, "device '{}' has no memory type with properties {:#x} for bits {:#x}",
       properties_.deviceName, required, bits);
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd;
  SNELL_VK(vkAllocateCommandBuffers(device_, &ai, &cmd));
  name(cmd, VK_OBJECT_TYPE_COMMAND_BUFFER, "snell one-off commands");
  struct Free {
    VkDevice d; VkCommandPool p; VkCommandBuffer c;
    ~Free() { vkFreeCommandBuffers(d, p, 1, &c); }
  } guard{device_, pool_, cmd};
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  SNELL_VK(vkBeginCommandBuffer(cmd, &bi));
  record(cmd);
  SNELL_VK(vkEndCommandBuffer(cmd));
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence f;
  SNELL_VK(vkCreateFence(device_, &fci, nullptr, &f));
  UniqueFence fence(device_, f);
  name(f, VK_OBJECT_TYPE_FENCE, "snell one-off fence");
  VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = cmd;
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  SNELL_VK(vkQueueSubmit2(queue_, 1, &si, fence));
  SNELL_VK(vkWaitForFences(device_, 1, &f, VK_TRUE, UINT64_MAX));
}

} // namespace snell::vk
