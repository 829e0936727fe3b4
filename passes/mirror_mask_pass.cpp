#include "passes/mirror_mask_pass.hpp"
#include "passes/render_targets.hpp"

#include "shaders/object.vert.spv.h"
#include "shaders/shared/object.h"
#include "shaders/shared/view.h"
#include "shaders/stencil_mark.frag.spv.h"

namespace snell::passes {

using graph::Access;

MirrorMaskPass::MirrorMaskPass(const vk::Context& ctx)
    : pipeline_([&] {
        vk::GraphicsPipelineDesc d;
        d.vertex_spirv = snell_spv_object_vert;
        d.fragment_spirv = snell_spv_stencil_mark_frag;
        const auto vs = VK_SHADER_STAGE_VERTEX_BIT;
        d.bindings = {{SNELL_VIEW_BINDING, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, vs},
                      {SNELL_OBJECTS_BINDING, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, vs}};
        set_object_vertex_input(d);
        d.depth_format = kMirrorDepthFormat;
        d.stencil = vk::GraphicsPipelineDesc::Stencil::Mark;
        return vk::make_graphics_pipeline(ctx, "mirror_mask", d);
      }()),
      ctx_(ctx) {}

graph::ImageHandle MirrorMaskPass::add(graph::Graph& g, const std::string& name, const ViewInputs& view,
                                       const ObjectInputs& o, const std::vector<ObjectDraw>& draws) const {
  auto mask = g.create_image(name + "_depth", {kMirrorDepthFormat, view.width, view.height});
  auto pass = g.add_pass(name + "_mask", graph::QueueType::Graphics);
  pass.read(view.uniforms, Access::UniformBufferRead);
  pass.read(o.objects, Access::StorageBufferReadVertex);
  pass.read(o.vertices, Access::VertexBuffer);
  pass.read(o.indices, Access::IndexBuffer);
  mask = pass.write(mask, Access::DepthStencilWrite);
  pass.render_pass({.depth = graph::DepthAttachment{mask, graph::Load::Clear}});  // depth far, stencil 0
  pass.execute([this, view, o, draws](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.pipeline);
    vk::PushDescriptors()
        .uniform_buffer(SNELL_VIEW_BINDING, r.buffer(view.uniforms))
        .storage_buffer(SNELL_OBJECTS_BINDING, r.buffer(o.objects))
        .push(ctx_, cmd, pipeline_);
    const VkBuffer vb = r.buffer(o.vertices);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    vkCmdBindIndexBuffer(cmd, r.buffer(o.indices), 0, VK_INDEX_TYPE_UINT32);
    for (const ObjectDraw& d : draws) vkCmdDrawIndexed(cmd, d.index_count, 1, d.first_index, d.vertex_offset, d.object);
    vkCmdEndRendering(cmd);
  });
  return mask;
}

} // namespace snell::passes
