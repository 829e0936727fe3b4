#include "passes/ocean_combine_pass.hpp"

#include "shaders/ocean_combine.comp.spv.h"

namespace snell::passes {

using graph::Access;

OceanCombinePass::OceanCombinePass(const vk::Context& ctx)
    : pipeline_(vk::make_compute_pipeline(ctx, "ocean_combine", snell_spv_ocean_combine_comp,
                                          {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                                           {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                                           {2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}},
                                          sizeof(uint32_t))),
      ctx_(ctx) {}

SurfaceImages OceanCombinePass::add(graph::Graph& g, graph::ImageHandle fields, uint32_t n, double size_m,
                                    glm::dvec2 centre, const std::string& suffix) const {
  graph::ImageDesc desc{VK_FORMAT_R32G32B32A32_SFLOAT, n, n};
  SurfaceImages out{g.create_image("water_displacement" + suffix, desc), g.create_image("water_normal" + suffix, desc),
                    size_m, centre};
  auto pass = g.add_pass("ocean_combine" + suffix, graph::QueueType::Compute);
  pass.read(fields, Access::StorageImageReadCompute);
  out.displacement = pass.write(out.displacement, Access::StorageImageWriteCompute);
  out.normal = pass.write(out.normal, Access::StorageImageWriteCompute);
  pass.execute([this, fields, disp = out.displacement, nrm = out.normal, n](const graph::PassResources& r,
                                                                             VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline);
    vk::PushDescriptors()
        .storage_image(0, r.view(fields))
        .storage_image(1, r.view(disp))
        .storage_image(2, r.view(nrm))
        .push(ctx_, cmd, pipeline_);
    vk::push_constants(cmd, pipeline_, n);
    vkCmdDispatch(cmd, (n + 7) / 8, (n + 7) / 8, 1);
  });
  return out;
}

} // namespace snell::passes
