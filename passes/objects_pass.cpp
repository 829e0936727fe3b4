#include "passes/objects_pass.hpp"
#include "passes/background_pass.hpp"
#include "passes/render_targets.hpp"

#include "engine/core/error.hpp"
#include "engine/objects/mesh.hpp"
#include "shaders/object.frag.spv.h"
#include "shaders/object.vert.spv.h"
#include "shaders/object_multiview.frag.spv.h"
#include "shaders/object_multiview.vert.spv.h"
#include "shaders/object_inner.vert.spv.h"
#include "shaders/shared/object.h"
#include "shaders/shared/view.h"

#include <algorithm>
#include <bit>
#include <cstddef>

#include <fmt/format.h>

namespace snell::passes {

using graph::Access;

namespace {

// What every objects pass reads: the scene and view, and the objects' resources.
void read_objects(graph::PassBuilder& pass, const SceneInputs& in, const ViewInputs& view, const ObjectInputs& o) {
  read_scene(pass, in, view);
  pass.read(o.objects, Access::StorageBufferReadVertex);
  pass.read(o.vertices, Access::VertexBuffer);
  pass.read(o.indices, Access::IndexBuffer);
  pass.read(o.ibl, Access::UniformBufferRead);
  pass.read(o.prefiltered, Access::SampledFragment);
  pass.read(o.brdf_lut, Access::SampledFragment);
  for (const auto& t : o.textures) pass.read(t, Access::SampledFragment);
}

} // namespace

std::optional<graph::ImageHandle> ObjectsPass::mirror_distance(const ObjectInputs& o, const ObjectDraw& dr) const {
  if (!mirrors_ || dr.mirror < 0 || size_t(dr.mirror) >= o.mirror_distances.size()) return std::nullopt;
  return o.mirror_distances[size_t(dr.mirror)];
}

void set_object_vertex_input(vk::GraphicsPipelineDesc& d) {
  using V = objects::Vertex;
  d.vertex_bindings = {{0, sizeof(V), VK_VERTEX_INPUT_RATE_VERTEX}};
  d.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(V, position))},
                         {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(V, normal))},
                         {2, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(V, uv))},
                         {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(V, tangent))},
                         {4, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(V, color))}};
}

