#pragma once
// mirror_mask (graphics): the first step of the seed's stencil method for a
// finite planar mirror. Draws the mirror's own parts from the camera into
// the stencil of a depth-stencil image of the view's size (reference 1, no
// colour, no depth written), which the mirrored view (objects_pass's masked
// stage) then tests so that only the mirror's outline is shaded. Reads the
// view constants and the objects' buffers; writes the new depth-stencil
// image, named `name`_depth.
#include "engine/vk/pipeline.hpp"
#include "passes/objects_pass.hpp"

#include <string>
#include <vector>

namespace snell::passes {

class MirrorMaskPass {
public:
  explicit MirrorMaskPass(const vk::Context& ctx);
  // `view`: the camera's own view (the mirror is on the mirrored view's near
  // plane, where it would be clipped); `draws`: the mirror's parts.
  graph::ImageHandle add(graph::Graph& g, const std::string& name, const ViewInputs& view, const ObjectInputs& objects,
                         const std::vector<ObjectDraw>& draws) const;

private:
  vk::Pipeline pipeline_;
  const vk::Context& ctx_;
};

} // namespace snell::passes
