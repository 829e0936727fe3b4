#pragma once
// background (graphics): the environment (and sun disk) behind everything,
// drawn last: where an earlier pass left depth, the reversed-Z depth test
// (fullscreen triangle at the far plane, z = 0) keeps the sky from being
// shaded under it. Reads the frame constants and the environment cube; writes
// the HDR radiance target (RGBA32F at render size), loading it when an earlier
// pass drew into it.
#include "engine/vk/pipeline.hpp"
#include "passes/scene_inputs.hpp"

#include <optional>

namespace snell::passes {

class BackgroundPass {
public:
  // samples: the scene's MSAA, for drawing behind multisampled geometry.
  // multiview: also the pipelines that draw a dynamic cube's six faces at
  // once (ViewInputs::view_mask 0x3f), which add and add_behind use for such a view.
  explicit BackgroundPass(const vk::Context& ctx, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT,
                          bool multiview = false);
  // The multisampled target geometry draws into when render.msaa > 1 (transient).
  static graph::ImageHandle create_msaa_target(graph::Graph& g, const ViewInputs& view, VkSampleCountFlagBits samples);
  // The HDR target this frame's passes draw into (transient).
  static graph::ImageHandle create_target(graph::Graph& g, const ViewInputs& view);
  // Nothing drawn yet: writes every pixel of hdr.
  graph::ImageHandle add(graph::Graph& g, const SceneInputs& in, const ViewInputs& view, graph::ImageHandle hdr) const;
  // Over what was drawn: only where `depth` is still at the far plane, at
  // hdr's sample count (the scene's, or one). With a multisampled hdr, resolve_into (single-sample) receives the mean of the
  // samples and is returned; else hdr is.
  graph::ImageHandle add_behind(graph::Graph& g, const SceneInputs& in, const ViewInputs& view, graph::ImageHandle hdr,
                                graph::ImageHandle depth, std::optional<graph::ImageHandle> resolve_into = {}) const;

  static constexpr VkFormat kHdrFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

private:
  void draw(VkCommandBuffer cmd, const vk::Pipeline& p, const graph::PassResources& r, const SceneInputs& in,
            const ViewInputs& view) const;
  vk::Pipeline pipeline_, behind_pipeline_;
  vk::Pipeline behind_single_;  // behind single-sample geometry (dynamic cube faces) when the scene's is multisampled
  vk::Pipeline multiview_, multiview_behind_;  // a dynamic cube's six faces at once
  const vk::Pipeline& multiview_pipeline(const ViewInputs& view, bool behind) const;
  const vk::Context& ctx_;
};

} // namespace snell::passes