ObjectsPass::ObjectsPass(const vk::Context& ctx, Stage stage, const FresnelChoice& fresnel, uint32_t env_param,
                         VkSampleCountFlagBits samples, const std::vector<ObjectPipelineKey>& keys, const Options& opt)
    : ctx_(ctx), stage_(stage), cull_front_(opt.output == SNELL_OUTPUT_BACK_FACES), double_(opt.double_refraction),
      cubes_(opt.dynamic_cubes), backdrop_(stage == Stage::Glass), mirrors_(opt.planar_mirrors), masked_(opt.masked),
      view_mask_(opt.multiview ? 0x3fu : 0u) {
  if (opt.multiview && (stage != Stage::Opaque || samples != VK_SAMPLE_COUNT_1_BIT || opt.double_refraction || opt.masked))
    fail(ErrorKind::Internal, "objects: multiview pipelines are opaque, single-sample, without double refraction");
  const uint32_t output = opt.output;
  const bool double_refraction = opt.double_refraction, dynamic_cubes = opt.dynamic_cubes, masked = opt.masked;
  for (const ObjectPipelineKey& key : keys) {
    const auto [kind, alpha] = key;
    const bool blended = alpha == SNELL_ALPHA_BLEND || alpha == SNELL_ALPHA_ADDITIVE;
    if (blended != (stage == Stage::Blend))
      fail(ErrorKind::Internal, "objects: alpha handling {} in the {} pass", alpha, blended ? "opaque" : "blend");
    vk::GraphicsPipelineDesc d;
    d.vertex_spirv = opt.multiview          ? std::span<const uint32_t>(snell_spv_object_multiview_vert)
                     : double_refraction ? std::span<const uint32_t>(snell_spv_object_inner_vert)
                                         : std::span<const uint32_t>(snell_spv_object_vert);
    d.fragment_spirv = opt.multiview ? std::span<const uint32_t>(snell_spv_object_multiview_frag)
                                     : std::span<const uint32_t>(snell_spv_object_frag);
    d.view_mask = view_mask_;
    const auto vf = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    const auto fs = VK_SHADER_STAGE_FRAGMENT_BIT;
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fs},
                  {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_VIEW_BINDING, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, vf},
                  {SNELL_OBJECTS_BINDING, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, vf},
                  {7, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {8, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_IBL_BINDING, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fs},
                  {SNELL_TEXTURES_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_METAL_ROUGH_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_NORMAL_MAP_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_OCCLUSION_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_EMISSIVE_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_GLASS_BACK_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_BACKDROP_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_MIRROR_VIEW_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_MIRROR_DISTANCE_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_BACKDROP_BLUR_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                  {SNELL_BACKDROP_DISTANCE_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs}};
    // Vertex input, not pulling: the fixed-function fetch is the fast path
    // on GPUs, every mesh (analytic or glTF, repacked after its accessors
    // are checked) has this one layout, and on lavapipe the fetch compiles
    // into the vertex shader either way.
    set_object_vertex_input(d);
    if (double_refraction) {  // d_N, a stream of its own that only these pipelines read
      d.vertex_bindings.push_back({1, sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX});
      d.vertex_attributes.push_back({5, 1, VK_FORMAT_R32_SFLOAT, 0});
    }
    d.color_formats = {BackgroundPass::kHdrFormat};
    d.depth_format = masked ? kMirrorDepthFormat : kSceneDepthFormat;
    if (masked) d.stencil = vk::GraphicsPipelineDesc::Stencil::Equal;
    d.samples = samples;
    d.depth_test = true;
    d.depth_write = !blended;  // blended objects test against everything, hide nothing
    d.blend = blended;
    d.additive = alpha == SNELL_ALPHA_ADDITIVE;
    d.alpha_to_coverage = alpha == SNELL_ALPHA_COVERAGE;
    d.dynamic_cull_mode = true;   // per draw: ObjectDraw::double_sided
    d.dynamic_front_face = true;  // mirrored views reverse the winding
    d.specialization = {uint32_t(fresnel.model), env_param, uint32_t(kind), uint32_t(alpha), output,
                        double_refraction ? 1u : 0u, dynamic_cubes ? 1u : 0u, std::bit_cast<uint32_t>(fresnel.cg_bias),
                        std::bit_cast<uint32_t>(fresnel.cg_scale), std::bit_cast<uint32_t>(fresnel.cg_power),
                        backdrop_ ? 1u : 0u, opt.planar_mirrors ? 1u : 0u, opt.fog ? 1u : 0u, opt.screen_steps,
                        opt.blurred_backdrop ? 1u : 0u, opt.rough_mirrors ? 1u : 0u};
    pipelines_.emplace_back(key, vk::make_graphics_pipeline(ctx, fmt::format("objects kind {} alpha {}", kind, alpha), d));
  }
}

void ObjectsPass::push(const graph::PassResources& r, VkCommandBuffer cmd, const SceneInputs& in,
                       const ViewInputs& view, const ObjectInputs& o, const ObjectDraw& dr) const {
  vk::PushDescriptors d;
  for (uint32_t k = 0; k < 5; ++k)
    d.sampled(SNELL_TEXTURES_BINDING + k, r.view(o.textures.at(dr.textures[k])), o.samplers.at(dr.samplers[k]));
  // A draw with a dynamic cube map reads it where the others read the
  // environment: sharp (mirror, glass) and prefiltered (metal).
  const bool cube = cubes_ && dr.cube >= 0;
  const VkImageView env = cube ? r.view(o.cubes.at(size_t(dr.cube))) : r.view(in.environment);
  d
      .uniform_buffer(0, r.buffer(in.uniforms))
      .uniform_buffer(SNELL_VIEW_BINDING, r.buffer(view.uniforms))
      .sampled(1, env, in.linear_clamp)
      .sampled(4, r.view(in.env_map), in.env_map_sampler)
      .storage_buffer(SNELL_OBJECTS_BINDING, r.buffer(o.objects))
      .sampled(7, cube ? env : r.view(o.prefiltered), o.prefiltered_sampler)
      .sampled(8, r.view(o.brdf_lut), in.linear_clamp)
      .uniform_buffer(SNELL_IBL_BINDING, r.buffer(o.ibl))
      // Without double refraction the white stand-in, which the shader never reads there.
      .sampled(SNELL_GLASS_BACK_BINDING, r.view(double_ && o.glass_back ? *o.glass_back : o.textures.at(0)),
               in.linear_clamp)
      // Likewise outside objects_glass.
      .sampled(SNELL_BACKDROP_BINDING, r.view(backdrop_ && o.backdrop ? *o.backdrop : o.textures.at(0)), in.linear_clamp)
      .sampled(SNELL_MIRROR_VIEW_BINDING,
               r.view(mirrors_ && dr.mirror >= 0 ? o.mirrors.at(size_t(dr.mirror)) : o.textures.at(0)), in.linear_clamp)
      .sampled(SNELL_MIRROR_DISTANCE_BINDING, r.view(mirror_distance(o, dr).value_or(o.textures.at(0))), in.linear_clamp)
      .sampled(SNELL_BACKDROP_BLUR_BINDING, r.view(backdrop_ && o.backdrop_blur ? *o.backdrop_blur : o.textures.at(0)),
               in.linear_clamp)
      .sampled(SNELL_BACKDROP_DISTANCE_BINDING,
               r.view(backdrop_ && o.backdrop_distance ? *o.backdrop_distance : o.textures.at(0)), in.linear_clamp)
      .push(ctx_, cmd, pipelines_.front().second);  // one layout for every pipeline
}

