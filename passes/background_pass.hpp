#pragma once
// background (graphics): the environment (and sun disk) behind everything.
// Reads the frame constants and the environment cube; writes (clears) the HDR
// radiance target, RGBA32F at render size.
#include "engine/vk/pipeline.hpp"
#include "passes/scene_inputs.hpp"

namespace snell::passes {

class BackgroundPass {
public:
  explicit BackgroundPass(const vk::Context& ctx);
  graph::ImageHandle add(graph::Graph& g, const SceneInputs& in) const;

  static constexpr VkFormat kHdrFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

private:
  vk::Pipeline pipeline_;
  const vk::Context& ctx_;
};

} // namespace snell::passes
