#pragma once
// glass_backdrop (graphics): a copy of the frame as it stands before the
// glass is drawn (the other objects, the water and the sky), for the glass to
// refract in screen space (techniques.screen_refraction; objects.frag's
// kScreenRefraction): rgb the radiance, a the scene depth (reversed Z; 0
// where only the environment is). Reads the HDR target, the scene depth
// (sampled) and the view constants; writes a transient target of the view's
// size. Single-sample frames only.
// Built with chains (the scene has rough glass), it also writes mip 0 of two
// chains that rough glass looks its refraction up in, blurred by its lobe:
// glass_backdrop_blur (RGBA16F: the radiance of what was drawn, premultiplied
// by w, w = 1 where something was, in alpha) and glass_backdrop_distance
// (RG16F: w d and w, d the distance from the camera); then glass_backdrop/mip<m>
// blits their levels down to 1x1 (passes/blur_chain.hpp). It then also reads
// glass_front (the rough glass's front faces, distance in alpha): what lies in
// front of that glass is left out of both chains.
#include "engine/vk/pipeline.hpp"
#include "passes/scene_inputs.hpp"

#include <optional>

namespace snell::passes {

class GlassBackdropPass {
public:
  static constexpr VkFormat kBlurFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
  static constexpr VkFormat kDistanceFormat = VK_FORMAT_R16G16_SFLOAT;
  GlassBackdropPass(const vk::Context& ctx, bool chains);
  struct Output {
    graph::ImageHandle backdrop;                       // glass_backdrop
    std::optional<graph::ImageHandle> blur, distance;  // with chains: glass_backdrop_blur, glass_backdrop_distance
  };
  // glass_front: with chains, the glass_front pass's target (required).
  Output add(graph::Graph& g, const ViewInputs& view, graph::ImageHandle hdr, graph::ImageHandle depth,
             std::optional<graph::ImageHandle> glass_front = {}) const;

private:
  bool chains_;
  vk::Pipeline pipeline_;
  vk::UniqueSampler nearest_;  // texelFetch only, but depth formats need not filter linearly
  const vk::Context& ctx_;
};

} // namespace snell::passes
