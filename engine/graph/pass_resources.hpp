#pragma once
// What a pass's execute callback sees: physical objects behind the handles.
// Implemented by the Vulkan executor; a no-op one in tests.
#include "engine/graph/compiled_graph.hpp"
#include "engine/graph/handles.hpp"
#include "engine/graph/resource_desc.hpp"

#include <vulkan/vulkan_core.h>

#include <functional>

namespace snell::graph {

class PassResources {
public:
  virtual ~PassResources() = default;
  virtual VkImage image(ImageHandle) const = 0;
  // View of that subresource range (a cube view when the whole cube is asked for).
  virtual VkImageView view(ImageHandle, Subresource = {}) const = 0;
  virtual VkBuffer buffer(BufferHandle) const = 0;
  // Begins dynamic rendering of the pass's declared render pass
  // (PassBuilder::render_pass) with the load and store ops the compiler
  // derived, and sets the viewport and scissor to the whole attachment. End
  // it with vkCmdEndRendering. The no-op driver of the tests records nothing.
  virtual void begin_rendering(VkCommandBuffer) const {}
};

using ExecuteFn = std::function<void(const PassResources&, VkCommandBuffer)>;

} // namespace snell::graph
