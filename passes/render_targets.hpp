#pragma once
// The frame's shared targets, and the front face and scissor that the
// graphics passes share. Their attachments are declared to the graph
// (graph::RenderPassDecl), which derives the load and store ops.
#include <vulkan/vulkan.h>


#include "engine/graph/graph.hpp"
#include "passes/scene_inputs.hpp"

namespace snell::passes {

// Scene depth: reversed Z (0 = far), one per frame, shared by every pass that
// draws geometry (today the water) and tested by the background behind it.
// The first pass to write it clears it (graph::Load::KeepOrClear).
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
graph::ImageHandle add_depth_clear(graph::Graph& g, graph::ImageHandle depth);

// The front face for the view (pipelines with a dynamic front face): counter-
// clockwise, or clockwise for a mirrored view, whose winding is reversed.
void set_front_face(VkCommandBuffer cmd, const ViewInputs& view);
// The scissor of ViewInputs::scissor, after PassResources::begin_rendering (which sets the whole target).
void set_view_scissor(VkCommandBuffer cmd, const ViewInputs& view);

} // namespace snell::passes
