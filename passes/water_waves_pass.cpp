#include "passes/water_waves_pass.hpp"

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
  const graph::BufferDesc texels{VkDeviceSize(n) * n * 16};
  SurfaceImages out{g.create_image("water_displacement", desc), g.create_image("water_normal", desc), size_m, centre};
  auto disp_texels = g.create_buffer("water_displacement_texels", texels);
  auto nrm_texels = g.create_buffer("water_normal_texels", texels);
  auto pass = g.add_pass("water_waves", graph::QueueType::Compute);
  pass.read(waves, Access::StorageBufferReadCompute);
  disp_texels = pass.write(disp_texels, Access::StorageBufferWriteCompute);
  nrm_texels = pass.write(nrm_texels, Access::StorageBufferWriteCompute);
  const float push[4] = {float(centre.x), float(centre.y), float(size_m), float(n)};
  pass.execute([this, waves, disp_texels, nrm_texels, n, p = std::to_array(push)](const graph::PassResources& r,
                                                                                 VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline);
    vk::PushDescriptors()
        .storage_buffer(0, r.buffer(waves))
        .storage_buffer(1, r.buffer(disp_texels))
        .storage_buffer(2, r.buffer(nrm_texels))
        .push(ctx_, cmd, pipeline_);
    vk::push_constants(cmd, pipeline_, p);
    vkCmdDispatch(cmd, (n + 7) / 8, (n + 7) / 8, 1);
  });

  auto copy = g.add_pass("water_waves_copy", graph::QueueType::Transfer);
  copy.read(disp_texels, Access::TransferSrc);
  copy.read(nrm_texels, Access::TransferSrc);
  out.displacement = copy.write(out.displacement, Access::TransferDst);
  out.normal = copy.write(out.normal, Access::TransferDst);
  copy.execute([disp_texels, nrm_texels, out, n](const graph::PassResources& r, VkCommandBuffer cmd) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {n, n, 1};
    vkCmdCopyBufferToImage(cmd, r.buffer(disp_texels), r.image(out.displacement), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &region);
    vkCmdCopyBufferToImage(cmd, r.buffer(nrm_texels), r.image(out.normal), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                           &region);
  });
  return out;
}

} // namespace snell::passes
