#pragma once
// The frame's shared targets, and the dynamic-rendering begin with viewport
// and scissor that the graphics passes share.
#include <vulkan/vulkan.h>

#include <optional>

#include "engine/graph/graph.hpp"
#include "passes/scene_inputs.hpp"

namespace snell::passes {

// Scene depth: reversed Z (0 = far), one per frame, shared by every pass that
// draws geometry (today the water) and tested by the background behind it.
// The first pass to write it clears it: see graph::AttachmentUse.
// With samples > 1 (render.msaa) the depth and the geometry's colour target
// are multisampled, and the last pass to draw resolves colour into the
// single-sample HDR target.
constexpr VkFormat kSceneDepthFormat = VK_FORMAT_D32_SFLOAT;
// Depth and stencil: the planar mirrors' views (the mirror's outline in the stencil).
constexpr VkFormat kMirrorDepthFormat = VK_FORMAT_D32_SFLOAT_S8_UINT;
graph::ImageHandle create_scene_depth(graph::Graph& g, const ViewInputs& view,
                                      VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

// depth_clear (graphics): clears `depth` (a view's size) to far, where a
// pass will test against it and nothing earlier wrote it (a dynamic cube
// face that shows only the sky behind its blended objects).
graph::ImageHandle add_depth_clear(graph::Graph& g, const ViewInputs& view, graph::ImageHandle depth);

struct ColorTarget {
  VkImageView view;  // VK_NULL_HANDLE: the pass has no colour attachment
  VkAttachmentLoadOp load;
  VkClearColorValue clear;
  VkImageView resolve = VK_NULL_HANDLE;  // a single-sample target the samples are averaged into at the end
  VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_STORE;
};
struct DepthTarget {
  VkImageView view = VK_NULL_HANDLE;
  VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_CLEAR;
  float clear = 0.0f;
  VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_DONT_CARE;  // STORE when a later pass tests against it
  VkImageLayout layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;  // as the graph's access declares it
  bool stencil = false;  // the view's stencil aspect too (kMirrorDepthFormat), loaded and stored as the depth; cleared to 0
};
void begin_rendering(VkCommandBuffer cmd, uint32_t w, uint32_t h, const ColorTarget& color, const DepthTarget& depth = {});

// The front face for the view (pipelines with a dynamic front face): counter-
// clockwise, or clockwise for a mirrored view, whose winding is reversed.
void set_front_face(VkCommandBuffer cmd, const ViewInputs& view);
// The scissor of ViewInputs::scissor, after begin_rendering (which sets the whole target).
void set_view_scissor(VkCommandBuffer cmd, const ViewInputs& view);

// Drawing over what earlier passes drew (the background behind, blended
// objects in front): colour loaded, depth loaded and only tested (read-only
// layout, not stored); with `resolved`, the samples are averaged into it at
// the end and stored only if a later pass reads them. stencil: depth is
// kMirrorDepthFormat and its stencil is tested too (a planar mirror's view).
void begin_rendering_over(VkCommandBuffer cmd, const graph::PassResources& r, uint32_t w, uint32_t h,
                          graph::ImageHandle hdr, graph::ImageHandle depth, std::optional<graph::ImageHandle> resolved,
                          bool stencil = false);

} // namespace snell::passes
