#include "passes/env_prefilter_pass.hpp"
#include "engine/core/error.hpp"
#include "shaders/env_prefilter.comp.spv.h"

#include <fmt/format.h>

namespace snell::passes {

using graph::Access;

namespace {
struct Push {
  float roughness;
  uint32_t size, samples;
};
} // namespace

EnvPrefilterPass::EnvPrefilterPass(const vk::Context& ctx)
    : ctx_(ctx),
      pipeline_(vk::make_compute_pipeline(ctx, "env_prefilter", snell_spv_env_prefilter_comp,
                                          {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
                                           {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}},
                                          sizeof(Push))) {}

graph::ImageHandle EnvPrefilterPass::add(graph::Graph& g, graph::ImageHandle source, VkSampler sampler,
                                         graph::ImageHandle target, uint32_t size, uint32_t mips,
                                         uint32_t samples) const {
  if (mips < 2 || (size >> (mips - 1)) == 0)
    fail(ErrorKind::Internal, "env_prefilter: {} mips of a {}-texel cube", mips, size);
  for (uint32_t m = 0; m < mips; ++m) {
    auto pass = g.add_pass(fmt::format("env_prefilter_mip{}", m), graph::QueueType::Compute);
    pass.read(source, Access::SampledCompute);
    const graph::Subresource mip{m, 1, 0, graph::kAll};
    target = pass.write(target, Access::StorageImageWriteCompute, mip);
    const Push push{float(m) / float(mips - 1), size >> m, m == 0 ? 1u : samples};
    pass.execute([this, source, sampler, target, mip, push](const graph::PassResources& r, VkCommandBuffer cmd) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline);
      vk::PushDescriptors()
          .sampled(0, r.view(source), sampler)
          .storage_image(1, r.view(target, mip))
          .push(ctx_, cmd, pipeline_);
      vk::push_constants(cmd, pipeline_, push);
      const uint32_t groups = (push.size + 7) / 8;
      vkCmdDispatch(cmd, groups, groups, 6);
    });
  }
  return target;
}

} // namespace snell::passes
