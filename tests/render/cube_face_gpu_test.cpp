// Cube-face selection on the device: a cube whose every texel holds its own
// face and (s, t) at its centre is sampled (nearest, one mip) along chosen
// directions by a compute probe, and the face and coordinates it returns are
// compared with the issue's published directions and with the Vulkan
// specification's table (engine/render/cube_face.cpp, itself tested against
// the table in cube_face_test.cpp). Tolerance: half a texel, 1 / (2 * 512).
#include "engine/render/cube_face.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/upload.hpp"
#include "engine/vk/pipeline.hpp"
#include "shaders/cube_probe.comp.spv.h"
#include "tests/support/vulkan_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <glm/vec4.hpp>

namespace snell::test {
namespace {

constexpr uint32_t kSize = 512;
constexpr double kHalfTexel = 0.5 / kSize;

class CubeFaceGpuTest : public VulkanTest {
protected:
  std::vector<glm::vec4> probe(const std::vector<glm::vec4>& dirs) {
    render::Executor executor(ctx());
    std::vector<float> texels(size_t(6) * kSize * kSize * 4);
    for (uint32_t f = 0; f < 6; ++f)
      for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
          float* t = &texels[((size_t(f) * kSize + y) * kSize + x) * 4];
          t[0] = float(f), t[1] = (x + 0.5f) / kSize, t[2] = (y + 0.5f) / kSize, t[3] = 1.0f;
        }
    vk::ImageSpec spec{VK_FORMAT_R32G32B32A32_SFLOAT, kSize, kSize, 6, 1, VK_SAMPLE_COUNT_1_BIT, true,
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
    vk::Image cube(ctx(), spec, "face-coded cube");
    render::upload_image(ctx(), executor, cube, texels.data(), texels.size() * sizeof(float),
                         render::kSampledInFragment);
    auto sampler = vk::make_sampler(ctx(), "nearest", VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
    const auto pipeline = vk::make_compute_pipeline(
        ctx(), "cube_probe", snell_spv_cube_probe_comp,
        {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
         {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
         {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
        sizeof(uint32_t));
    const VkDeviceSize bytes = dirs.size() * sizeof(glm::vec4);
    vk::Buffer in(ctx(), bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload, "probe directions");
    vk::Buffer out(ctx(), bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Readback, "probe results");
    std::memcpy(in.mapped(), dirs.data(), bytes);
    graph::Graph g;
    const auto c = render::import_owned(g, "cube", cube, render::kSampledInFragment, render::kSampledInFragment);
    const auto d = render::import_owned(g, "directions", in, render::kHostWritten, {});
    auto o = render::import_owned(g, "results", out, {}, render::kHostRead, true);
    auto pass = g.add_pass("cube_probe", graph::QueueType::Compute);
    pass.read(c, graph::Access::SampledCompute);
    pass.read(d, graph::Access::StorageBufferReadCompute);
    o = pass.write(o, graph::Access::StorageBufferWriteCompute);
    const uint32_t count = uint32_t(dirs.size());
    pass.execute([&, c, d, o, count](const graph::PassResources& r, VkCommandBuffer cmd) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline);
      vk::PushDescriptors().sampled(0, r.view(c), sampler.get()).storage_buffer(1, r.buffer(d)).storage_buffer(2, r.buffer(o))
          .push(ctx(), cmd, pipeline);
      vk::push_constants(cmd, pipeline, count);
      vkCmdDispatch(cmd, (count + 63) / 64, 1, 1);
    });
    render::run_once(ctx(), executor, g);
    out.invalidate();
    std::vector<glm::vec4> result(dirs.size());
    std::memcpy(result.data(), out.mapped(), bytes);
    return result;
  }
};

TEST_F(CubeFaceGpuTest, TheIssuesDirectionsSampleTheSpecifiedFaceAndTexel) {
  struct Case { glm::vec4 d; float face, s, t; };
  const std::vector<Case> cases = {{{1, 0.2f, -0.3f, 0}, 0, 0.65f, 0.40f},
                                   {{-0.1f, -1, 0.4f, 0}, 3, 0.45f, 0.30f},
                                   {{0.3f, 0.2f, -1, 0}, 5, 0.35f, 0.40f},
                                   // The seed's example: -Y, s = 0.652, t = 0.413 (not its printed 0.587).
                                   {{0.287f, -0.944f, 0.164f, 0}, 3, 0.652f, 0.413f}};
  std::vector<glm::vec4> dirs;
  for (const auto& c : cases) dirs.push_back(c.d);
  const auto got = probe(dirs);
  for (size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(got[i].x, cases[i].face) << i;
    EXPECT_NEAR(got[i].y, cases[i].s, kHalfTexel + 1e-3) << i;  // + the printed values' rounding
    EXPECT_NEAR(got[i].z, cases[i].t, kHalfTexel + 1e-3) << i;
  }
}

TEST_F(CubeFaceGpuTest, EveryDirectionSamplesWhereTheSpecificationsTableSays) {
  std::vector<glm::vec4> dirs;
  for (int i = 0; i < 4000; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / 4000.0, rad = std::sqrt(1 - z * z), ph = i * 2.399963229728653;
    const glm::dvec3 r(rad * std::cos(ph), z, rad * std::sin(ph));
    double a[3] = {std::abs(r.x), std::abs(r.y), std::abs(r.z)};
    std::sort(a, a + 3);
    if (a[2] - a[1] < 0.01 * a[2]) continue;  // near an edge, where a driver may pick either face
    dirs.emplace_back(float(r.x), float(r.y), float(r.z), 0.0f);
  }
  const auto got = probe(dirs);
  int faces[6] = {};
  double worst = 0;
  for (size_t i = 0; i < dirs.size(); ++i) {
    const render::CubeCoord want = render::vulkan_cube_face(glm::dvec3(dirs[i]));
    ASSERT_EQ(got[i].x, float(want.face)) << i;
    worst = std::max({worst, std::abs(got[i].y - want.s), std::abs(got[i].z - want.t)});
    ++faces[want.face];
  }
  EXPECT_LE(worst, kHalfTexel + 1e-6) << "worst (s, t) error " << worst;
  for (int f = 0; f < 6; ++f) EXPECT_GT(faces[f], 100) << "face " << f;
}

} // namespace
} // namespace snell::test
