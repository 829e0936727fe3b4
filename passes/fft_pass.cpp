#include "passes/fft_pass.hpp"
#include "engine/core/error.hpp"
#include "engine/vk/pipeline.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>
#include "shaders/fft_cols.comp.spv.h"
#include "shaders/fft_cols_1f.comp.spv.h"
#include "shaders/fft_rows.comp.spv.h"
#include "shaders/fft_rows_1f.comp.spv.h"

namespace snell::passes {
namespace {

using graph::Access;

constexpr uint32_t kElemsPerInvocation = 16;  // radix-16 stages: n/16 invocations per line
constexpr uint32_t kSharedElemBytes = 16;  // ELEM = vec4 in shared/fft.h, for one field or two
constexpr uint32_t kTmpPad = 4;  // elements added to each row of the intermediate (= PITCH - N in shared/fft.h)

// 512 = 32 x 16 and 1024 = 32 x 32: two stages, one shared-memory exchange
// (radix 16 would need three stages, two exchanges).
bool uses_two_stages32(uint32_t n) { return n == 512 || n == 1024; }

uint32_t threads_per_line(uint32_t n) { return n / (uses_two_stages32(n) ? 32u : kElemsPerInvocation); }

// Lines per workgroup: enough for kMinInvocations invocations (lavapipe runs a
// workgroup as SIMD-8 chunks; few, larger workgroups cost less per line), within
// shared memory and workgroup-size limits. At most kMaxSharedBytes of shared
// memory per workgroup: 32 KiB (n = 1024 with 2 lines) measured slower on
// lavapipe than 16 KiB (1 line), it crowds the CPU's L1 cache.
constexpr uint32_t kMinInvocations = 64;
constexpr uint32_t kMaxSharedBytes = 16384;
// With one field a "line" here is a pair of lines (n / 2 of them).
uint32_t lines_per_workgroup(const vk::Context& ctx, uint32_t n, uint32_t fields, uint32_t elem_bytes) {
  const auto& lim = ctx.properties().limits;
  const uint32_t t = threads_per_line(n);
  const uint32_t max_lines = fields == 1 ? n / 2 : n;
  uint32_t lines = 1;
  while (t * lines * 2 <= kMinInvocations && lines * 2 <= max_lines &&
         n * elem_bytes * lines * 2 <= std::min(kMaxSharedBytes, lim.maxComputeSharedMemorySize) &&
         t * lines * 2 <= lim.maxComputeWorkGroupInvocations && lines * 2 <= lim.maxComputeWorkGroupSize[1])
    lines *= 2;
  return lines;
}

uint32_t checked_fields(uint32_t fields) {
  if (fields != 1 && fields != 2)
    bad_input("FftPass: fields_per_element = {} is not supported (1: vec2, 2: vec4 elements)", fields);
  return fields;
}

// Empty when the device can run n; else the limit it exceeds.
std::string device_limit_reason(const vk::Context& ctx, uint32_t n) {
  const auto& lim = ctx.properties().limits;
  // One vec4 per line element: two fields, or one field of two lines at once.
  const uint32_t shared_bytes = n * kSharedElemBytes;
  if (shared_bytes > lim.maxComputeSharedMemorySize)
    return fmt::format("FftPass: n = {} needs {} bytes of shared memory > maxComputeSharedMemorySize = {} on '{}'", n,
                       shared_bytes, lim.maxComputeSharedMemorySize, ctx.device_name());
  const uint32_t threads = threads_per_line(n);
  if (threads > lim.maxComputeWorkGroupInvocations)
    return fmt::format("FftPass: n = {} needs {} invocations > maxComputeWorkGroupInvocations = {}", n, threads,
                       lim.maxComputeWorkGroupInvocations);
  if (threads > lim.maxComputeWorkGroupSize[0])
    return fmt::format("FftPass: n = {} needs {} invocations > maxComputeWorkGroupSize[0] = {}", n, threads,
                       lim.maxComputeWorkGroupSize[0]);
  if (n > lim.maxComputeWorkGroupCount[0])
    return fmt::format("FftPass: n = {} workgroups > maxComputeWorkGroupCount[0] = {}", n,
                       lim.maxComputeWorkGroupCount[0]);
  return {};
}

uint32_t checked_n(const vk::Context& ctx, uint32_t n) {
  if (n < 16 || n > 4096 || (n & (n - 1)) != 0)
    bad_input("FftPass: n = {} is not supported (n must be a power of two in 16..4096)", n);
  if (auto why = device_limit_reason(ctx, n); !why.empty()) fail(ErrorKind::Unsupported, "{}", why);
  return n;
}

vk::Pipeline make_pipeline(const vk::Context& ctx, const std::string& name, std::span<const uint32_t> spirv,
                           uint32_t n, uint32_t lines) {
  uint32_t log2n = 0;
  while ((1u << log2n) < n) ++log2n;
  // Specialisation: local size x, N, radix-16 stage count, remainder radix,
  // radix 32 x N/32, lines per workgroup (local size y), 256 as straight-line 16 x 16.
  const std::vector<uint32_t> spec = {threads_per_line(n), n, log2n / 4, 1u << (log2n % 4),
                                      uses_two_stages32(n) ? 1u : 0u, lines, n == 256 ? 1u : 0u};
  // Data, intermediate, twiddles; the push constant is conj (+1 inverse, -1 forward).
  const std::vector<vk::Binding> bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                             {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                             {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
  return vk::make_compute_pipeline(ctx, name, spirv, bindings, sizeof(float), spec);
}

} // namespace

std::string FftPass::unsupported_reason(const vk::Context& ctx, uint32_t n, uint32_t /*fields_per_element*/) {
  return device_limit_reason(ctx, n);  // the same limits for one field and two (both use vec4 in shared memory)
}

FftPass::FftPass(const vk::Context& ctx, uint32_t n, uint32_t fields_per_element)
    : ctx_(ctx),
      n_(checked_n(ctx, n)),
      fields_(checked_fields(fields_per_element)),
      lines_(lines_per_workgroup(ctx, n, fields_, kSharedElemBytes)),
      twiddles_(ctx, VkDeviceSize(n) * 2 * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload,
                fmt::format("fft{} twiddles", n)) {
  // e^{+2 pi i m/n} from the exact rational angle m/n, in double, rounded once.
  std::vector<float> tw(2 * size_t(n));
  for (uint32_t m = 0; m < n; ++m) {
    const double a = 2.0 * std::numbers::pi * double(m) / double(n);
    tw[2 * m] = float(std::cos(a));
    tw[2 * m + 1] = float(std::sin(a));
  }
  std::memcpy(twiddles_.mapped(), tw.data(), tw.size() * sizeof(float));
  const bool one = fields_ == 1;
  const std::string tag = fmt::format("fft{}{}", n, one ? "_1f" : "");
  rows_ = make_pipeline(ctx, tag + "_rows", one ? std::span<const uint32_t>(snell_spv_fft_rows_1f_comp)
                                                : std::span<const uint32_t>(snell_spv_fft_rows_comp), n, lines_);
  cols_ = make_pipeline(ctx, tag + "_cols", one ? std::span<const uint32_t>(snell_spv_fft_cols_1f_comp)
                                                : std::span<const uint32_t>(snell_spv_fft_cols_comp), n, lines_);
}

graph::BufferHandle FftPass::add(graph::Graph& g, graph::BufferHandle data, uint32_t layers, bool inverse,
                                 const std::string& name) const {
  const auto& lim = ctx_.properties().limits;
  const std::string& buf = g.buffer_name(data.index);
  if (layers == 0) bad_input("FftPass '{}': layers = 0 for buffer '{}'", name, buf);
  if (g.buffer_desc(data.index).size < bytes(layers))
    bad_input("FftPass '{}': buffer '{}' has {} bytes; {} layers of {}x{} {}-byte elements need {}", name, buf,
              g.buffer_desc(data.index).size, layers, n_, n_, element_bytes(), bytes(layers));
  if (layers > lim.maxComputeWorkGroupCount[2])
    fail(ErrorKind::Unsupported, "FftPass '{}': layers = {} > maxComputeWorkGroupCount[2] = {}", name, layers,
         lim.maxComputeWorkGroupCount[2]);

  // One dispatch per group of layers whose data and intermediate fit
  // maxStorageBufferRange; each binds its own range of the data buffer.
  const VkDeviceSize layer_bytes = bytes(1);
  const VkDeviceSize tmp_layer_bytes = VkDeviceSize(n_) * (n_ + kTmpPad) * element_bytes();
  const VkDeviceSize max_range = lim.maxStorageBufferRange;
  if (tmp_layer_bytes > max_range)
    fail(ErrorKind::Unsupported, "FftPass '{}': n = {} needs a {}-byte intermediate per layer > maxStorageBufferRange = {}",
         name, n_, tmp_layer_bytes, max_range);
  if (layer_bytes % lim.minStorageBufferOffsetAlignment != 0)
    fail(ErrorKind::Unsupported, "FftPass '{}': a {}-byte layer is not a multiple of minStorageBufferOffsetAlignment = {}",
         name, layer_bytes, lim.minStorageBufferOffsetAlignment);
  const uint32_t per_group = uint32_t(std::min<VkDeviceSize>(layers, max_range / tmp_layer_bytes));
  struct Group {
    uint32_t layer0, count;
    graph::BufferHandle tmp;
  };
  std::vector<Group> groups;
  for (uint32_t l = 0; l < layers; l += per_group) {
    const uint32_t c = std::min(per_group, layers - l);
    groups.push_back({l, c, g.create_buffer(fmt::format("{}_tmp{}", name, groups.size()), {tmp_layer_bytes * c})});
  }

  const float conj = inverse ? 1.0f : -1.0f;
  VkBuffer tw = twiddles_.get();
  const uint32_t groups_x = n_ / (lines_ * (fields_ == 1 ? 2u : 1u));  // one field: two lines per invocation
  const vk::Context* ctx = &ctx_;
  auto record = [ctx, tw, groups_x, conj, layer_bytes](const vk::Pipeline* p, VkBuffer buffer,
                                                       const std::vector<Group>& gs, const graph::PassResources& res,
                                                       VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p->pipeline);
    for (const Group& gr : gs) {
      VkDescriptorBufferInfo range{buffer, layer_bytes * gr.layer0, layer_bytes * gr.count};
      vk::PushDescriptors()
          .storage_buffer(0, range.buffer, range.range, range.offset)
          .storage_buffer(1, res.buffer(gr.tmp))
          .storage_buffer(2, tw)
          .push(*ctx, cmd, *p);
      vk::push_constants(cmd, *p, conj);
      vkCmdDispatch(cmd, groups_x, 1, gr.count);
    }
  };

  auto r = g.add_pass(name + "_rows", graph::QueueType::Compute);
  r.read(data, Access::StorageBufferReadCompute);
  for (Group& gr : groups) gr.tmp = r.write(gr.tmp, Access::StorageBufferWriteCompute);
  const vk::Pipeline* rows = &rows_;
  const vk::Pipeline* cols = &cols_;
  r.execute([record, rows, data, groups](const graph::PassResources& res, VkCommandBuffer cmd) {
    record(rows, res.buffer(data), groups, res, cmd);
  });

  auto c = g.add_pass(name + "_cols", graph::QueueType::Compute);
  for (const Group& gr : groups) c.read(gr.tmp, Access::StorageBufferReadCompute);
  auto out = c.write(data, Access::StorageBufferWriteCompute);
  c.execute([record, cols, out, groups](const graph::PassResources& res, VkCommandBuffer cmd) {
    record(cols, res.buffer(out), groups, res, cmd);
  });
  return out;
}

} // namespace snell::passes
