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

void RipplesPass::add_compute(graph::Graph& g, const char* name, const vk::Pipeline& pipeline,
                              const RippleInputs& in, uint32_t step, std::initializer_list<Bound> buffers,
                              uint32_t groups_x, uint32_t groups_y) const {
  auto pass = g.add_pass(name, graph::QueueType::Compute);
  std::vector<std::pair<uint32_t, graph::BufferHandle>> bound = {{0, in.frame}, {1, in.lines}};
  pass.read(in.frame, Access::StorageBufferReadCompute);
  pass.read(in.lines, Access::StorageBufferReadCompute);
  for (const Bound& b : buffers) {
    if (b.write) *b.buffer = pass.write(*b.buffer, b.access);
    else pass.read(*b.buffer, b.access);
    bound.emplace_back(b.binding, *b.buffer);
  }
  pass.execute([this, p = &pipeline, bound, k = int32_t(step), groups_x, groups_y](const graph::PassResources& r,
                                                                                   VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p->pipeline);
    vk::PushDescriptors d;
    for (const auto& [binding, buffer] : bound) d.storage_buffer(binding, r.buffer(buffer));
    d.push(ctx_, cmd, *p);
    vk::push_constants(cmd, *p, k);
    vkCmdDispatch(cmd, groups_x, groups_y, 1);
  });
}

graph::BufferHandle RipplesPass::add_rest(graph::Graph& g, const RippleInputs& in, graph::BufferHandle state) const {
  const uint32_t tiles = (in.n + 7) / 8;
  add_compute(g, "ripples_rest", rest_, in, 0, {{3, &state, Access::StorageBufferWriteCompute, true}}, tiles, tiles);
  return state;
}

graph::BufferHandle RipplesPass::add_step(graph::Graph& g, const RippleInputs& in, uint32_t step,
                                          graph::BufferHandle from, graph::BufferHandle to) const {
  const uint32_t n = in.n, tiles = (n + 7) / 8, lines = (n + 31) / 32;
  auto rhs = g.create_buffer("ripples_rhs", {VkDeviceSize(n) * n * sizeof(float)});
  add_compute(g, "ripples_rhs", rhs_, in, step,
              {{2, &from, Access::StorageBufferReadCompute, false},
               {3, &to, Access::StorageBufferWriteCompute, true},
               {4, &rhs, Access::StorageBufferWriteCompute, true}},
              tiles, tiles);
  add_compute(g, "ripples_rows", rows_, in, step, {{4, &rhs, Access::StorageBufferReadWriteCompute, true}}, lines, 1);
  add_compute(g, "ripples_cols", cols_, in, step,
              {{3, &to, Access::StorageBufferReadWriteCompute, true},
               {4, &rhs, Access::StorageBufferReadWriteCompute, true}},
              lines, 1);
  return to;
}

SurfaceImages RipplesPass::add_surface(graph::Graph& g, const RippleInputs& in, graph::BufferHandle state,
                                       double size_m, glm::dvec2 centre) const {
  const uint32_t n = in.n, tiles = (n + 7) / 8;
  const graph::ImageDesc desc{VK_FORMAT_R32G32B32A32_SFLOAT, n, n};
  SurfaceImages out{g.create_image("ripples_displacement", desc), g.create_image("ripples_normal", desc), size_m,
                    centre};
  auto texels = create_surface_texels(g, "ripples", n);
  add_compute(g, "ripples_surface", surface_, in, 0,
              {{2, &state, Access::StorageBufferReadCompute, false},
               {5, &texels.displacement, Access::StorageBufferWriteCompute, true},
               {6, &texels.normal, Access::StorageBufferWriteCompute, true}},
              tiles, tiles);
  return add_surface_copy_pass(g, "ripples_copy", texels, out, n);
}

} // namespace snell::passes
