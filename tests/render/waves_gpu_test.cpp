// GPU sum of sines / Gerstner (shaders/water_waves.comp) against the
// double-precision CPU references in water/ (sines.hpp, gerstner.hpp).
#include "engine/render/executor.hpp"
#include "passes/capture_pass.hpp"
#include "passes/water_waves_pass.hpp"
#include "shaders/shared/waves.h"
#include "tests/support/vulkan_fixture.hpp"
#include "water/gerstner.hpp"
#include "water/phase.hpp"

#include <cmath>
#include <cstring>

namespace snell::test {
namespace {

class WavesGpuTest : public VulkanTest {
protected:
  // Evaluates the waves on an n x n image covering `size` m around `centre`; returns RGBA per texel for both images.
  void run(const std::vector<water::WaveComponent>& waves, bool gerstner, double t, uint32_t n, double size,
           glm::dvec2 centre, std::vector<float>& disp, std::vector<float>& nrm) {
    gpu::WaveSet set{};
    set.count = glm::ivec4(int(waves.size()), gerstner ? 1 : 0, 0, 0);
    for (size_t i = 0; i < waves.size(); ++i) {
      const auto& w = waves[i];
      set.waves[i].dir_k = glm::vec4(float(w.direction.x), float(w.direction.y), float(w.wavenumber), float(w.amplitude_m));
      set.waves[i].phase = glm::vec4(water::phase_f32(w.phase_rate, t), float(w.steepness), 0, 0);
    }
    vk::Buffer wave_buf(ctx(), sizeof(set), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload, "test waves");
    std::memcpy(wave_buf.mapped(), &set, sizeof(set));
    const VkDeviceSize bytes = VkDeviceSize(n) * n * 16;
    vk::Buffer rb_disp(ctx(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "rb disp");
    vk::Buffer rb_nrm(ctx(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "rb normal");

    passes::WaterWavesPass pass(ctx(), uint32_t(waves.size()), gerstner);
    graph::Graph g;
    const graph::ExternalState host_w{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT};
    const graph::ExternalState host_r{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    auto wb = g.import_buffer("waves", {sizeof(set)}, host_w, {}, false);
    auto b1 = g.import_buffer("rb_disp", {bytes}, {}, host_r, true);
    auto b2 = g.import_buffer("rb_normal", {bytes}, {}, host_r, true);
    auto surf = pass.add(g, wb, n, size, centre);
    passes::add_capture_pass(g, surf.displacement, b1, n, n);
    passes::add_capture_pass(g, surf.normal, b2, n, n);
    auto compiled = g.compile();
    render::Executor ex(ctx());
    ex.bind_buffer(wb, wave_buf.get());
    ex.bind_buffer(b1, rb_disp.get());
    ex.bind_buffer(b2, rb_nrm.get());
    ctx().submit_and_wait([&](VkCommandBuffer cmd) { ex.record(g, compiled, cmd); });
    rb_disp.invalidate();
    rb_nrm.invalidate();
    disp.resize(size_t(n) * n * 4);
    nrm.resize(size_t(n) * n * 4);
    std::memcpy(disp.data(), rb_disp.mapped(), bytes);
    std::memcpy(nrm.data(), rb_nrm.mapped(), bytes);
  }

  std::vector<water::WaveComponent> waves() {
    return {water::make_wave(0.45, 42.0, 10.0, 0.3), water::make_wave(0.16, 13.0, -33.0, 0.4),
            water::make_wave(0.04, 3.3, 71.0, 0.45), water::make_wave(0.02, 1.7, 150.0, 0.5)};
  }
};

TEST_F(WavesGpuTest, SinesMatchDoubleReference) {
  const uint32_t n = 64;
  const double size = 40.0, t = 12.5;
  const glm::dvec2 c(3.0, -7.0);
  std::vector<float> disp, nrm;
  auto w = waves();
  run(w, false, t, n, size, c, disp, nrm);
  // Tolerances: float evaluation of phases up to k*|x| ~ 100 rad: 2e-5 m in height, 1e-4 in the normal.
  double max_h = 0, max_n = 0;
  for (uint32_t j = 0; j < n; ++j)
    for (uint32_t i = 0; i < n; ++i) {
      const double x = c.x + ((i + 0.5) / n - 0.5) * size, z = c.y + ((j + 0.5) / n - 0.5) * size;
      const size_t o = (size_t(j) * n + i) * 4;
      max_h = std::max(max_h, std::abs(disp[o + 1] - water::sines_height(w, x, z, t)));
      const glm::dvec3 ref = water::sines_normal(w, x, z, t);
      for (int k = 0; k < 3; ++k) max_n = std::max(max_n, std::abs(nrm[o + k] - ref[k]));
      EXPECT_EQ(disp[o], 0.0f);
    }
  EXPECT_LT(max_h, 2e-5);
  EXPECT_LT(max_n, 1e-4);
}

TEST_F(WavesGpuTest, GerstnerMatchesDoubleReference) {
  const uint32_t n = 64;
  const double size = 40.0, t = 3.0;
  const glm::dvec2 c(0.0, 0.0);
  auto w = water::limit_steepness(waves()).waves;
  std::vector<float> disp, nrm;
  run(w, true, t, n, size, c, disp, nrm);
  double max_p = 0, max_n = 0, max_j = 0;
  for (uint32_t j = 0; j < n; ++j)
    for (uint32_t i = 0; i < n; ++i) {
      const double x = c.x + ((i + 0.5) / n - 0.5) * size, z = c.y + ((j + 0.5) / n - 0.5) * size;
      const size_t o = (size_t(j) * n + i) * 4;
      auto ref = water::gerstner_eval(w, x, z, t);
      const glm::dvec3 d = ref.position - glm::dvec3(x, 0, z);
      for (int k = 0; k < 3; ++k) max_p = std::max(max_p, std::abs(disp[o + k] - d[k]));
      for (int k = 0; k < 3; ++k) max_n = std::max(max_n, std::abs(nrm[o + k] - ref.normal[k]));
      max_j = std::max(max_j, std::abs(nrm[o + 3] - ref.jacobian));
      EXPECT_GE(nrm[o + 3], -1e-5) << "Gerstner with sum QwA <= 1 must not fold";
    }
  EXPECT_LT(max_p, 2e-5);
  EXPECT_LT(max_n, 1e-4);
  EXPECT_LT(max_j, 1e-4);
}

TEST_F(WavesGpuTest, HugeTimeMatchesReference) {
  const uint32_t n = 16;
  std::vector<float> disp, nrm;
  auto w = waves();
  const double t = 1e7;
  run(w, false, t, n, 10.0, {0, 0}, disp, nrm);
  double max_h = 0;
  for (uint32_t j = 0; j < n; ++j)
    for (uint32_t i = 0; i < n; ++i) {
      const double x = ((i + 0.5) / n - 0.5) * 10.0, z = ((j + 0.5) / n - 0.5) * 10.0;
      max_h = std::max(max_h, std::abs(disp[(size_t(j) * n + i) * 4 + 1] - water::sines_height(w, x, z, t)));
    }
  EXPECT_LT(max_h, 2e-5) << "phases are reduced mod 2 pi in double on the CPU";
}

} // namespace
} // namespace snell::test
