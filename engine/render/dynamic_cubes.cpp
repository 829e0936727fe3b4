#include "engine/render/dynamic_cubes.hpp"
#include "engine/core/error.hpp"
#include "engine/render/cube_camera.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/upload.hpp"
#include "engine/scene/motion.hpp"
#include "passes/background_pass.hpp"
#include "passes/cube_face_copy_pass.hpp"

#include <bit>
#include <cstring>

#include <fmt/format.h>

namespace snell::render {

bool DynamicCubes::needed(const scene::Scene& s) { return !owners(s).empty(); }

std::vector<uint32_t> DynamicCubes::owners(const scene::Scene& s) {
  std::vector<uint32_t> out;
  for (size_t i = 0; i < s.objects.size(); ++i)
    if (s.objects[i].cube_map.enabled()) out.push_back(uint32_t(i));
  return out;
}

DynamicCubes::DynamicCubes(const vk::Context& ctx, const scene::Scene& scene)
    : far_(scene.camera.far), water_height_(scene.water.height_m), water_(scene.water.enabled) {
  // The mips are blitted: the format must allow it, and filters linearly where it can.
  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), passes::BackgroundPass::kHdrFormat, &fp);
  const VkFormatFeatureFlags blit = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT;
  if ((fp.optimalTilingFeatures & blit) != blit)
    fail(ErrorKind::Unsupported, "{}: objects.N.cube_map: '{}' cannot blit RGBA32F images, which the cube maps' mips "
                                 "need; set every objects.N.cube_map.update to \"none\"", scene.source.string(),
         ctx.device_name());
  blit_filter_ = (fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT) ? VK_FILTER_LINEAR
                                                                                                : VK_FILTER_NEAREST;
  for (const uint32_t i : owners(scene)) {
    const scene::Object& o = scene.objects[i];
    Cube c;
    c.object = i;
    c.name = "cube_" + (o.name.empty() ? std::to_string(i) : o.name);
    c.centre = c.position = o.position;
    c.motion = o.motion;
    c.size = uint32_t(o.cube_map.resolution);
    const auto update = scene::parse_cube_update(o.cube_map.update);
    if (!update)  // the scene loader checked it
      fail(ErrorKind::Internal, "objects.{}.cube_map.update = \"{}\"", i, o.cube_map.update);
    c.update = *update;
    c.mips = uint32_t(std::bit_width(c.size));  // down to 1x1: looked up with the pixel's footprint
    const vk::ImageSpec spec{passes::BackgroundPass::kHdrFormat, c.size, c.size, 6, c.mips, VK_SAMPLE_COUNT_1_BIT, true,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT};  // src: readbacks in tests
    c.image = vk::Image(ctx, spec, c.name);
    for (uint32_t f = 0; f < 6; ++f)
      c.view_uniforms[f] = vk::Buffer(ctx, sizeof(gpu::ViewUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                      vk::MemoryUse::Upload, fmt::format("{}/{}/view_uniforms", c.name, cube_face_name(f)));
    c.multiview_uniforms = vk::Buffer(ctx, 6 * sizeof(gpu::ViewUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                      vk::MemoryUse::Upload, c.name + "/multiview/view_uniforms");
    cubes_.push_back(std::move(c));
  }
}

void DynamicCubes::move_to(double t) {
  for (Cube& c : cubes_)
    if (c.motion.moves()) c.centre = c.position + scene::motion_offset(c.motion, t);
}

std::vector<graph::ImageHandle> DynamicCubes::add(graph::Graph& g, const DrawFace& draw_face,
                                                  const DrawFaces& draw_faces) {
  std::vector<graph::ImageHandle> out;
  faces_rendered_ = 0;
  for (Cube& c : cubes_) {
    const vk::ImageSpec& s = c.image.spec();
    // Its first frame starts from nothing and renders every face; later ones find it sampled.
    const graph::ExternalState initial = c.frames == 0 ? graph::ExternalState{} : kSampledInFragment;
    auto cube = g.import_history(c.name, graph::ImageDesc{s.format, s.width, s.height, 6, c.mips, s.samples, true},
                                 initial, kSampledInFragment, c.image.get());
    const std::vector<uint32_t> faces = scene::cube_faces_for_frame(c.update, c.frames);
    if (multiview_ && draw_faces && faces.size() == 6) cube = add_in_one_pass(g, c, cube, draw_faces);
    else
      for (const uint32_t f : faces) {
        const graph::NameScope scope(g, fmt::format("{}/{}", c.name, cube_face_name(f)));
        const CubeFaceCamera cam = cube_face_camera(c.centre, f, kNear, far_);
        View view;
        view.camera = cam.camera;
        view.width = view.height = c.size;
        view.under_water = water_ && c.centre.y < water_height_;
        const auto uniforms = import_owned(g, "view_uniforms", c.view_uniforms[f], kHostWritten, {});
        const passes::ViewInputs vin{uniforms, c.size, c.size, cam.mirrored};
        const graph::ImageHandle target = draw_face(vin, view, c.object);
        // The water (if drawn) has projected its grid into view.grid by now.
        const gpu::ViewUniforms u = make_view_uniforms(view);
        std::memcpy(c.view_uniforms[f].mapped(), &u, sizeof(u));
        cube = passes::add_cube_face_copy_pass(g, target, cube, f, c.size);
        ++faces_rendered_;
      }
    {
      const graph::NameScope scope(g, c.name);
      cube = passes::add_cube_mip_passes(g, cube, faces, c.size, c.mips, blit_filter_);
    }
    out.push_back(cube);
  }
  return out;
}

graph::ImageHandle DynamicCubes::add_in_one_pass(graph::Graph& g, Cube& c, graph::ImageHandle cube,
                                                const DrawFaces& draw_faces) {
  const graph::NameScope scope(g, c.name + "/multiview");
  bool mirrored = false;
  for (uint32_t f = 0; f < 6; ++f) {
    const CubeFaceCamera cam = cube_face_camera(c.centre, f, kNear, far_);
    if (f > 0 && cam.mirrored != mirrored)  // one front face for all six views
      fail(ErrorKind::Internal, "{}: its faces' cameras differ in handedness", c.name);
    mirrored = cam.mirrored;
    View view;
    view.camera = cam.camera;
    view.width = view.height = c.size;
    const gpu::ViewUniforms u = make_view_uniforms(view);
    std::memcpy(static_cast<char*>(c.multiview_uniforms.mapped()) + f * sizeof(u), &u, sizeof(u));
  }
  passes::ViewInputs vin{import_owned(g, "view_uniforms", c.multiview_uniforms, kHostWritten, {}), c.size, c.size,
                         mirrored};
  vin.view_mask = 0x3f;
  faces_rendered_ += 6;
  return passes::add_cube_face_copy_pass(g, draw_faces(vin, c.object), cube, 0, c.size, 6);
}

void DynamicCubes::commit_frame() {
  for (Cube& c : cubes_) ++c.frames;
}

std::vector<float> DynamicCubes::read(const vk::Context& ctx, Executor& executor, size_t slot) const {
  const Cube& c = cubes_.at(slot);
  if (c.frames == 0) fail(ErrorKind::Internal, "{}: read before its first frame", c.name);
  const VkDeviceSize face = VkDeviceSize(c.size) * c.size * 16;
  vk::Buffer readback(ctx, 6 * face, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, c.name + " readback");
  graph::Graph g;
  const auto cube = import_owned(g, c.name, c.image, kSampledInFragment, kSampledInFragment);
  auto buf = import_owned(g, "readback", readback, {}, kHostRead, true);
  auto pass = g.add_pass("read_cube", graph::QueueType::Transfer);
  pass.read(cube, graph::Access::TransferSrc);
  buf = pass.write(buf, graph::Access::TransferDst);
  const uint32_t n = c.size;
  pass.execute([cube, buf, n](const graph::PassResources& r, VkCommandBuffer cmd) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 6};
    region.imageExtent = {n, n, 1};
    vkCmdCopyImageToBuffer(cmd, r.image(cube), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(buf), 1, &region);
  });
  run_once(ctx, executor, g);
  readback.invalidate();
  std::vector<float> out(size_t(6) * n * n * 4);
  std::memcpy(out.data(), readback.mapped(), out.size() * sizeof(float));
  return out;
}

} // namespace snell::render
