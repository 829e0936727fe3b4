#include "engine/graph/access.hpp"

#include "engine/core/error.hpp"

#include <array>

namespace snell::graph {
namespace {

constexpr VkPipelineStageFlags2 kColorOut = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kDepthTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkPipelineStageFlags2 kVert = VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
constexpr VkPipelineStageFlags2 kFrag = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags2 kComp = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kXfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;

constexpr VkImageLayout kNoLayout = VK_IMAGE_LAYOUT_UNDEFINED;
constexpr VkImageLayout kColorL = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
constexpr VkImageLayout kReadOnlyL = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
constexpr VkImageLayout kGeneralL = VK_IMAGE_LAYOUT_GENERAL;

constexpr VkImageUsageFlags kColorU = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
constexpr VkImageUsageFlags kDepthU = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
constexpr VkImageUsageFlags kSampledU = VK_IMAGE_USAGE_SAMPLED_BIT;
constexpr VkImageUsageFlags kStorageU = VK_IMAGE_USAGE_STORAGE_BIT;
constexpr VkBufferUsageFlags kSsboU = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

// Columns: stage, access, layout, writes, is_image, is_buffer, image usage, buffer usage, name, loads.
// Order must match enum class Access.
const std::array<AccessInfo, kAccessCount> kTable = {{
    {kColorOut, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kColorL, true, true, false, kColorU, 0,
     "ColorAttachmentWrite", false},
    {kColorOut, VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kColorL,
     true, true, false, kColorU, 0, "ColorAttachmentReadWrite", true},
    {kColorOut, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kColorL, true, true, false, kColorU, 0,
     "ResolveWrite", false},
    {kDepthTests,
     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
     VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, true, true, false, kDepthU, 0,
     "DepthStencilWrite", false},
    {kDepthTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
     VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, false, true, false, kDepthU, 0,
     "DepthStencilRead", false},
    {kVert, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, kReadOnlyL, false, true, false, kSampledU, 0,
     "SampledVertex", false},
    {kFrag, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, kReadOnlyL, false, true, false, kSampledU, 0,
     "SampledFragment", false},
    {kComp, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, kReadOnlyL, false, true, false, kSampledU, 0,
     "SampledCompute", false},
    {kComp, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, kGeneralL, false, true, false, kStorageU, 0,
     "StorageImageReadCompute", false},
    {kComp, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kGeneralL, true, true, false, kStorageU, 0,
     "StorageImageWriteCompute", false},
    {kComp, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kGeneralL, true,
     true, false, kStorageU, 0, "StorageImageReadWriteCompute", true},
    {kComp, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, kNoLayout, false, false, true, 0, kSsboU,
     "StorageBufferReadCompute", false},
    {kComp, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kNoLayout, true, false, true, 0, kSsboU,
     "StorageBufferWriteCompute", false},
    {kComp, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kNoLayout, true,
     false, true, 0, kSsboU, "StorageBufferReadWriteCompute", true},
    {kVert, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, kNoLayout, false, false, true, 0, kSsboU,
     "StorageBufferReadVertex", false},
    {kVert | kFrag | kComp, VK_ACCESS_2_UNIFORM_READ_BIT, kNoLayout, false, false, true, 0,
     VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "UniformBufferRead", false},
    {VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT, kNoLayout,
     false, false, true, 0, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "VertexBuffer", false},
    {VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT, kNoLayout, false, false, true, 0,
     VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "IndexBuffer", false},
    {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT, kNoLayout, false,
     false, true, 0, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, "IndirectBuffer", false},
    // Transfer accesses apply to images and buffers; the layout only matters for images.
    {kXfer, VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, false, true, true,
     VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "TransferSrc", false},
    {kXfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, true, true, true,
     VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "TransferDst", false},
    // Present: the presentation engine reads after the frame; no shader stage.
    {VK_PIPELINE_STAGE_2_NONE, 0, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, false, true, false, 0, 0, "Present",
     false},
}};

} // namespace

const AccessInfo& access_info(Access a) {
  const auto i = static_cast<uint32_t>(a);
  if (i >= kAccessCount) fail(ErrorKind::Internal, "graph: access enum value {} out of range", i);
  return kTable[i];
}

const char* to_string(Access a) { return access_info(a).name; }

const char* to_string(QueueType q) {
  switch (q) {
  case QueueType::Graphics: return "Graphics";
  case QueueType::Compute: return "Compute";
  case QueueType::Transfer: return "Transfer";
  }
  return "?";
}

VkPipelineStageFlags2 queue_stages(QueueType q) {
  switch (q) {
  case QueueType::Graphics: return ~VkPipelineStageFlags2{0};
  case QueueType::Compute:
    return VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | kXfer |
           VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_CLEAR_BIT;
  case QueueType::Transfer: return kXfer | VK_PIPELINE_STAGE_2_COPY_BIT;
  }
  return 0;
}

} // namespace snell::graph
