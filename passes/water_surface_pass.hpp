#pragma once
// water_surface (graphics): the projected water grid (grid_vertices.x * .y vertices), displaced by the surface images and
// shaded with Fresnel reflection of the environment plus the sun. Reads the
// frame constants, the environment and both surface images; loads and writes
// the HDR radiance target; writes a transient depth buffer.
#include "engine/vk/pipeline.hpp"
#include "passes/scene_inputs.hpp"
#include "passes/water_waves_pass.hpp"

#include <glm/vec2.hpp>
#include <vector>

namespace snell::passes {

class WaterSurfacePass {
public:
  explicit WaterSurfacePass(const vk::Context& ctx);
  // Returns the new version of hdr. `surfaces`: 1..SNELL_MAX_CASCADES cascades, summed.
  graph::ImageHandle add(graph::Graph& g, const SceneInputs& in, const std::vector<SurfaceImages>& surfaces,
                         graph::ImageHandle hdr, glm::ivec2 grid_vertices) const;

  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

private:
  vk::Pipeline pipeline_;
  const vk::Context& ctx_;
};

} // namespace snell::passes
