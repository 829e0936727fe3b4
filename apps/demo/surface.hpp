#pragma once
// Surface: RAII owner of the window's VkSurfaceKHR (an instance child, so
// vk::Unique, which holds a VkDevice, does not fit). Move-only.
#include <utility>
#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace snell::vk { class Context; }

namespace snell::demo {

class Surface {
public:
  Surface() = default;
  // Creates the surface with glfwCreateWindowSurface and checks that the
  // context's queue family can present to it (snell::Error Unsupported if not).
  Surface(const vk::Context& ctx, GLFWwindow* window);
  Surface(Surface&& o) noexcept { *this = std::move(o); }
  Surface& operator=(Surface&& o) noexcept {
    if (this != &o) {
      reset();
      instance_ = std::exchange(o.instance_, VK_NULL_HANDLE);
      surface_ = std::exchange(o.surface_, VK_NULL_HANDLE);
    }
    return *this;
  }
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;
  ~Surface() { reset(); }

  void reset() {
    if (surface_ != VK_NULL_HANDLE) vkDestroySurfaceKHR(instance_, surface_, nullptr);
    surface_ = VK_NULL_HANDLE;
  }
  VkSurfaceKHR get() const { return surface_; }

private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

} // namespace snell::demo
