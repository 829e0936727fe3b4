#pragma once
// water_grid (compute): every vertex of the projected water grid, placed on the
// base plane and displaced by the surface cascades, once per vertex, into a
// transient storage buffer of gpu::GridVertex (shaders/shared/water_grid.h).
// Reads the frame constants (the grid) and the displacement images.
#include "engine/vk/pipeline.hpp"
#include "passes/scene_inputs.hpp"
#include "passes/water_waves_pass.hpp"

#include <glm/vec2.hpp>
#include <vector>

namespace snell::passes {

class WaterGridPass {
public:
  // cascades: 1..SNELL_MAX_CASCADES; tile_mask: bit i set where cascade i tiles (an FFT patch)
  // rather than fades at its edge.
  WaterGridPass(const vk::Context& ctx, uint32_t cascades, uint32_t tile_mask);
  // The grid of `view` (ViewUniforms::grid).
  graph::BufferHandle add(graph::Graph& g, const SceneInputs& in, const ViewInputs& view,
                          const std::vector<SurfaceImages>& surfaces, glm::ivec2 grid_vertices) const;

private:
  vk::Pipeline pipeline_;
  const vk::Context& ctx_;
  uint32_t cascades_;
};

} // namespace snell::passes
