#include "passes/water_waves_pass.hpp"
#include "passes/surface_copy_pass.hpp"

#include <array>
#include <cstdint>
#include "shaders/water_waves.comp.spv.h"

namespace snell::passes {

using graph::Access;

WaterWavesPass::WaterWavesPass(const vk::Context& ctx, uint32_t waves, bool gerstner)
    : pipeline_(vk::make_compute_pipeline(ctx, "water_waves", snell_spv_water_waves_comp,
                                          {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                           {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                           {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
                                          sizeof(float) * 4, {waves, gerstner ? 1u : 0u})),
      ctx_(ctx) {}

SurfaceImages WaterWavesPass::add(graph::Graph& g, graph::BufferHandle waves, uint32_t n, double size_m,
                                  glm::dvec2 centre) const {
  graph::ImageDesc desc{VK_FORMAT_R32G32B32A32_SFLOAT, n, n};
  SurfaceImages out{g.create_image("water_displacement", desc), g.create_image("water_normal", desc), size_m, centre};
  auto texels = create_surface_texels(g, "water", n);
  auto pass = g.add_pass("water_waves", graph::QueueType::Compute);
  pass.read(waves, Access::StorageBufferReadCompute);
  texels.displacement = pass.write(texels.displacement, Access::StorageBufferWriteCompute);
  texels.normal = pass.write(texels.normal, Access::StorageBufferWriteCompute);
  const float push[4] = {float(centre.x), float(centre.y), float(size_m), float(n)};
  pass.execute([this, waves, texels, n, p = std::to_array(push)](const graph::PassResources& r, VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline);
    vk::PushDescriptors()
        .storage_buffer(0, r.buffer(waves))
        .storage_buffer(1, r.buffer(texels.displacement))
        .storage_buffer(2, r.buffer(texels.normal))
        .push(ctx_, cmd, pipeline_);
    vk::push_constants(cmd, pipeline_, p);
    vkCmdDispatch(cmd, (n + 7) / 8, (n + 7) / 8, 1);
  });
  return add_surface_copy_pass(g, "water_waves_copy", texels, out, n);
}

} // namespace snell::passes
