#include "passes/fft_pass.hpp"
#include "engine/core/error.hpp"
#include "engine/vk/check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>
#include "shaders/fft_lines.comp.spv.h"
#include "shaders/fft_lines_array.comp.spv.h"
#include "shaders/fft_cols.comp.spv.h"
#include "shaders/fft_cols_array.comp.spv.h"

namespace snell::passes {
namespace {

using graph::Access;

constexpr uint32_t kElemsPerInvocation = 16;  // radix-16 stages: n/16 invocations per line
constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr uint32_t kTmpPad = 4;  // elements (64 bytes) added to each row of the intermediate (= PITCH - N in shared/fft.h)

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
uint32_t lines_per_workgroup(const vk::Context& ctx, uint32_t n) {
  const auto& lim = ctx.properties().limits;
  const uint32_t t = threads_per_line(n);
  uint32_t lines = 1;
  while (t * lines * 2 <= kMinInvocations && lines * 2 <= n && n * 16 * lines * 2 <= std::min(kMaxSharedBytes, lim.maxComputeSharedMemorySize) &&
         t * lines * 2 <= lim.maxComputeWorkGroupInvocations && lines * 2 <= lim.maxComputeWorkGroupSize[1])
    lines *= 2;
  return lines;
}

uint32_t checked_n(const vk::Context& ctx, uint32_t n) {
  if (n < 16 || n > 4096 || (n & (n - 1)) != 0)
    bad_input("FftPass: n = {} is not supported (n must be a power of two in 16..4096)", n);
  const auto& lim = ctx.properties().limits;
  const uint32_t shared_bytes = n * 16;  // one vec4 (two complex) per element
  if (shared_bytes > lim.maxComputeSharedMemorySize)
    fail(ErrorKind::Unsupported, "FftPass: n = {} needs {} bytes of shared memory > maxComputeSharedMemorySize = {} on '{}'",
         n, shared_bytes, lim.maxComputeSharedMemorySize, ctx.device_name());
  const uint32_t threads = threads_per_line(n);
  if (threads > lim.maxComputeWorkGroupInvocations)
    fail(ErrorKind::Unsupported, "FftPass: n = {} needs {} invocations > maxComputeWorkGroupInvocations = {}", n,
         threads, lim.maxComputeWorkGroupInvocations);
  if (threads > lim.maxComputeWorkGroupSize[0])
    fail(ErrorKind::Unsupported, "FftPass: n = {} needs {} invocations > maxComputeWorkGroupSize[0] = {}", n, threads,
         lim.maxComputeWorkGroupSize[0]);
  if (n > lim.maxComputeWorkGroupCount[0])
    fail(ErrorKind::Unsupported, "FftPass: n = {} workgroups > maxComputeWorkGroupCount[0] = {}", n,
         lim.maxComputeWorkGroupCount[0]);
  return n;
}

vk::Pipeline make_pipeline(const vk::Context& ctx, const std::string& name, std::span<const uint32_t> spirv,
                           uint32_t n, uint32_t lines) {
  vk::Pipeline p;
  p.bind_point = VK_PIPELINE_BIND_POINT_COMPUTE;
  p.push_stages = VK_SHADER_STAGE_COMPUTE_BIT;
  const VkDescriptorSetLayoutBinding b[3] = {
      {0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
      {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo dci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dci.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  dci.bindingCount = 3;
  dci.pBindings = b;
  VkDescriptorSetLayout dsl;
  SNELL_VK(vkCreateDescriptorSetLayout(ctx.device(), &dci, nullptr, &dsl));
  p.set_layout = vk::UniqueDescriptorSetLayout(ctx.device(), dsl);
  ctx.name(dsl, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, name + " set layout");

  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, 2 * sizeof(uint32_t)};
  VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  lci.setLayoutCount = 1;
  lci.pSetLayouts = &dsl;
  lci.pushConstantRangeCount = 1;
  lci.pPushConstantRanges = &range;
  VkPipelineLayout pl;
  SNELL_VK(vkCreatePipelineLayout(ctx.device(), &lci, nullptr, &pl));
  p.layout = vk::UniquePipelineLayout(ctx.device(), pl);
  ctx.name(pl, VK_OBJECT_TYPE_PIPELINE_LAYOUT, name + " layout");

  VkShaderModuleCreateInfo mci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  mci.codeSize = spirv.size_bytes();
  mci.pCode = spirv.data();
  VkShaderModule m;
  SNELL_VK(vkCreateShaderModule(ctx.device(), &mci, nullptr, &m));
  vk::UniqueShaderModule module(ctx.device(), m);

  uint32_t log2n = 0;
  while ((1u << log2n) < n) ++log2n;
  // Specialisation: local size x, N, radix-16 stage count, remainder radix,
  // radix 32 x N/32, lines per workgroup (local size y), 256 as straight-line 16 x 16.
  const std::array<uint32_t, 7> spec = {threads_per_line(n), n, log2n / 4, 1u << (log2n % 4),
                                        uses_two_stages32(n) ? 1u : 0u, lines, n == 256 ? 1u : 0u};
  std::array<VkSpecializationMapEntry, 7> entries{};
  for (uint32_t i = 0; i < 7; ++i) entries[i] = {i, i * 4, 4};
  VkSpecializationInfo si{7, entries.data(), sizeof(spec), spec.data()};
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module,
              "main", &si};
  ci.layout = p.layout;
  VkPipeline pipe;
  SNELL_VK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &pipe));
  p.pipeline = vk::UniquePipeline(ctx.device(), pipe);
  ctx.name(pipe, VK_OBJECT_TYPE_PIPELINE, name);
  return p;
}

} // namespace

