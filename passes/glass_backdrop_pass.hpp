#pragma once
// glass_backdrop (graphics): a copy of the frame as it stands before the
// glass is drawn (the other objects, the water and the sky), for the glass to
// refract in screen space (techniques.screen_refraction; objects.frag's
// kScreenRefraction): rgb the radiance, a the scene depth (reversed Z; 0
// where only the environment is). Reads the HDR target and the scene depth
// (sampled); writes a transient target of the view's size. Single-sample
// frames only.
#include "engine/vk/pipeline.hpp"
#include "passes/scene_inputs.hpp"

namespace snell::passes {

class GlassBackdropPass {
public:
  explicit GlassBackdropPass(const vk::Context& ctx);
  // Returns the backdrop image, named glass_backdrop.
  graph::ImageHandle add(graph::Graph& g, const ViewInputs& view, graph::ImageHandle hdr, graph::ImageHandle depth) const;

private:
  vk::Pipeline pipeline_;
  vk::UniqueSampler nearest_;  // texelFetch only, but depth formats need not filter linearly
  const vk::Context& ctx_;
};

} // namespace snell::passes
