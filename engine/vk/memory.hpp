#pragma once
// Buffer and Image: a Vulkan buffer/image with its own dedicated memory, named
// for debug-utils. One allocation per resource keeps ownership simple; the
// render graph's pooling keeps the count small.
#include "engine/vk/context.hpp"
#include <string>

namespace snell::vk {

enum class MemoryUse { DeviceLocal, Upload /*host visible, coherent*/, Readback /*host visible, cached if possible*/ };

class Buffer {
public:
  Buffer() = default;
  Buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use, const std::string& name);
  VkBuffer get() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }  // null for DeviceLocal
  void invalidate() const;                 // make device writes visible to the host (non-coherent memory)

private:
  VkDevice device_ = VK_NULL_HANDLE;
  UniqueBufferHandle buffer_;
  UniqueMemory memory_;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
  bool coherent_ = true;
};

struct ImageSpec {
  VkFormat format = VK_FORMAT_R16G16B16A16_SFLOAT;
  uint32_t width = 1, height = 1, layers = 1, mips = 1;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  bool cube = false;
  VkImageUsageFlags usage = 0;
};

class Image {
public:
  Image() = default;
  Image(const Context& ctx, const ImageSpec& spec, const std::string& name);
  VkImage get() const { return image_; }
  const ImageSpec& spec() const { return spec_; }
  VkImageAspectFlags aspect() const;

private:
  UniqueImageHandle image_;
  UniqueMemory memory_;
  ImageSpec spec_;
};

bool is_depth_format(VkFormat f);
bool has_stencil(VkFormat f);
VkImageAspectFlags aspect_of(VkFormat f);

// A view of part of an image; `cube` asks for VK_IMAGE_VIEW_TYPE_CUBE (layer_count 6).
// A depth-stencil image is viewed by its depth alone where it cannot be an
// attachment, or where `sampled` says the view is for a shader to read.
UniqueImageView make_view(const Context& ctx, VkImage image, const ImageSpec& spec, uint32_t base_mip,
                          uint32_t mip_count, uint32_t base_layer, uint32_t layer_count, bool cube,
                          const std::string& name, bool sampled = false);

} // namespace snell::vk
