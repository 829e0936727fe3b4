#pragma once
// Descriptions of graph resources, subresource ranges and external states.
#include <vulkan/vulkan_core.h>

#include <compare>
#include <cstdint>

namespace snell::graph {

struct ImageDesc {
  VkFormat format = VK_FORMAT_R16G16B16A16_SFLOAT;
  uint32_t width = 1, height = 1;
  uint32_t layers = 1;
  uint32_t mips = 1;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  bool cube = false;  // cube => layers % 6 == 0 and width == height
  auto operator<=>(const ImageDesc&) const = default;
};

struct BufferDesc {
  VkDeviceSize size = 0;
  auto operator<=>(const BufferDesc&) const = default;
};

constexpr uint32_t kAll = UINT32_MAX;

// In CompiledGraph barriers the counts are always concrete (never kAll).
struct Subresource {
  uint32_t base_mip = 0, mip_count = kAll, base_layer = 0, layer_count = kAll;
  auto operator<=>(const Subresource&) const = default;
};

// State of an imported resource before the frame / the state it must be left in after it.
struct ExternalState {
  VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 access = 0;
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  auto operator<=>(const ExternalState&) const = default;
};

} // namespace snell::graph
