#include "engine/render/optics_probe.hpp"
#include "engine/core/error.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/upload.hpp"
#include "engine/vk/memory.hpp"
#include "engine/vk/pipeline.hpp"
#include "shaders/optics_probe.comp.spv.h"

#include <cmath>
#include <cstring>

#include <glm/vec4.hpp>

namespace snell::render {

std::vector<OpticsResult> probe_optics(const vk::Context& ctx, const std::vector<OpticsCase>& cases) {
  if (cases.empty()) return {};
  const auto count = uint32_t(cases.size());
  const VkDeviceSize bytes = VkDeviceSize(count) * sizeof(glm::vec4);
  vk::Buffer in(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload, "optics_probe_cases");
  vk::Buffer out(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Readback, "optics_probe_results");
  std::vector<glm::vec4> packed;
  for (const OpticsCase& c : cases) {
    if (!(c.cos_i >= 0 && c.cos_i <= 1) || !std::isfinite(c.eta) || !(c.eta > 0))
      fail(ErrorKind::Internal, "probe_optics: cos_i = {} or eta = {} out of range", c.cos_i, c.eta);
    packed.emplace_back(float(c.cos_i), float(c.eta), float(c.f0), float(std::sqrt(1.0 - c.cos_i * c.cos_i)));
  }
  std::memcpy(in.mapped(), packed.data(), bytes);
  const auto pipeline = vk::make_compute_pipeline(ctx, "optics_probe", snell_spv_optics_probe_comp,
                                                  {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                                   {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
                                                  sizeof(uint32_t));
  Executor executor(ctx);
  graph::Graph g;
  const auto cases_h = import_owned(g, "optics_probe_cases", in, kHostWritten, {});
  auto results_h = import_owned(g, "optics_probe_results", out, {}, kHostRead, true);
  auto pass = g.add_pass("optics_probe", graph::QueueType::Compute);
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
  std::memcpy(raw.data(), out.mapped(), bytes);
  std::vector<OpticsResult> results;
  for (const glm::vec4& v : raw) results.push_back({v.x, v.y, {v.z, v.w}});
  return results;
}

} // namespace snell::render
