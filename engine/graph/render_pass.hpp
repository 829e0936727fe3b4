#pragma once
// A graphics pass's attachments (Filament's declareRenderPass): colour
// targets, each with an optional resolve target, and a depth (and stencil)
// target, over one mip and the same layers of each. The pass declares its
// accesses as usual and then names which of the images it touches are which
// attachment; the compiler derives every load and store op from the accesses
// and lifetimes, so passes write none by hand:
// - load: CLEAR where the pass asks for a clear; DONT_CARE where the pass
//   covers every pixel (Load::Discard); where the image holds nothing yet (its
//   first use this frame, and neither imported nor history), DONT_CARE
//   (Load::Keep) or CLEAR (Load::KeepOrClear); else LOAD.
// - store: NONE for a read-only attachment (DepthStencilRead); STORE where a
//   later pass uses the image or something outside the frame reads it
//   (output, import, history); else DONT_CARE.
// The executor then begins the rendering from this compiled data
// (PassResources::begin_rendering).
#include "engine/graph/handles.hpp"
#include "engine/graph/resource_desc.hpp"

#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace snell::graph {

enum class Load : uint8_t {
  Keep,         // what the image holds: LOAD, or DONT_CARE where it holds nothing yet
  KeepOrClear,  // LOAD, or the clear value where it holds nothing yet (a depth to test against)
  Clear,        // the clear value
  Discard,      // the pass writes every pixel: the old content is not needed
};

struct ColorAttachment {
  ImageHandle image;  // accessed by the pass as ColorAttachmentWrite or ColorAttachmentReadWrite
  Load load = Load::Keep;
  VkClearColorValue clear{};
  // A single-sample image accessed as ResolveWrite: the samples are averaged into it at the end.
  std::optional<ImageHandle> resolve;
};

struct DepthAttachment {
  ImageHandle image;  // accessed as DepthStencilWrite, or DepthStencilRead (tested only: loaded, not stored)
  Load load = Load::KeepOrClear;
  float clear_depth = 0.0f;  // reversed Z: 0 is far
  uint32_t clear_stencil = 0;
};

struct RenderPassDecl {
  std::vector<ColorAttachment> color;
  std::optional<DepthAttachment> depth;
  // 0: every layer of the attachments' range is rendered (layered
  // rendering; the shader picks the layer). Otherwise multiview, one view
  // per set bit, which must lie within the layers.
  uint32_t view_mask = 0;
};

// Compiled: plain data, for the executor and the dumps.
struct CompiledAttachment {
  uint32_t image = UINT32_MAX;
  Subresource range;  // concrete: one mip, the rendered layers
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_LOAD;
  VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_STORE;
  VkClearValue clear{};
  bool stencil = false;  // a depth format with stencil: the stencil aspect takes the same ops
  uint32_t resolve = UINT32_MAX;  // image; UINT32_MAX: none
  Subresource resolve_range;
  VkImageLayout resolve_layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

struct CompiledRenderPass {
  std::vector<CompiledAttachment> color;
  std::optional<CompiledAttachment> depth;
  uint32_t width = 0, height = 0;  // the attachments' mip extent
  uint32_t layers = 1;             // VkRenderingInfo::layerCount (1 with multiview)
  uint32_t view_mask = 0;
};

} // namespace snell::graph
