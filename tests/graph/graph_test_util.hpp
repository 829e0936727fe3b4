#pragma once
// Shared helpers for the render-graph tests: short flag names, a no-op
// PassResources, and readable barrier printing for failure messages.
#include "engine/core/error.hpp"
#include "engine/graph/graph.hpp"
#include "engine/graph/vk_names.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

namespace snell::graph::test {

inline constexpr VkPipelineStageFlags2 kNoStage = VK_PIPELINE_STAGE_2_NONE;
inline constexpr VkPipelineStageFlags2 kColorOut = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
inline constexpr VkPipelineStageFlags2 kFrag = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
inline constexpr VkPipelineStageFlags2 kVert = VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
inline constexpr VkPipelineStageFlags2 kComp = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
inline constexpr VkPipelineStageFlags2 kXfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
inline constexpr VkPipelineStageFlags2 kDepth =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
inline constexpr VkAccessFlags2 kNoAccess = 0;
inline constexpr VkAccessFlags2 kColorW = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
inline constexpr VkAccessFlags2 kSampled = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
inline constexpr VkAccessFlags2 kStorageW = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
inline constexpr VkAccessFlags2 kXferR = VK_ACCESS_2_TRANSFER_READ_BIT;
inline constexpr VkAccessFlags2 kXferW = VK_ACCESS_2_TRANSFER_WRITE_BIT;
inline constexpr VkImageLayout kUndef = VK_IMAGE_LAYOUT_UNDEFINED;
inline constexpr VkImageLayout kColorL = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
inline constexpr VkImageLayout kReadL = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
inline constexpr VkImageLayout kGeneral = VK_IMAGE_LAYOUT_GENERAL;
inline constexpr VkImageLayout kXferSrcL = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
inline constexpr VkImageLayout kXferDstL = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
inline constexpr VkImageLayout kPresentL = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;

// Whole single-mip single-layer range.
inline Subresource one(uint32_t mip = 0, uint32_t layer = 0) { return Subresource{mip, 1, layer, 1}; }

inline ImageBarrier ib(uint32_t image, Subresource r, VkPipelineStageFlags2 ss, VkAccessFlags2 sa,
                       VkPipelineStageFlags2 ds, VkAccessFlags2 da, VkImageLayout o, VkImageLayout n) {
  return ImageBarrier{image, r, ss, ds, sa, da, o, n};
}
inline BufferBarrier bb(uint32_t buffer, VkPipelineStageFlags2 ss, VkAccessFlags2 sa, VkPipelineStageFlags2 ds,
                        VkAccessFlags2 da) {
  return BufferBarrier{buffer, ss, ds, sa, da};
}

// The first pass writes into an output image so the chain is kept.
inline ExternalState present_final() { return ExternalState{kNoStage, kNoAccess, kPresentL}; }

inline std::vector<std::string> order_names(const CompiledGraph& cg) {
  std::vector<std::string> out;
  for (const auto& p : cg.passes) out.push_back(p.name);
  return out;
}

inline const CompiledPass& pass_named(const CompiledGraph& cg, const std::string& name) {
  for (const auto& p : cg.passes)
    if (p.name == name) return p;
  throw std::runtime_error("no scheduled pass named " + name);
}

class NoopResources final : public PassResources {
public:
  VkImage image(ImageHandle) const override { return VK_NULL_HANDLE; }
  VkImageView view(ImageHandle, Subresource) const override { return VK_NULL_HANDLE; }
  VkBuffer buffer(BufferHandle) const override { return VK_NULL_HANDLE; }
};

} // namespace snell::graph::test

// gtest printers so mismatches read as Vulkan names, not bytes.
namespace snell::graph {
inline void PrintTo(const ImageBarrier& b, std::ostream* os) {
  *os << fmt::format("{{img {} mip {}+{} layer {}+{}: {}/{} -> {}/{}, {} -> {}}}", b.image, b.range.base_mip,
                     b.range.mip_count, b.range.base_layer, b.range.layer_count, stage_string(b.src_stage),
                     access_string(b.src_access), stage_string(b.dst_stage), access_string(b.dst_access),
                     layout_string(b.old_layout), layout_string(b.new_layout));
}
inline void PrintTo(const BufferBarrier& b, std::ostream* os) {
  *os << fmt::format("{{buf {}: {}/{} -> {}/{}}}", b.buffer, stage_string(b.src_stage), access_string(b.src_access),
                     stage_string(b.dst_stage), access_string(b.dst_access));
}
} // namespace snell::graph
