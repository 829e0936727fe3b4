#include "apps/demo/surface.hpp"
#include "engine/core/error.hpp"
#include "engine/vk/check.hpp"
#include "engine/vk/context.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace snell::demo {

Surface::Surface(const vk::Context& ctx, GLFWwindow* window) : instance_(ctx.instance()) {
  VkResult r = glfwCreateWindowSurface(ctx.instance(), window, nullptr, &surface_);
  if (r != VK_SUCCESS) {
    surface_ = VK_NULL_HANDLE;
    fail(ErrorKind::Unsupported, "glfwCreateWindowSurface failed on {}: {}", ctx.device_name(), vk::result_name(r));
  }
  VkBool32 present = VK_FALSE;
  SNELL_VK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical_device(), ctx.queue_family(), surface_, &present));
  if (!present) {
    reset();
    fail(ErrorKind::Unsupported, "device '{}' cannot present to this window from queue family {}; try another --device",
         ctx.device_name(), ctx.queue_family());
  }
}

} // namespace snell::demo
