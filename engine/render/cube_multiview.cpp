#include "engine/render/cube_multiview.hpp"
#include "engine/render/cube_camera.hpp"
#include "engine/render/dynamic_cubes.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/upload.hpp"
#include "engine/render/view.hpp"
#include "passes/cube_face_copy_pass.hpp"

#include <cmath>
#include <cstring>
#include <vector>

#include <fmt/format.h>

namespace snell::render {

bool CubeMultiviewCheck::passed() const {
  for (const uint64_t n : differing)
    if (n) return false;
  return size > 0;
}

std::string CubeMultiviewCheck::describe() const {
  if (size == 0) return "not run";
  if (passed()) return fmt::format("passed at {}^2", size);
  static const char* const names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  uint64_t all = 0;
  std::string faces;
  for (int f = 0; f < 6; ++f) {
    all += differing[f];
    if (differing[f]) faces += fmt::format("{}{} {}", faces.empty() ? "" : ", ", names[f], differing[f]);
  }
  return fmt::format("failed at {}^2: {} texels differ ({})", size, all, faces);
}

bool cube_multiview_supported(const vk::Context& ctx) {
  return ctx.features().multiview && ctx.features().max_multiview_views >= 6;
}

CubeMultiviewCheck check_cube_multiview(const vk::Context& ctx, Executor& executor,
                                        const passes::BackgroundPass& background, const vk::Image& environment,
                                        VkSampler linear_clamp, const gpu::FrameUniforms& frame, uint32_t size) {
  using passes::BackgroundPass;
  constexpr VkBufferUsageFlags kUniform = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
  vk::Buffer frame_buffer(ctx, sizeof(frame), kUniform, vk::MemoryUse::Upload, "cube_multiview_check/frame_uniforms");
  std::memcpy(frame_buffer.mapped(), &frame, sizeof(frame));
  // Each face's view from a point above the origin, alone and all six in one buffer.
  std::vector<vk::Buffer> face_views;
  vk::Buffer all_views(ctx, 6 * sizeof(gpu::ViewUniforms), kUniform, vk::MemoryUse::Upload,
                       "cube_multiview_check/view_uniforms");
  bool mirrored = false;
  for (uint32_t f = 0; f < 6; ++f) {
    const CubeFaceCamera cam = cube_face_camera(glm::dvec3(0.0, 1.0, 0.0), f, DynamicCubes::kNear, 1000.0);
    mirrored = cam.mirrored;
    View v;
    v.camera = cam.camera;
    v.width = v.height = size;
    const gpu::ViewUniforms u = make_view_uniforms(v);
    face_views.emplace_back(ctx, sizeof(u), kUniform, vk::MemoryUse::Upload,
                            fmt::format("cube_multiview_check/{}/view_uniforms", cube_face_name(f)));
    std::memcpy(face_views.back().mapped(), &u, sizeof(u));
    std::memcpy(static_cast<char*>(all_views.mapped()) + f * sizeof(u), &u, sizeof(u));
  }
  const VkDeviceSize face_bytes = VkDeviceSize(size) * size * 16;
  vk::Buffer readback(ctx, 12 * face_bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback,
                      "cube_multiview_check/readback");

  graph::Graph g;
  passes::SceneInputs in;
  in.uniforms = import_owned(g, "frame_uniforms", frame_buffer, kHostWritten, {});
  in.environment = import_owned(g, "environment", environment, kSampledInFragment, kSampledInFragment);
  in.linear_clamp = in.linear_repeat = in.env_map_sampler = linear_clamp;
  in.env_map = in.environment;  // unread by the background
  const graph::ImageDesc cube_desc{BackgroundPass::kHdrFormat, size, size, 6};
  // Six passes, one a face, each into a target copied into its layer.
  auto six = g.create_image("six_passes", cube_desc);
  for (uint32_t f = 0; f < 6; ++f) {
    const graph::NameScope scope(g, cube_face_name(f));
    const passes::ViewInputs vin{import_owned(g, "view_uniforms", face_views[f], kHostWritten, {}), size, size, mirrored};
    const auto target = background.add(g, in, vin, g.create_image("target", {BackgroundPass::kHdrFormat, size, size}));
    six = passes::add_cube_face_copy_pass(g, target, six, f, size);
  }
  // One pass of six views.
  passes::ViewInputs vin{import_owned(g, "view_uniforms", all_views, kHostWritten, {}), size, size, mirrored};
  vin.view_mask = 0x3f;
  const auto multiview = background.add(g, in, vin, g.create_image("multiview", cube_desc));
  auto out = import_owned(g, "readback", readback, {}, kHostRead, true);
  auto pass = g.add_pass("read", graph::QueueType::Transfer);
  pass.read(six, graph::Access::TransferSrc);
  pass.read(multiview, graph::Access::TransferSrc);
  out = pass.write(out, graph::Access::TransferDst);
  pass.execute([six, multiview, out, size, face_bytes](const graph::PassResources& r, VkCommandBuffer cmd) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 6};
    region.imageExtent = {size, size, 1};
    vkCmdCopyImageToBuffer(cmd, r.image(six), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(out), 1, &region);
    region.bufferOffset = 6 * face_bytes;
    vkCmdCopyImageToBuffer(cmd, r.image(multiview), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(out), 1, &region);
  });
  run_once(ctx, executor, g);
  readback.invalidate();

  // Texel by texel: the two renders run the same arithmetic on the same
  // constants, so they agree to within rounding where both were written.
  CubeMultiviewCheck check;
  check.size = size;
  const float* a = static_cast<const float*>(readback.mapped());
  const float* b = a + 6 * size_t(size) * size * 4;
  for (uint32_t f = 0; f < 6; ++f)
    for (size_t t = 0; t < size_t(size) * size; ++t) {
      const size_t i = (f * size_t(size) * size + t) * 4;
      bool same = true;
      for (int c = 0; c < 4; ++c) {
        const float x = a[i + c], y = b[i + c];
        same = same && std::abs(x - y) <= 1e-5f * std::max(1.0f, std::abs(x));  // false for NaN
      }
      check.differing[f] += !same;
    }
  return check;
}

} // namespace snell::render