FftPass::FftPass(const vk::Context& ctx, uint32_t n)
    : ctx_(ctx),
      n_(checked_n(ctx, n)),
      lines_(lines_per_workgroup(ctx, n)),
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
  for (int arr = 0; arr < 2; ++arr)
    for (int col = 0; col < 2; ++col) {
      auto spirv = col ? (arr ? std::span<const uint32_t>(snell_spv_fft_cols_array_comp)
                              : std::span<const uint32_t>(snell_spv_fft_cols_comp))
                       : (arr ? std::span<const uint32_t>(snell_spv_fft_lines_array_comp)
                              : std::span<const uint32_t>(snell_spv_fft_lines_comp));
      pipe_[arr][col] = make_pipeline(ctx, fmt::format("fft{}_{}{}", n, col ? "cols" : "rows", arr ? "_array" : ""),
                                      spirv, n, lines_);
    }
}

graph::ImageHandle FftPass::add(graph::Graph& g, graph::ImageHandle in, uint32_t layers, bool inverse,
                                const std::string& name) const {
  const graph::ImageDesc& d = g.image_desc(in.index);
  const std::string& img = g.image_name(in.index);
  if (d.format != kFormat)
    bad_input("FftPass '{}': image '{}' has format {} (need VK_FORMAT_R32G32B32A32_SFLOAT = {})", name, img,
              int(d.format), int(kFormat));
  if (d.width != n_ || d.height != n_)
    bad_input("FftPass '{}': image '{}' is {}x{}, this FftPass is for {}x{}", name, img, d.width, d.height, n_, n_);
  if (layers == 0 || layers > d.layers)
    bad_input("FftPass '{}': layers = {} for image '{}' with {} layer(s)", name, layers, img, d.layers);
  if (layers > ctx_.properties().limits.maxComputeWorkGroupCount[2])
    fail(ErrorKind::Unsupported, "FftPass '{}': layers = {} > maxComputeWorkGroupCount[2] = {}", name, layers,
         ctx_.properties().limits.maxComputeWorkGroupCount[2]);

  // The intermediate is a storage buffer (see shared/fft.h), one per group of
  // layers that fits maxStorageBufferRange; each group is one dispatch.
  const VkDeviceSize layer_bytes = VkDeviceSize(n_) * (n_ + kTmpPad) * 4 * sizeof(float);
  const VkDeviceSize max_range = ctx_.properties().limits.maxStorageBufferRange;
  if (layer_bytes > max_range)
    fail(ErrorKind::Unsupported, "FftPass '{}': n = {} needs a {}-byte intermediate per layer > maxStorageBufferRange = {}",
         name, n_, layer_bytes, max_range);
  const uint32_t per_group = uint32_t(std::min<VkDeviceSize>(layers, max_range / layer_bytes));
  struct Group {
    uint32_t layer0, count;
    graph::BufferHandle tmp;
  };
  std::vector<Group> groups;
  for (uint32_t l = 0; l < layers; l += per_group) {
    const uint32_t c = std::min(per_group, layers - l);
    groups.push_back({l, c, g.create_buffer(fmt::format("{}_tmp{}", name, groups.size()), {layer_bytes * c})});
  }

  const graph::Subresource sub{0, 1, 0, layers};
  struct Push {
    float conj;
    uint32_t layer0;
  };
  const float conj = inverse ? 1.0f : -1.0f;
  const vk::Pipeline* rows = &pipe_[layers > 1][0];
  const vk::Pipeline* cols = &pipe_[layers > 1][1];
  VkBuffer tw = twiddles_.get();
  const uint32_t groups_x = n_ / lines_;
  const vk::Context* ctx = &ctx_;
  auto record = [ctx, tw, groups_x, conj](const vk::Pipeline* p, VkImageView view, const std::vector<Group>& gs,
                                   const graph::PassResources& res, VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p->pipeline);
    for (const Group& gr : gs) {
      vk::PushDescriptors().storage_image(0, view).storage_buffer(1, res.buffer(gr.tmp)).storage_buffer(2, tw).push(
          *ctx, cmd, *p);
      vk::push_constants(cmd, *p, Push{conj, gr.layer0});
      vkCmdDispatch(cmd, groups_x, 1, gr.count);
    }
  };

  auto r = g.add_pass(name + "_rows", graph::QueueType::Compute);
  r.read(in, Access::StorageImageReadCompute, sub);
  for (Group& gr : groups) gr.tmp = r.write(gr.tmp, Access::StorageBufferWriteCompute);
  r.execute([record, rows, in, sub, groups](const graph::PassResources& res, VkCommandBuffer cmd) {
    record(rows, res.view(in, sub), groups, res, cmd);
  });

  auto c = g.add_pass(name + "_cols", graph::QueueType::Compute);
  for (const Group& gr : groups) c.read(gr.tmp, Access::StorageBufferReadCompute);
  auto out = c.write(in, Access::StorageImageWriteCompute, sub);
  c.execute([record, cols, out, sub, groups](const graph::PassResources& res, VkCommandBuffer cmd) {
    record(cols, res.view(out, sub), groups, res, cmd);
  });
  return out;
}

} // namespace snell::passes
