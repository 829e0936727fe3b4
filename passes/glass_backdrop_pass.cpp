#include "passes/glass_backdrop_pass.hpp"
#include "engine/core/error.hpp"
#include "passes/background_pass.hpp"
#include "passes/blur_chain.hpp"
#include "passes/render_targets.hpp"

#include "shaders/fullscreen.vert.spv.h"
#include "shaders/glass_backdrop.frag.spv.h"

namespace snell::passes {

using graph::Access;

GlassBackdropPass::GlassBackdropPass(const vk::Context& ctx, bool chains)
    : chains_(chains),
      pipeline_([&] {
        vk::GraphicsPipelineDesc d;
        d.vertex_spirv = snell_spv_fullscreen_vert;
        d.fragment_spirv = snell_spv_glass_backdrop_frag;
        const auto fs = VK_SHADER_STAGE_FRAGMENT_BIT;
        d.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                      {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fs},
                      {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs}};
        d.color_formats = {BackgroundPass::kHdrFormat};
        if (chains) d.color_formats.insert(d.color_formats.end(), {kBlurFormat, kDistanceFormat});
        d.specialization = {chains ? 1u : 0u};
        return vk::make_graphics_pipeline(ctx, "glass_backdrop", d);
      }()),
      nearest_(vk::make_sampler(ctx, "glass_backdrop nearest", VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE)),
      ctx_(ctx) {}

GlassBackdropPass::Output GlassBackdropPass::add(graph::Graph& g, const ViewInputs& view, graph::ImageHandle hdr,
                                                 graph::ImageHandle depth,
                                                 std::optional<graph::ImageHandle> glass_front) const {
  if (chains_ && !glass_front) fail(ErrorKind::Internal, "glass_backdrop: built with chains, given no glass_front");
  const uint32_t w = view.width, h = view.height, mips = blur_chain_mips(w, h);
  Output out{g.create_image("glass_backdrop", {BackgroundPass::kHdrFormat, w, h}), std::nullopt, std::nullopt};
  auto pass = g.add_pass("glass_backdrop", graph::QueueType::Graphics);
  pass.read(view.uniforms, Access::UniformBufferRead);
  pass.read(hdr, Access::SampledFragment);
  pass.read(depth, Access::SampledFragment);
  if (chains_) pass.read(*glass_front, Access::SampledFragment);
  out.backdrop = pass.write(out.backdrop, Access::ColorAttachmentWrite);
  // The fullscreen triangle writes every pixel of each.
  graph::RenderPassDecl decl{.color = {{out.backdrop, graph::Load::Discard}}};
  if (chains_) {
    const graph::Subresource mip0{0, 1, 0, 1};
    out.blur = pass.write(g.create_image("glass_backdrop_blur", {kBlurFormat, w, h, 1, mips}),
                          Access::ColorAttachmentWrite, mip0);
    out.distance = pass.write(g.create_image("glass_backdrop_distance", {kDistanceFormat, w, h, 1, mips}),
                              Access::ColorAttachmentWrite, mip0);
    decl.color.push_back({*out.blur, graph::Load::Discard});
    decl.color.push_back({*out.distance, graph::Load::Discard});
  }
  pass.render_pass(decl);
  pass.execute([this, view, hdr, depth, glass_front](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.pipeline);
    vk::PushDescriptors()
        .sampled(0, r.view(hdr), nearest_.get())
        .sampled(1, r.view(depth), nearest_.get())
        .uniform_buffer(2, r.buffer(view.uniforms))
        .sampled(3, r.view(chains_ ? *glass_front : hdr), nearest_.get())  // without chains, unread: a stand-in
        .push(ctx_, cmd, pipeline_);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
  });
  if (chains_) {
    const graph::NameScope scope(g, "glass_backdrop");
    const auto chained = add_blur_chain_mips(g, {*out.blur, *out.distance}, w, h);
    out.blur = chained[0], out.distance = chained[1];
  }
  return out;
}

} // namespace snell::passes
