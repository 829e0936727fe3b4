#include "tests/fft/fft_gpu_run.hpp"
#include "engine/render/executor.hpp"
#include "engine/vk/memory.hpp"

#include <cmath>
#include <cstring>

namespace snell::test {

std::vector<float> run_fft(const vk::Context& ctx, const passes::FftPass& fft, const std::vector<float>& data,
                           uint32_t layers, const std::vector<bool>& inverse_chain) {
  const size_t bytes = data.size() * sizeof(float);
  vk::Buffer buffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload, "fft test data");
  std::memcpy(buffer.mapped(), data.data(), bytes);
  render::Executor exec(ctx);
  graph::Graph g;
  const graph::ExternalState host_written{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT};
  const graph::ExternalState host_read{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
  auto buf = g.import_buffer("fft_data", {bytes}, host_written, host_read, true);
  const auto buf_in = buf;
  for (size_t i = 0; i < inverse_chain.size(); ++i)
    buf = fft.add(g, buf, layers, inverse_chain[i], "fft" + std::to_string(i));
  auto compiled = g.compile();
  exec.bind_buffer(buf_in, buffer.get());
  ctx.submit_and_wait([&](VkCommandBuffer cmd) { exec.record(g, compiled, cmd); });
  std::vector<float> out(data.size());
  std::memcpy(out.data(), buffer.mapped(), bytes);
  return out;
}

std::vector<std::complex<double>> field(const std::vector<float>& t, uint32_t n, uint32_t f, uint32_t per) {
  const size_t floats = 2 * per, base = size_t(f / per) * n * n * floats + (f % per) * 2;
  std::vector<std::complex<double>> v(size_t(n) * n);
  for (size_t i = 0; i < v.size(); ++i) v[i] = {t[base + floats * i], t[base + floats * i + 1]};
  return v;
}

void set_field(std::vector<float>& t, uint32_t n, uint32_t f, const std::vector<std::complex<double>>& v,
               uint32_t per) {
  const size_t floats = 2 * per, base = size_t(f / per) * n * n * floats + (f % per) * 2;
  for (size_t i = 0; i < v.size(); ++i) {
    t[base + floats * i] = float(v[i].real());
    t[base + floats * i + 1] = float(v[i].imag());
  }
}

double relative_rms(const std::vector<std::complex<double>>& a, const std::vector<std::complex<double>>& b) {
  double num = 0, den = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    num += std::norm(a[i] - b[i]);
    den += std::norm(b[i]);
  }
  return std::sqrt(num / den);
}

} // namespace snell::test
