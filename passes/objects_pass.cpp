#include "passes/objects_pass.hpp"
#include "passes/background_pass.hpp"
#include "passes/render_targets.hpp"

#include "engine/objects/mesh.hpp"
#include "shaders/object.frag.spv.h"
#include "shaders/object.vert.spv.h"
#include "shaders/shared/object.h"
#include "shaders/shared/view.h"

#include <cstddef>

#include <fmt/format.h>

namespace snell::passes {

using graph::Access;

ObjectsPass::ObjectsPass(const vk::Context& ctx, uint32_t fresnel, uint32_t env_param, VkSampleCountFlagBits samples,
                         const std::vector<int>& kinds)
    : ctx_(ctx) {
  for (const int kind : kinds) pipelines_.emplace_back(kind, [&] {
        vk::GraphicsPipelineDesc d;
        d.vertex_spirv = snell_spv_object_vert;
        d.fragment_spirv = snell_spv_object_frag;
        const auto vf = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
        const auto fs = VK_SHADER_STAGE_FRAGMENT_BIT;
        d.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fs},
                      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                      {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                      {SNELL_VIEW_BINDING, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, vf},
                      {SNELL_OBJECTS_BINDING, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, vf},
                      {7, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                      {8, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                      {SNELL_IBL_BINDING, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fs}};
        // Vertex input, not pulling: the fixed-function fetch is the fast path
        // on GPUs, every mesh (analytic or glTF, repacked after its accessors
        // are checked) has this one layout, and on lavapipe the fetch compiles
        // into the vertex shader either way.
        using V = objects::Vertex;
        d.vertex_bindings = {{0, sizeof(V), VK_VERTEX_INPUT_RATE_VERTEX}};
        d.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(V, position))},
                               {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(V, normal))},
                               {2, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(V, uv))},
                               {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(V, tangent))}};
        d.color_formats = {BackgroundPass::kHdrFormat};
        d.depth_format = kSceneDepthFormat;
        d.samples = samples;
        d.depth_test = true;
        d.depth_write = true;
        d.cull = VK_CULL_MODE_NONE;  // planes are seen from both sides
        d.specialization = {fresnel, env_param, uint32_t(kind)};
        return vk::make_graphics_pipeline(ctx, fmt::format("objects_opaque kind {}", kind), d);
      }());
}

ObjectsPass::Output ObjectsPass::add(graph::Graph& g, const SceneInputs& in, const ViewInputs& view,
                                     const ObjectInputs& o, const std::vector<ObjectDraw>& draws,
                                     graph::ImageHandle hdr, graph::ImageHandle depth) const {
  auto pass = g.add_pass("objects_opaque", graph::QueueType::Graphics);
  pass.read(in.uniforms, Access::UniformBufferRead);
  pass.read(view.uniforms, Access::UniformBufferRead);
  pass.read(in.environment, Access::SampledFragment);
  pass.read(in.env_map, Access::SampledFragment);
  pass.read(o.objects, Access::StorageBufferReadVertex);
  pass.read(o.vertices, Access::VertexBuffer);
  pass.read(o.indices, Access::IndexBuffer);
  pass.read(o.ibl, Access::UniformBufferRead);
  pass.read(o.prefiltered, Access::SampledFragment);
  pass.read(o.brdf_lut, Access::SampledFragment);
  hdr = pass.write(hdr, Access::ColorAttachmentWrite);
  depth = pass.write(depth, Access::DepthStencilWrite);
  pass.execute([this, in, view, o, draws, hdr, depth](const graph::PassResources& r, VkCommandBuffer cmd) {
    const auto c = r.attachment_use(hdr), z = r.attachment_use(depth);
    // Where no object is, a later pass (water, background) writes: colour need not be cleared.
    begin_rendering(cmd, view.width, view.height, {r.view(hdr), c.load(VK_ATTACHMENT_LOAD_OP_DONT_CARE), {}},
                    {r.view(depth), z.load(VK_ATTACHMENT_LOAD_OP_CLEAR), 0.0f, z.store()});
    const vk::Pipeline& layout_of = pipelines_.front().second;  // one layout for all kinds
    vk::PushDescriptors()
        .uniform_buffer(0, r.buffer(in.uniforms))
        .uniform_buffer(SNELL_VIEW_BINDING, r.buffer(view.uniforms))
        .sampled(1, r.view(in.environment), in.linear_clamp)
        .sampled(4, r.view(in.env_map), in.env_map_sampler)
        .storage_buffer(SNELL_OBJECTS_BINDING, r.buffer(o.objects))
        .sampled(7, r.view(o.prefiltered), o.prefiltered_sampler)
        .sampled(8, r.view(o.brdf_lut), in.linear_clamp)
        .uniform_buffer(SNELL_IBL_BINDING, r.buffer(o.ibl))
        .push(ctx_, cmd, layout_of);
    const VkBuffer vb = r.buffer(o.vertices);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    vkCmdBindIndexBuffer(cmd, r.buffer(o.indices), 0, VK_INDEX_TYPE_UINT32);
    // One pipeline per material kind (its specialization constant).
    for (const auto& [kind, pipeline] : pipelines_) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline);
      for (const ObjectDraw& d : draws)
        if (d.kind == kind) vkCmdDrawIndexed(cmd, d.index_count, 1, d.first_index, d.vertex_offset, d.object);
    }
    vkCmdEndRendering(cmd);
  });
  return {hdr, depth};
}

} // namespace snell::passes
