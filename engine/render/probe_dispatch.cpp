#include "engine/render/probe_dispatch.hpp"
#include "engine/core/error.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/upload.hpp"
#include "engine/vk/memory.hpp"
#include "engine/vk/pipeline.hpp"

#include <cstring>

namespace snell::render {

std::vector<glm::vec4> dispatch_probe(const vk::Context& ctx, const std::string& name, std::span<const uint32_t> spirv,
                                      const std::vector<glm::vec4>& inputs, uint32_t inputs_per_case) {
  if (inputs.empty()) return {};
  if (inputs_per_case == 0 || inputs.size() % inputs_per_case != 0)
    fail(ErrorKind::Internal, "{}: {} inputs for {} a case", name, inputs.size(), inputs_per_case);
  const auto count = uint32_t(inputs.size() / inputs_per_case);
  const VkDeviceSize in_bytes = VkDeviceSize(inputs.size()) * sizeof(glm::vec4);
  const VkDeviceSize out_bytes = VkDeviceSize(count) * sizeof(glm::vec4);
  vk::Buffer in(ctx, in_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload, name + "_cases");
  vk::Buffer out(ctx, out_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Readback, name + "_results");
  std::memcpy(in.mapped(), inputs.data(), in_bytes);
  const auto pipeline = vk::make_compute_pipeline(ctx, name, spirv,
                                                  {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                                   {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
                                                  sizeof(uint32_t));
  Executor executor(ctx);
  graph::Graph g;
  const auto cases_h = import_owned(g, name + "_cases", in, kHostWritten, {});
  auto results_h = import_owned(g, name + "_results", out, {}, kHostRead, true);
  auto pass = g.add_pass(name, graph::QueueType::Compute);
  pass.read(cases_h, graph::Access::StorageBufferReadCompute);
  results_h = pass.write(results_h, graph::Access::StorageBufferWriteCompute);
  pass.execute([&, cases_h, results_h](const graph::PassResources& r, VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline);
    vk::PushDescriptors d;
    d.storage_buffer(0, r.buffer(cases_h)).storage_buffer(1, r.buffer(results_h)).push(ctx, cmd, pipeline);
    vk::push_constants(cmd, pipeline, count);
    vkCmdDispatch(cmd, (count + 63) / 64, 1, 1);
  });
  run_once(ctx, executor, g);
  out.invalidate();
  std::vector<glm::vec4> raw(count);
  std::memcpy(raw.data(), out.mapped(), out_bytes);
  return raw;
}

} // namespace snell::render
