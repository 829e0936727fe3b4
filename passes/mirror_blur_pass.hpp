#pragma once
// A rough planar mirror's blurred view (techniques.planar_mirrors, a mirror
// with a roughness; ObjectsModule::add_mirror_views):
// - mirror<k>/blur_base (graphics): mip 0 of two chains from the finished
//   view, within the mirror's bounds: the view's colour (RGBA16F,
//   premultiplied, alpha the coverage) and the distance of what it shows
//   beyond the mirror's plane (RG16F: w d and w, w = 1 where something was
//   drawn), from the view's depth and its constants;
// - mirror<k>/mip<m> (transfer): each level of both blitted from the one above
//   (a 2x2 box, linear), down to 1x1 (passes/blur_chain.hpp).
// The camera's objects pass then looks the colour up at a level from the
// mirror's roughness and the mean distance at that pixel (object.frag's
// rough_mirror_view), so what touches the mirror stays sharp and what is far
// from it blurs. A sharp mirror reads its view itself and has none of these.
#include "engine/vk/pipeline.hpp"
#include "passes/scene_inputs.hpp"

#include <glm/vec4.hpp>

namespace snell::passes {

class MirrorBlurPass {
public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
  static constexpr VkFormat kDistanceFormat = VK_FORMAT_R16G16_SFLOAT;
  explicit MirrorBlurPass(const vk::Context& ctx);
  struct Output {
    graph::ImageHandle color, distance;  // view_blur and view_distance (under the caller's name scope), full mip chains
  };
  // Declared under the mirror's name scope (mirror<k>/). view: the mirrored
  // view's inputs (its constants, size and the mirror's bounds); color,
  // mask: the view's target and its depth-stencil as its last pass left
  // them; plane: the mirror's (xyz unit normal, w offset).
  Output add(graph::Graph& g, const ViewInputs& view, graph::ImageHandle color, graph::ImageHandle mask,
             const glm::vec4& plane) const;

private:
  vk::Pipeline pipeline_;
  vk::UniqueSampler nearest_;  // texelFetch only
  const vk::Context& ctx_;
};

} // namespace snell::passes
