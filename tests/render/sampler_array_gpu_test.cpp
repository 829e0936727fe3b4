// Pushed descriptors for an array of samplers (the water's cascades:
// normal_tex[4], displacement_tex[4]): each element must read its own image.
// Lavapipe (Mesa 22.3) put one write per element all into element 0 and left
// the others empty, so a second FFT cascade vanished from the shading and the
// grid; vk::PushDescriptors now writes consecutive elements in one write.
#include "engine/render/executor.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/upload.hpp"
#include "engine/vk/pipeline.hpp"
#include "shaders/array_probe.comp.spv.h"
#include "tests/support/vulkan_fixture.hpp"

#include <cstring>

#include <fmt/format.h>
#include <glm/vec4.hpp>

namespace snell::test {
namespace {

class SamplerArrayGpuTest : public VulkanTest {};

TEST_F(SamplerArrayGpuTest, EachPushedElementReadsItsOwnImage) {
  render::Executor executor(ctx());
  std::vector<vk::Image> images;
  for (int i = 0; i < 4; ++i) {
    const float texel[4] = {float(i + 1), 10.0f * float(i + 1), 0.5f, 1.0f};
    vk::ImageSpec spec{VK_FORMAT_R32G32B32A32_SFLOAT, 1, 1, 1, 1, VK_SAMPLE_COUNT_1_BIT, false,
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
    images.emplace_back(ctx(), spec, fmt::format("element {}", i));
    render::upload_image(ctx(), executor, images.back(), texel, sizeof(texel), render::kSampledInFragment);
  }
  auto sampler = vk::make_sampler(ctx(), "nearest", VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  const auto pipeline = vk::make_compute_pipeline(
      ctx(), "array_probe", snell_spv_array_probe_comp,
      {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT, 4},
       {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
      0);
  vk::Buffer out(ctx(), 4 * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Readback, "probe");
  graph::Graph g;
  std::vector<graph::ImageHandle> handles;
  for (int i = 0; i < 4; ++i)
    handles.push_back(render::import_owned(g, fmt::format("element{}", i), images[size_t(i)], render::kSampledInFragment,
                                           render::kSampledInFragment));
  auto o = render::import_owned(g, "results", out, {}, render::kHostRead, true);
  auto pass = g.add_pass("array_probe", graph::QueueType::Compute);
  for (const auto& h : handles) pass.read(h, graph::Access::SampledCompute);
  o = pass.write(o, graph::Access::StorageBufferWriteCompute);
  pass.execute([&, handles, o](const graph::PassResources& r, VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline);
    vk::PushDescriptors d;
    for (uint32_t i = 0; i < 4; ++i)
      d.sampled(0, r.view(handles[i]), sampler.get(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, i);
    d.storage_buffer(1, r.buffer(o)).push(ctx(), cmd, pipeline);
    vkCmdDispatch(cmd, 1, 1, 1);
  });
  render::run_once(ctx(), executor, g);
  out.invalidate();
  glm::vec4 got[4];
  std::memcpy(got, out.mapped(), sizeof(got));
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(got[i].x, float(i + 1)) << "element " << i;
    EXPECT_EQ(got[i].y, 10.0f * float(i + 1)) << "element " << i;
  }
}

} // namespace
} // namespace snell::test
