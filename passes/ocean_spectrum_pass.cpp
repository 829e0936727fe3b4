#include "passes/ocean_spectrum_pass.hpp"

#include "shaders/ocean_spectrum.comp.spv.h"

namespace snell::passes {

using graph::Access;

namespace {
struct Push {
  float lambda;
  uint32_t n;
};
} // namespace

OceanSpectrumPass::OceanSpectrumPass(const vk::Context& ctx)
    : pipeline_(vk::make_compute_pipeline(ctx, "ocean_spectrum", snell_spv_ocean_spectrum_comp,
                                          {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                                           {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                           {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
                                          sizeof(Push))),
      ctx_(ctx) {}

graph::BufferHandle OceanSpectrumPass::add(graph::Graph& g, graph::ImageHandle h0, graph::BufferHandle phases,
                                          uint32_t n, float choppiness, const std::string& suffix) const {
  auto out = g.create_buffer("ocean_spectrum" + suffix, graph::BufferDesc{VkDeviceSize(n) * n * 2 * 16});
  auto pass = g.add_pass("ocean_spectrum" + suffix, graph::QueueType::Compute);
  pass.read(h0, Access::StorageImageReadCompute);
  pass.read(phases, Access::StorageBufferReadCompute);
  out = pass.write(out, Access::StorageBufferWriteCompute);
  const Push push{choppiness, n};
  pass.execute([this, h0, phases, out, n, push](const graph::PassResources& r, VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline);
    vk::PushDescriptors()
        .storage_image(0, r.view(h0))
        .storage_buffer(1, r.buffer(phases))
        .storage_buffer(2, r.buffer(out))
        .push(ctx_, cmd, pipeline_);
    vk::push_constants(cmd, pipeline_, push);
    vkCmdDispatch(cmd, (n + 7) / 8, (n + 7) / 8, 1);
  });
  return out;
}

} // namespace snell::passes
