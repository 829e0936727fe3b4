#include "tests/fft/fft_gpu_run.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/upload.hpp"
#include "engine/vk/memory.hpp"

#include <cmath>
#include <cstring>

namespace snell::test {

std::vector<float> run_fft(const vk::Context& ctx, const passes::FftPass& fft, const std::vector<float>& texels,
                           uint32_t layers, const std::vector<bool>& inverse_chain) {
  const uint32_t n = fft.n();
  const size_t bytes = texels.size() * sizeof(float);
  vk::ImageSpec spec{VK_FORMAT_R32G32B32A32_SFLOAT, n, n, layers, 1, VK_SAMPLE_COUNT_1_BIT, false,
                     VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
  vk::Image image(ctx, spec, "fft test data");
  render::Executor exec(ctx);
  const graph::ExternalState after_upload{VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};
  render::upload_image(ctx, exec, image, texels.data(), bytes, after_upload);

  vk::Buffer readback(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "fft test readback");
  graph::Graph g;
  auto img = g.import_image("fft_data", {spec.format, n, n, layers}, after_upload, {}, false);
  auto buf = g.import_buffer("fft_readback", {bytes}, {},
                             {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED}, true);
  const auto img_in = img;
  for (size_t i = 0; i < inverse_chain.size(); ++i)
    img = fft.add(g, img, layers, inverse_chain[i], "fft" + std::to_string(i));
  auto copy = g.add_pass("readback", graph::QueueType::Transfer);
  copy.read(img, graph::Access::TransferSrc);
  buf = copy.write(buf, graph::Access::TransferDst);
  copy.execute([img, buf, n, layers](const graph::PassResources& r, VkCommandBuffer cmd) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, layers};
    region.imageExtent = {n, n, 1};
    vkCmdCopyImageToBuffer(cmd, r.image(img), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(buf), 1, &region);
  });
  auto compiled = g.compile();
  exec.bind_image(img_in, image.get(), spec);
  exec.bind_buffer(buf, readback.get());
  ctx.submit_and_wait([&](VkCommandBuffer cmd) { exec.record(g, compiled, cmd); });
  readback.invalidate();
  std::vector<float> out(texels.size());
  std::memcpy(out.data(), readback.mapped(), bytes);
  return out;
}

std::vector<std::complex<double>> field(const std::vector<float>& t, uint32_t n, uint32_t f) {
  const size_t base = size_t(f / 2) * n * n * 4 + (f % 2) * 2;
  std::vector<std::complex<double>> v(size_t(n) * n);
  for (size_t i = 0; i < v.size(); ++i) v[i] = {t[base + 4 * i], t[base + 4 * i + 1]};
  return v;
}

void set_field(std::vector<float>& t, uint32_t n, uint32_t f, const std::vector<std::complex<double>>& v) {
  const size_t base = size_t(f / 2) * n * n * 4 + (f % 2) * 2;
  for (size_t i = 0; i < v.size(); ++i) {
    t[base + 4 * i] = float(v[i].real());
    t[base + 4 * i + 1] = float(v[i].imag());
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
