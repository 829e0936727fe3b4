#pragma once
// The one access enum of the render graph and its table: every access maps to
// a synchronization2 stage, access mask, image layout and derived usage.
#include <vulkan/vulkan_core.h>

#include <cstdint>

namespace snell::graph {

enum class QueueType : uint8_t { Graphics, Compute, Transfer };

enum class Access : uint8_t {
  ColorAttachmentWrite,
  ColorAttachmentReadWrite,  // blend / load: reads the previous content
  ResolveWrite,
  DepthStencilWrite,         // depth test + write (clear or load: declare a read() too to load)
  DepthStencilRead,          // depth test, no write
  SampledVertex,
  SampledFragment,
  SampledCompute,
  StorageImageReadCompute,
  StorageImageWriteCompute,
  StorageImageReadWriteCompute,
  StorageBufferReadCompute,
  StorageBufferWriteCompute,
  StorageBufferReadWriteCompute,
  StorageBufferReadVertex,
  UniformBufferRead,         // vertex | fragment | compute
  VertexBuffer,
  IndexBuffer,
  IndirectBuffer,
  TransferSrc,
  TransferDst,
  Present,
};
inline constexpr uint32_t kAccessCount = static_cast<uint32_t>(Access::Present) + 1;

struct AccessInfo {
  VkPipelineStageFlags2 stage;
  VkAccessFlags2 access;
  VkImageLayout layout;  // UNDEFINED for buffer-only accesses
  bool writes;
  bool is_image;
  bool is_buffer;
  VkImageUsageFlags image_usage;
  VkBufferUsageFlags buffer_usage;
  const char* name;
  bool loads;  // read-modify-write: the write depends on the previous content
};

const AccessInfo& access_info(Access a);
const char* to_string(Access a);
const char* to_string(QueueType q);
// Stages a queue of that type supports; an access's stages are masked by it
// (UniformBufferRead on a Compute pass syncs COMPUTE_SHADER only).
VkPipelineStageFlags2 queue_stages(QueueType q);

} // namespace snell::graph