void ObjectsPass::draw(const graph::PassResources& r, VkCommandBuffer cmd, const SceneInputs& in,
                       const ViewInputs& view, const ObjectInputs& o, const std::vector<ObjectDraw>& draws) const {
  const VkBuffer vbs[2] = {r.buffer(o.vertices), r.buffer(o.inner)};
  const VkDeviceSize offsets[2] = {0, 0};
  vkCmdBindVertexBuffers(cmd, 0, double_ ? 2 : 1, vbs, offsets);
  vkCmdBindIndexBuffer(cmd, r.buffer(o.indices), 0, VK_INDEX_TYPE_UINT32);
  ObjectDraw pushed{};  // whose textures and samplers are bound now
  push(r, cmd, in, view, o, pushed);
  const vk::Pipeline* bound = nullptr;
  std::optional<VkCullModeFlags> culling;
  auto issue = [&](const ObjectDraw& dr, const vk::Pipeline& p) {
    if (&p != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline), bound = &p;
    const VkCullModeFlags cull = stage_ == Stage::Blend || dr.double_sided ? VK_CULL_MODE_NONE
                                 : cull_front_                             ? VK_CULL_MODE_FRONT_BIT
                                                                           : VK_CULL_MODE_BACK_BIT;
    if (culling != cull) vkCmdSetCullMode(cmd, cull), culling = cull;
    if (dr.textures != pushed.textures || dr.samplers != pushed.samplers || (cubes_ && dr.cube != pushed.cube) ||
        (mirrors_ && dr.mirror != pushed.mirror))
      push(r, cmd, in, view, o, pushed = dr);
    vkCmdDrawIndexed(cmd, dr.index_count, 1, dr.first_index, dr.vertex_offset, dr.object);
  };
  if (stage_ != Stage::Blend) {
    // Grouped by pipeline: order does not matter under a depth test with writes.
    for (const auto& [key, pipeline] : pipelines_)
      for (const ObjectDraw& dr : draws)
        if (dr.key == key) issue(dr, pipeline);
    return;
  }
  // Blended: in the order given (back to front).
  for (const ObjectDraw& dr : draws) {
    const vk::Pipeline* p = nullptr;
    for (const auto& [key, pipeline] : pipelines_)
      if (key == dr.key) p = &pipeline;
    if (!p) fail(ErrorKind::Internal, "objects_blend: no pipeline for kind {} alpha {}", dr.key.first, dr.key.second);
    issue(dr, *p);
  }
}

