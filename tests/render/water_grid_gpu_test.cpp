// The water_grid compute shader (shaders/water_grid.comp with
// shared/projected_grid.h) read back from the GPU: on a flat surface every
// vertex must be the double-precision projected grid's point for its (u, v)
// (water::grid_point_on_plane, the CPU model the grid is built from).
// Tolerance: float math relative to the camera, amplified toward the horizon,
// 1e-3 of the distance from the camera; plus float rounding of the absolute
// coordinates the shader writes (1e-7 of their size).
#include "engine/render/camera.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/upload.hpp"
#include "passes/water_grid_pass.hpp"
#include "shaders/shared/frame.h"
#include "shaders/shared/view.h"
#include "shaders/shared/water_grid.h"
#include "tests/support/vulkan_fixture.hpp"
#include "water/projected_grid.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstring>

namespace snell::test {
namespace {

class WaterGridGpu : public VulkanTest {
protected:
  // The shader's vertices for a camera at eye looking at target over water at height h.
  std::vector<gpu::GridVertex> run(const water::ProjectedGrid& g, const water::WaterVolume& vol, glm::dvec3 eye,
                                   glm::ivec2 dims) {
    gpu::FrameUniforms u{};
    u.cascades[0] = glm::vec4(64.0f, float(eye.x), float(eye.z), 0.0f);  // a flat 64 m image around the eye
    vk::Buffer uniforms(ctx(), sizeof(u), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::Upload, "test frame");
    std::memcpy(uniforms.mapped(), &u, sizeof(u));
    gpu::ViewUniforms v{};
    v.grid = water::to_gpu(g, vol, eye, dims);
    vk::Buffer view_uniforms(ctx(), sizeof(v), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::Upload, "test view");
    std::memcpy(view_uniforms.mapped(), &v, sizeof(v));
    const uint32_t n = 16;
    const vk::ImageSpec spec{VK_FORMAT_R32G32B32A32_SFLOAT, n, n, 1, 1, VK_SAMPLE_COUNT_1_BIT, false,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
    vk::Image flat(ctx(), spec, "test flat displacement");
    render::Executor ex(ctx());
    const graph::ExternalState sampled{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    std::vector<float> zeros(size_t(n) * n * 4, 0.0f);
    render::upload_image(ctx(), ex, flat, zeros.data(), zeros.size() * sizeof(float), sampled);
    auto linear = vk::make_sampler(ctx(), "test linear", VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);

    const VkDeviceSize bytes = VkDeviceSize(dims.x) * dims.y * sizeof(gpu::GridVertex);
    vk::Buffer readback(ctx(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "test grid readback");
    graph::Graph gr;
    auto ub = gr.import_buffer("frame", {sizeof(u)}, render::kHostWritten, {}, false);
    auto vb = gr.import_buffer("view", {sizeof(v)}, render::kHostWritten, {}, false, view_uniforms.get());
    auto disp = gr.import_image("flat", {spec.format, n, n}, sampled, sampled, false);
    auto rb = gr.import_buffer("readback", {bytes}, {}, render::kHostRead, true);
    passes::SurfaceImages surface{disp, disp, 64.0, glm::dvec2(eye.x, eye.z), false};
    passes::SceneInputs in{ub, {}, linear.get(), linear.get()};
    passes::WaterGridPass pass(ctx(), 1, 0u);
    auto verts = pass.add(gr, in, passes::ViewInputs{vb, 1, 1}, {surface}, dims);
    auto copy = gr.add_pass("readback", graph::QueueType::Transfer);
    copy.read(verts, graph::Access::TransferSrc);
    rb = copy.write(rb, graph::Access::TransferDst);
    copy.execute([verts, rb, bytes](const graph::PassResources& r, VkCommandBuffer cmd) {
      const VkBufferCopy region{0, 0, bytes};
      vkCmdCopyBuffer(cmd, r.buffer(verts), r.buffer(rb), 1, &region);
    });
    auto compiled = gr.compile();
    ex.bind_buffer(ub, uniforms.get());
    ex.bind_image(disp, flat.get(), spec);
    ex.bind_buffer(rb, readback.get());
    ctx().submit_and_wait([&](VkCommandBuffer cmd) { ex.record(gr, compiled, cmd); });
    readback.invalidate();
    std::vector<gpu::GridVertex> out(size_t(dims.x) * dims.y);
    std::memcpy(out.data(), readback.mapped(), bytes);
    return out;
  }
};

struct Case {
  glm::dvec3 eye, target;
  double far_m;
};

TEST_F(WaterGridGpu, ShaderVerticesAreTheDoublePrecisionGrid) {
  const water::WaterVolume vol{3.0, 0.5, 0.5, 0.5};
  const glm::ivec2 dims{33, 65};
  // Far from the world origin, high above, at the water line, from below.
  for (const Case& c : {Case{{20000.0, 5.0, -35000.0}, {20010.0, 4.1, -35030.0}, 3000.0},
                        Case{{0.0, 1000.0, 0.0}, {0.0, 0.0, 1200.0}, 20000.0},
                        Case{{-7.0, 3.5, 3.0}, {-7.0, 3.5, 13.0}, 2000.0},
                        Case{{0.0, -2.0, 0.0}, {0.0, 2.0, 10.0}, 2000.0}}) {
    scene::Camera cam;
    cam.position = c.eye;
    cam.target = c.target;
    cam.fov_y_deg = 60;
    cam.near = 0.1;
    cam.far = c.far_m;
    const auto m = render::camera_matrices(cam, 16.0 / 9.0);
    const water::ProjectedGrid g = water::build_projected_grid(m.view_proj, c.eye, vol);
    ASSERT_TRUE(g.visible);
    const auto verts = run(g, vol, c.eye, dims);
    double worst = 0;
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i) {
        glm::dvec3 ref;
        ASSERT_TRUE(water::grid_point_on_plane(g, double(i) / (dims.x - 1), double(j) / (dims.y - 1), vol.height_m, ref));
        const gpu::GridVertex& v = verts[size_t(j) * dims.x + i];
        const glm::dvec3 p(v.world.x, v.world.y, v.world.z);
        const double tol = 1e-3 * glm::length(ref - c.eye) + 1e-7 * glm::length(ref) + 1e-4;
        const double err = glm::length(p - ref);
        worst = std::max(worst, err / tol);
        ASSERT_LE(err, tol) << "vertex " << i << "," << j << " eye " << c.eye.x << "," << c.eye.y << "," << c.eye.z;
        EXPECT_EQ(v.world.w, 1.0f);
        // Flat water: the base point is the vertex itself.
        ASSERT_NEAR(v.base.x, v.world.x, 1e-3 * std::abs(v.world.x) + 1e-6);
        ASSERT_NEAR(v.base.y, v.world.z, 1e-3 * std::abs(v.world.z) + 1e-6);
      }
    std::printf("eye (%g, %g, %g): worst error %.3f of the tolerance\n", c.eye.x, c.eye.y, c.eye.z, worst);
  }
}

} // namespace
} // namespace snell::test
