#include "passes/water_grid_pass.hpp"
#include "shaders/shared/view.h"

#include <algorithm>
#include <cstdint>
#include "engine/core/error.hpp"
#include "shaders/shared/frame.h"
#include "shaders/shared/water_grid.h"
#include "shaders/water_grid.comp.spv.h"

namespace snell::passes {

using graph::Access;

WaterGridPass::WaterGridPass(const vk::Context& ctx, uint32_t cascades, uint32_t tile_mask)
    : pipeline_(vk::make_compute_pipeline(
          ctx, "water_grid", snell_spv_water_grid_comp,
          {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
           {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT, SNELL_MAX_CASCADES},
           {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
           {SNELL_VIEW_BINDING, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
          0, {cascades, tile_mask})),
      ctx_(ctx), cascades_(cascades) {
  if (cascades < 1 || cascades > SNELL_MAX_CASCADES)
    fail(ErrorKind::Internal, "water_grid: {} cascades (1..{} supported)", cascades, SNELL_MAX_CASCADES);
}

graph::BufferHandle WaterGridPass::add(graph::Graph& g, const SceneInputs& in, const ViewInputs& view,
                                       const std::vector<SurfaceImages>& surfaces, glm::ivec2 dims) const {
  if (surfaces.size() != cascades_)
    fail(ErrorKind::Internal, "water_grid: built for {} cascades, given {}", cascades_, surfaces.size());
  const uint32_t count = uint32_t(dims.x) * uint32_t(dims.y);
  auto vertices = g.create_buffer("water_grid_vertices", {VkDeviceSize(count) * sizeof(gpu::GridVertex)});
  auto pass = g.add_pass("water_grid", graph::QueueType::Compute);
  pass.read(in.uniforms, Access::UniformBufferRead);
  pass.read(view.uniforms, Access::UniformBufferRead);
  for (const auto& s : surfaces) pass.read(s.displacement, Access::SampledCompute);
  vertices = pass.write(vertices, Access::StorageBufferWriteCompute);
  pass.execute([this, in, view, surfaces, vertices, count](const graph::PassResources& r, VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline);
    vk::PushDescriptors d;
    d.uniform_buffer(0, r.buffer(in.uniforms))
        .uniform_buffer(SNELL_VIEW_BINDING, r.buffer(view.uniforms))
        .storage_buffer(2, r.buffer(vertices));
    // Elements past the scene's cascades repeat the last; the shader reads only kCascades of them.
    for (uint32_t i = 0; i < SNELL_MAX_CASCADES; ++i) {
      const auto& s = surfaces[std::min<size_t>(i, surfaces.size() - 1)];
      d.sampled(1, r.view(s.displacement), s.tiles ? in.linear_repeat : in.linear_clamp,
                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, i);
    }
    d.push(ctx_, cmd, pipeline_);
    vkCmdDispatch(cmd, (count + 63) / 64, 1, 1);
  });
  return vertices;
}

} // namespace snell::passes
