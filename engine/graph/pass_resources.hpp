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
  // How this pass uses an image as an attachment (compiled_graph.hpp). The
  // default, for executors without the compiled graph, is the safe one: load and store.
  virtual AttachmentUse attachment_use(ImageHandle) const { return {}; }
};

using ExecuteFn = std::function<void(const PassResources&, VkCommandBuffer)>;

} // namespace snell::graph
