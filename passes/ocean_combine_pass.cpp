#include "passes/ocean_combine_pass.hpp"
#include "passes/surface_copy_pass.hpp"

#include "shaders/ocean_combine.comp.spv.h"

namespace snell::passes {

using graph::Access;

OceanCombinePass::OceanCombinePass(const vk::Context& ctx)
    : pipeline_(vk::make_compute_pipeline(ctx, "ocean_combine", snell_spv_ocean_combine_comp,
                                          {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                           {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                           {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
                                          sizeof(uint32_t))),
      ctx_(ctx) {}

SurfaceImages OceanCombinePass::add(graph::Graph& g, graph::BufferHandle fields, uint32_t n, double size_m,
                                    glm::dvec2 centre, const std::string& suffix) const {
  graph::ImageDesc desc{VK_FORMAT_R32G32B32A32_SFLOAT, n, n};
  SurfaceImages out{g.create_image("water_displacement" + suffix, desc), g.create_image("water_normal" + suffix, desc),
                    size_m, centre};
  auto texels = create_surface_texels(g, "ocean" + suffix, n);
  auto pass = g.add_pass("ocean_combine" + suffix, graph::QueueType::Compute);
  pass.read(fields, Access::StorageBufferReadCompute);
  texels.displacement = pass.write(texels.displacement, Access::StorageBufferWriteCompute);
  texels.normal = pass.write(texels.normal, Access::StorageBufferWriteCompute);
  pass.execute([this, fields, texels, n](const graph::PassResources& r, VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline);
    vk::PushDescriptors()
        .storage_buffer(0, r.buffer(fields))
        .storage_buffer(1, r.buffer(texels.displacement))
        .storage_buffer(2, r.buffer(texels.normal))
        .push(ctx_, cmd, pipeline_);
    vk::push_constants(cmd, pipeline_, n);
    vkCmdDispatch(cmd, (n + 7) / 8, (n + 7) / 8, 1);
  });
  return add_surface_copy_pass(g, "ocean_combine_copy" + suffix, texels, out, n);
}

} // namespace snell::passes