ObjectsPass::Output ObjectsPass::add(graph::Graph& g, const SceneInputs& in, const ViewInputs& view,
                                     const ObjectInputs& o, const std::vector<ObjectDraw>& draws,
                                     graph::ImageHandle hdr, graph::ImageHandle depth,
                                     std::optional<graph::ImageHandle> resolve_into) const {
  const bool opaque = stage_ == Stage::Opaque, glass = stage_ == Stage::Glass;
  if (glass && !o.backdrop) fail(ErrorKind::Internal, "objects_glass: no glass_backdrop given");
  auto pass = g.add_pass(opaque ? "objects_opaque" : glass ? "objects_glass" : "objects_blend", graph::QueueType::Graphics);
  read_objects(pass, in, view, o);
  if (double_) pass.read(o.inner, Access::VertexBuffer);
  if (double_ && o.glass_back) pass.read(*o.glass_back, Access::SampledFragment);
  if (cubes_)
    for (const auto& c : o.cubes) pass.read(c, Access::SampledFragment);
  if (mirrors_) {
    for (const auto& m : o.mirrors) pass.read(m, Access::SampledFragment);
    for (const auto& m : o.mirror_distances)
      if (m) pass.read(*m, Access::SampledFragment);
  }
  if (glass) {
    pass.read(*o.backdrop, Access::SampledFragment);
    if (o.backdrop_blur) pass.read(*o.backdrop_blur, Access::SampledFragment);
    if (o.backdrop_distance) pass.read(*o.backdrop_distance, Access::SampledFragment);
  }
  std::optional<graph::ImageHandle> resolved;
  if (glass) {  // over the frame: loads both
    pass.read(depth, Access::DepthStencilWrite);
    hdr = pass.write(hdr, Access::ColorAttachmentReadWrite);
    depth = pass.write(depth, Access::DepthStencilWrite);
  } else if (opaque) {
    hdr = pass.write(hdr, Access::ColorAttachmentWrite);
    depth = pass.write(depth, Access::DepthStencilWrite);
  } else {
    pass.read(depth, Access::DepthStencilRead);
    hdr = pass.write(hdr, Access::ColorAttachmentReadWrite);
    if (resolve_into) resolved = pass.write(*resolve_into, Access::ResolveWrite);
  }
  // Opaque: where no object is, a later pass (water, background) writes, so
  // colour is loaded only where an earlier pass drew; depth is cleared where
  // nothing wrote it. Glass and blend draw over the frame: loaded; blend tests
  // depth read-only and resolves the samples at the end.
  if (view.view_mask != view_mask_)
    fail(ErrorKind::Internal, "objects: view mask {:#x}, its pipelines were built for {:#x}", view.view_mask,
         view_mask_);
  pass.render_pass({.color = {{.image = hdr, .resolve = resolved}},
                    .depth = graph::DepthAttachment{depth},
                    .view_mask = view.view_mask});
  pass.execute([this, in, view, o, draws](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    set_front_face(cmd, view);
    set_view_scissor(cmd, view);  // a mirror's view: its bounds
    draw(r, cmd, in, view, o, draws);
    vkCmdEndRendering(cmd);
  });
  return {resolved ? *resolved : hdr, depth};
}

ObjectsPass::Output ObjectsPass::add_offscreen(graph::Graph& g, const std::string& name, const SceneInputs& in,
                                               const ViewInputs& view, const ObjectInputs& o,
                                               const std::vector<ObjectDraw>& draws) const {
  if (stage_ != Stage::Opaque) fail(ErrorKind::Internal, "{}: drawn by a blend-stage objects pass", name);
  auto target = g.create_image(name, {BackgroundPass::kHdrFormat, view.width, view.height});
  auto depth = g.create_image(name + "_depth", {kSceneDepthFormat, view.width, view.height});
  auto pass = g.add_pass(name, graph::QueueType::Graphics);
  read_objects(pass, in, view, o);
  target = pass.write(target, Access::ColorAttachmentWrite);
  depth = pass.write(depth, Access::DepthStencilWrite);
  pass.render_pass({.color = {{target, graph::Load::Clear, {{0.0f, 0.0f, 0.0f, 0.0f}}}},
                    .depth = graph::DepthAttachment{depth, graph::Load::Clear}});
  pass.execute([this, in, view, o, draws](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    set_front_face(cmd, view);
    if (!draws.empty()) draw(r, cmd, in, view, o, draws);
    vkCmdEndRendering(cmd);
  });
  return {target, depth};
}

ObjectsPass::Output ObjectsPass::add_masked(graph::Graph& g, const std::string& name, const SceneInputs& in,
                                           const ViewInputs& view, const ObjectInputs& o,
                                           const std::vector<ObjectDraw>& draws, graph::ImageHandle mask) const {
  if (!masked_) fail(ErrorKind::Internal, "{}: drawn by an objects pass built without the stencil test", name);
  auto target = g.create_image(name, {BackgroundPass::kHdrFormat, view.width, view.height});
  auto pass = g.add_pass(name, graph::QueueType::Graphics);
  read_objects(pass, in, view, o);
  pass.read(mask, Access::DepthStencilWrite);  // loads the mirror's outline
  target = pass.write(target, Access::ColorAttachmentWrite);
  mask = pass.write(mask, Access::DepthStencilWrite);
  pass.render_pass({.color = {{target, graph::Load::Clear, {{0.0f, 0.0f, 0.0f, 0.0f}}}},
                    .depth = graph::DepthAttachment{mask, graph::Load::Keep}});
  pass.execute([this, in, view, o, draws](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    set_front_face(cmd, view);
    set_view_scissor(cmd, view);  // the mirror's bounds
    if (!draws.empty()) draw(r, cmd, in, view, o, draws);
    vkCmdEndRendering(cmd);
  });
  return {target, mask};
}

} // namespace snell::passes
