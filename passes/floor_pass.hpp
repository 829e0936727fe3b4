#pragma once
// floor (graphics): the fill-rate floor that snell-bench-frame measures every
// pass against. One fullscreen triangle doing 64 dependent FMAs per pixel
// (shaders/floor.frag) into a colour target of the given format; the
// "floor frame" is six of them in a row. It belongs to no scene.
#include "engine/vk/pipeline.hpp"
#include "passes/scene_inputs.hpp"

namespace snell::passes {

class FloorPass {
public:
  static constexpr VkFormat kFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
  explicit FloorPass(const vk::Context& ctx, VkFormat format = kFormat);
  // Writes every pixel of `target` (the whole image), returns its new version.
  graph::ImageHandle add(graph::Graph& g, graph::ImageHandle target, const std::string& name = "floor") const;

private:
  vk::Pipeline pipeline_;
};

} // namespace snell::passes
