#pragma once
// tonemap (graphics): exposure, ACES fit and sRGB encoding of the HDR
// radiance into a display image (the swapchain image in the demo); with an
// _SRGB display format the attachment does the encoding. Reads hdr;
// writes `display`. Headless runs give it a transient display nobody reads, so
// the graph culls it.
#include "engine/vk/pipeline.hpp"
#include "passes/scene_inputs.hpp"

namespace snell::passes {

// An 8-bit format that sRGB-encodes on store.
bool is_srgb_format(VkFormat f);

class TonemapPass {
public:
  TonemapPass(const vk::Context& ctx, VkFormat display_format);
  graph::ImageHandle add(graph::Graph& g, const SceneInputs& in, graph::ImageHandle hdr, graph::ImageHandle display,
                         float exposure) const;

private:
  vk::Pipeline pipeline_;
  const vk::Context& ctx_;
};

} // namespace snell::passes
