#include "passes/water_surface_pass.hpp"
#include "passes/background_pass.hpp"
#include "passes/render_targets.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include "engine/core/error.hpp"
#include "shaders/shared/frame.h"
#include "shaders/shared/view.h"
#include "shaders/water_surface.frag.spv.h"
#include "shaders/water_surface.vert.spv.h"

namespace snell::passes {

using graph::Access;

WaterSurfacePass::WaterSurfacePass(const vk::Context& ctx, uint32_t cascades, uint32_t tile_mask, const FresnelChoice& fresnel,
                                   uint32_t env_param, VkSampleCountFlagBits samples,
                                   const WaterComposite& composite, bool masked)
    : pipeline_([&] {
        vk::GraphicsPipelineDesc d;
        d.vertex_spirv = snell_spv_water_surface_vert;
        d.fragment_spirv = snell_spv_water_surface_frag;
        const auto vf = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
        d.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, vf},
                      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                      {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
                      {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT, SNELL_MAX_CASCADES},
                      {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                      {6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                      {7, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                      {SNELL_VIEW_BINDING, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, vf}};
        d.color_formats = {BackgroundPass::kHdrFormat};
        d.depth_format = masked ? kMirrorDepthFormat : kSceneDepthFormat;
        if (masked) d.stencil = vk::GraphicsPipelineDesc::Stencil::Equal;
        d.samples = samples;
        d.depth_test = true;
        d.depth_write = true;
        d.specialization = {cascades,
                            tile_mask,
                            uint32_t(fresnel.model),
                            std::bit_cast<uint32_t>(fresnel.cg_bias),
                            std::bit_cast<uint32_t>(fresnel.cg_scale),
                            std::bit_cast<uint32_t>(fresnel.cg_power),
                            env_param,
                            composite.local_reflection ? 1u : 0u,
                            std::bit_cast<uint32_t>(composite.reflection_ripple),
                            composite.refraction ? 1u : 0u,
                            std::bit_cast<uint32_t>(composite.refraction_ripple),
                            composite.foam ? 1u : 0u,
                            composite.fog ? 1u : 0u};
        return vk::make_graphics_pipeline(ctx, "water_surface", d);
      }()),
      ctx_(ctx), cascades_(cascades), composite_(composite), masked_(masked) {}

WaterSurfacePass::Output WaterSurfacePass::add(graph::Graph& g, const SceneInputs& in, const ViewInputs& view,
                                               const std::vector<SurfaceImages>& surfaces, const Grid& grid,
                                               graph::ImageHandle hdr, graph::ImageHandle depth,
                                               const WaterViews& views) const {
  if (surfaces.size() != cascades_)
    fail(ErrorKind::Internal, "water_surface: built for {} cascades, given {}", cascades_, surfaces.size());
  if (views.reflection.has_value() != composite_.local_reflection ||
      views.refraction.has_value() != composite_.refraction)
    fail(ErrorKind::Internal, "water_surface: built for reflection {} refraction {}, given {} and {}",
         composite_.local_reflection, composite_.refraction, views.reflection.has_value(), views.refraction.has_value());
  if (masked_ && hdr.version == 0)
    fail(ErrorKind::Internal, "water_surface: a mirror's water draws over its view, which has not been drawn");
  auto pass = g.add_pass("water_surface", graph::QueueType::Graphics);
  read_scene(pass, in, view);
  pass.read(grid.vertices, Access::StorageBufferReadVertex);
  pass.read(grid.indices, Access::IndexBuffer);
  for (const auto& s : surfaces) pass.read(s.normal, Access::SampledFragment);
  for (const auto& v : {views.reflection, views.refraction})
    if (v) pass.read(*v, Access::SampledFragment);
  // Without a view its binding holds the environment map, which the shader never reads there.
  const graph::ImageHandle local = views.reflection.value_or(in.env_map);
  const graph::ImageHandle below = views.refraction.value_or(in.env_map);
  // Over what an earlier pass drew (objects: a written version of the
  // targets), the water loads both and depth-tests against it.
  const bool over = hdr.version > 0;
  if (over) pass.read(depth, Access::DepthStencilWrite);  // load: keeps the objects' depth
  hdr = pass.write(hdr, over ? Access::ColorAttachmentReadWrite : Access::ColorAttachmentWrite);
  depth = pass.write(depth, Access::DepthStencilWrite);
  // Pixels without water are written by the background pass, behind this
  // one: as the first to draw, it neither clears nor loads colour. Depth (and
  // a mirror's view's stencil, which holds its outline) is cleared or loaded.
  pass.render_pass({.color = {{hdr}}, .depth = graph::DepthAttachment{depth}});
  pass.execute([this, in, view, surfaces, grid, local, below](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    set_view_scissor(cmd, view);  // a mirror's view: its bounds
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.pipeline);
    vk::PushDescriptors d;
    d.uniform_buffer(0, r.buffer(in.uniforms))
        .uniform_buffer(SNELL_VIEW_BINDING, r.buffer(view.uniforms))
        .sampled(1, r.view(in.environment), in.linear_clamp)
        .sampled(4, r.view(in.env_map), in.env_map_sampler)
        .sampled(6, r.view(local), in.linear_clamp)
        .sampled(7, r.view(below), in.linear_clamp)
        .storage_buffer(2, r.buffer(grid.vertices));
    // Elements past the scene's cascades repeat the last; the shader reads only kCascades of them.
    for (uint32_t i = 0; i < SNELL_MAX_CASCADES; ++i) {
      const auto& s = surfaces[std::min<size_t>(i, surfaces.size() - 1)];
      d.sampled(3, r.view(s.normal), s.tiles ? in.linear_repeat : in.linear_clamp,
                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, i);
    }
    d.push(ctx_, cmd, pipeline_);
    vkCmdBindIndexBuffer(cmd, r.buffer(grid.indices), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, grid.index_count, 1, 0, 0, 0);
    vkCmdEndRendering(cmd);
  });
  return {hdr, depth};
}

} // namespace snell::passes
