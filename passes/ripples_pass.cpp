#include "passes/ripples_pass.hpp"
#include "passes/surface_copy_pass.hpp"

#include "shaders/ripples_cols.comp.spv.h"
#include "shaders/ripples_rest.comp.spv.h"
#include "shaders/ripples_rhs.comp.spv.h"
#include "shaders/ripples_rows.comp.spv.h"
#include "shaders/ripples_surface.comp.spv.h"

namespace snell::passes {

using graph::Access;

namespace {

constexpr auto kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr auto kCompute = VK_SHADER_STAGE_COMPUTE_BIT;

vk::Pipeline pipeline(const vk::Context& ctx, const char* name, std::span<const uint32_t> spirv,
                      std::initializer_list<uint32_t> bindings) {
  std::vector<vk::Binding> b;
  for (const uint32_t i : bindings) b.push_back({i, kStorage, kCompute});
  return vk::make_compute_pipeline(ctx, name, spirv, b, sizeof(int32_t), {});
}

} // namespace

RipplesPass::RipplesPass(const vk::Context& ctx)
    : ctx_(ctx), rest_(pipeline(ctx, "ripples_rest", snell_spv_ripples_rest_comp, {0, 1, 3})),
      rhs_(pipeline(ctx, "ripples_rhs", snell_spv_ripples_rhs_comp, {0, 1, 2, 3, 4})),
      rows_(pipeline(ctx, "ripples_rows", snell_spv_ripples_rows_comp, {0, 1, 4})),
      cols_(pipeline(ctx, "ripples_cols", snell_spv_ripples_cols_comp, {0, 1, 3, 4})),
      surface_(pipeline(ctx, "ripples_surface", snell_spv_ripples_surface_comp, {0, 1, 2, 5, 6})) {}

graph::BufferHandle RipplesPass::add_rest(graph::Graph& g, const RippleInputs& in, graph::BufferHandle state) const {
  auto pass = g.add_pass("ripples_rest", graph::QueueType::Compute);
  pass.read(in.frame, Access::StorageBufferReadCompute);
  pass.read(in.lines, Access::StorageBufferReadCompute);
  state = pass.write(state, Access::StorageBufferWriteCompute);
  const uint32_t n = in.n;
  pass.execute([this, in, state, n](const graph::PassResources& r, VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, rest_.pipeline);
    vk::PushDescriptors()
        .storage_buffer(0, r.buffer(in.frame))
        .storage_buffer(1, r.buffer(in.lines))
        .storage_buffer(3, r.buffer(state))
        .push(ctx_, cmd, rest_);
    vk::push_constants(cmd, rest_, int32_t(0));
    vkCmdDispatch(cmd, (n + 7) / 8, (n + 7) / 8, 1);
  });
  return state;
}

graph::BufferHandle RipplesPass::add_step(graph::Graph& g, const RippleInputs& in, uint32_t step,
                                          graph::BufferHandle from, graph::BufferHandle to) const {
  const uint32_t n = in.n;
  auto rhs = g.create_buffer("ripples_rhs", {VkDeviceSize(n) * n * sizeof(float)});
  const int32_t k = int32_t(step);
  auto common = [&](graph::PassBuilder& p) {
    p.read(in.frame, Access::StorageBufferReadCompute);
    p.read(in.lines, Access::StorageBufferReadCompute);
  };
  {
    auto pass = g.add_pass("ripples_rhs", graph::QueueType::Compute);
    common(pass);
    pass.read(from, Access::StorageBufferReadCompute);
    to = pass.write(to, Access::StorageBufferWriteCompute);
    rhs = pass.write(rhs, Access::StorageBufferWriteCompute);
    pass.execute([this, in, from, to, rhs, k, n](const graph::PassResources& r, VkCommandBuffer cmd) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, rhs_.pipeline);
      vk::PushDescriptors()
          .storage_buffer(0, r.buffer(in.frame))
          .storage_buffer(1, r.buffer(in.lines))
          .storage_buffer(2, r.buffer(from))
          .storage_buffer(3, r.buffer(to))
          .storage_buffer(4, r.buffer(rhs))
          .push(ctx_, cmd, rhs_);
      vk::push_constants(cmd, rhs_, k);
      vkCmdDispatch(cmd, (n + 7) / 8, (n + 7) / 8, 1);
    });
  }
  {
    auto pass = g.add_pass("ripples_rows", graph::QueueType::Compute);
    common(pass);
    rhs = pass.write(rhs, Access::StorageBufferReadWriteCompute);
    pass.execute([this, in, rhs, k, n](const graph::PassResources& r, VkCommandBuffer cmd) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, rows_.pipeline);
      vk::PushDescriptors()
          .storage_buffer(0, r.buffer(in.frame))
          .storage_buffer(1, r.buffer(in.lines))
          .storage_buffer(4, r.buffer(rhs))
          .push(ctx_, cmd, rows_);
      vk::push_constants(cmd, rows_, k);
      vkCmdDispatch(cmd, (n + 31) / 32, 1, 1);
    });
  }
  {
    auto pass = g.add_pass("ripples_cols", graph::QueueType::Compute);
    common(pass);
    rhs = pass.write(rhs, Access::StorageBufferReadWriteCompute);
    to = pass.write(to, Access::StorageBufferReadWriteCompute);
    pass.execute([this, in, rhs, to, k, n](const graph::PassResources& r, VkCommandBuffer cmd) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, cols_.pipeline);
      vk::PushDescriptors()
          .storage_buffer(0, r.buffer(in.frame))
          .storage_buffer(1, r.buffer(in.lines))
          .storage_buffer(3, r.buffer(to))
          .storage_buffer(4, r.buffer(rhs))
          .push(ctx_, cmd, cols_);
      vk::push_constants(cmd, cols_, k);
      vkCmdDispatch(cmd, (n + 31) / 32, 1, 1);
    });
  }
  return to;
}

SurfaceImages RipplesPass::add_surface(graph::Graph& g, const RippleInputs& in, graph::BufferHandle state,
                                       double size_m, glm::dvec2 centre) const {
  const uint32_t n = in.n;
  const graph::ImageDesc desc{VK_FORMAT_R32G32B32A32_SFLOAT, n, n};
  SurfaceImages out{g.create_image("ripples_displacement", desc), g.create_image("ripples_normal", desc), size_m,
                    centre};
  auto texels = create_surface_texels(g, "ripples", n);
  auto pass = g.add_pass("ripples_surface", graph::QueueType::Compute);
  pass.read(in.frame, Access::StorageBufferReadCompute);
  pass.read(in.lines, Access::StorageBufferReadCompute);
  pass.read(state, Access::StorageBufferReadCompute);
  texels.displacement = pass.write(texels.displacement, Access::StorageBufferWriteCompute);
  texels.normal = pass.write(texels.normal, Access::StorageBufferWriteCompute);
  pass.execute([this, in, state, texels, n](const graph::PassResources& r, VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, surface_.pipeline);
    vk::PushDescriptors()
        .storage_buffer(0, r.buffer(in.frame))
        .storage_buffer(1, r.buffer(in.lines))
        .storage_buffer(2, r.buffer(state))
        .storage_buffer(5, r.buffer(texels.displacement))
        .storage_buffer(6, r.buffer(texels.normal))
        .push(ctx_, cmd, surface_);
    vk::push_constants(cmd, surface_, int32_t(0));
    vkCmdDispatch(cmd, (n + 7) / 8, (n + 7) / 8, 1);
  });
  return add_surface_copy_pass(g, "ripples_copy", texels, out, n);
}

} // namespace snell::passes
