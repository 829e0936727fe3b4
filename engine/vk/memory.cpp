#include "engine/vk/memory.hpp"
#include "engine/vk/check.hpp"

namespace snell::vk {

Buffer::Buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
               const std::string& name)
    : device_(ctx.device()), size_(size) {
  VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  ci.size = size;
  ci.usage = usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer b;
  SNELL_VK(vkCreateBuffer(device_, &ci, nullptr, &b));
  buffer_ = UniqueBufferHandle(device_, b);
  ctx.name(b, VK_OBJECT_TYPE_BUFFER, name);

  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device_, b, &req);
  uint32_t type = 0;
  if (use == MemoryUse::DeviceLocal) {
    type = ctx.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  } else if (use == MemoryUse::Upload) {
    type = ctx.memory_type(req.memoryTypeBits,
                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  } else {
    try {
      type = ctx.memory_type(req.memoryTypeBits,
                             VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
      coherent_ = false;
    } catch (const Error&) {
      type = ctx.memory_type(req.memoryTypeBits,
                             VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    }
  }
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = type;
  VkDeviceMemory m;
  SNELL_VK(vkAllocateMemory(device_, &ai, nullptr, &m));
  memory_ = UniqueMemory(device_, m);
  ctx.name(m, VK_OBJECT_TYPE_DEVICE_MEMORY, name + " memory");
  SNELL_VK(vkBindBufferMemory(device_, b, m, 0));
  if (use != MemoryUse::DeviceLocal) SNELL_VK(vkMapMemory(device_, m, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

void Buffer::invalidate() const {
  if (coherent_ || !mapped_) return;
  VkMappedMemoryRange r{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  r.memory = memory_;
  r.size = VK_WHOLE_SIZE;
  SNELL_VK(vkInvalidateMappedMemoryRanges(device_, 1, &r));
}

bool is_depth_format(VkFormat f) {
  switch (f) {
    case VK_FORMAT_D16_UNORM: case VK_FORMAT_D32_SFLOAT: case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT: case VK_FORMAT_D32_SFLOAT_S8_UINT: case VK_FORMAT_X8_D24_UNORM_PACK32:
      return true;
    default: return false;
  }
}

bool has_stencil(VkFormat f) {
  return f == VK_FORMAT_D16_UNORM_S8_UINT || f == VK_FORMAT_D24_UNORM_S8_UINT ||
         f == VK_FORMAT_D32_SFLOAT_S8_UINT || f == VK_FORMAT_S8_UINT;
}

VkImageAspectFlags aspect_of(VkFormat f) {
  if (f == VK_FORMAT_S8_UINT) return VK_IMAGE_ASPECT_STENCIL_BIT;
  if (!is_depth_format(f)) return VK_IMAGE_ASPECT_COLOR_BIT;
  return VK_IMAGE_ASPECT_DEPTH_BIT | (has_stencil(f) ? VK_IMAGE_ASPECT_STENCIL_BIT : 0);
}

Image::Image(const Context& ctx, const ImageSpec& spec, const std::string& name) : spec_(spec) {
  VkDevice dev = ctx.device();
  VkImageFormatProperties fp;
  VkResult fr = vkGetPhysicalDeviceImageFormatProperties(
      ctx.physical_device(), spec.format, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL, spec.usage,
      spec.cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0, &fp);
  if (fr != VK_SUCCESS || spec.width > fp.maxExtent.width || spec.height > fp.maxExtent.height ||
      spec.layers > fp.maxArrayLayers || spec.mips > fp.maxMipLevels || !(fp.sampleCounts & spec.samples))
    fail(ErrorKind::Unsupported, "image '{}': device '{}' cannot create {}x{} x{} layers, {} mips, {} samples, "
         "format {}, usage {:#x}", name, ctx.device_name(), spec.width, spec.height, spec.layers, spec.mips,
         int(spec.samples), int(spec.format), spec.usage);
  VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ci.flags = spec.cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = spec.format;
  ci.extent = {spec.width, spec.height, 1};
  ci.mipLevels = spec.mips;
  ci.arrayLayers = spec.layers;
  ci.samples = spec.samples;
  ci.tiling = VK_IMAGE_TILING_OPTIMAL;
  ci.usage = spec.usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage img;
  SNELL_VK(vkCreateImage(dev, &ci, nullptr, &img));
  image_ = UniqueImageHandle(dev, img);
  ctx.name(img, VK_OBJECT_TYPE_IMAGE, name);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(dev, img, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = ctx.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VkDeviceMemory m;
  SNELL_VK(vkAllocateMemory(dev, &ai, nullptr, &m));
  memory_ = UniqueMemory(dev, m);
  ctx.name(m, VK_OBJECT_TYPE_DEVICE_MEMORY, name + " memory");
  SNELL_VK(vkBindImageMemory(dev, img, m, 0));
}

VkImageAspectFlags Image::aspect() const { return aspect_of(spec_.format); }

UniqueImageView make_view(const Context& ctx, VkImage image, const ImageSpec& spec, uint32_t base_mip,
                          uint32_t mip_count, uint32_t base_layer, uint32_t layer_count, bool cube,
                          const std::string& name, bool sampled) {
  VkImageViewCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  ci.image = image;
  ci.viewType = cube ? (layer_count > 6 ? VK_IMAGE_VIEW_TYPE_CUBE_ARRAY : VK_IMAGE_VIEW_TYPE_CUBE)
                     : (layer_count > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D);
  ci.format = spec.format;
  VkImageAspectFlags aspect = aspect_of(spec.format);
  // Sampling a depth/stencil image reads depth only.
  if (aspect == (VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT) &&
      (sampled || !(spec.usage & VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT)))
    aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
  ci.subresourceRange = {aspect, base_mip, mip_count, base_layer, layer_count};
  VkImageView v;
  SNELL_VK(vkCreateImageView(ctx.device(), &ci, nullptr, &v));
  ctx.name(v, VK_OBJECT_TYPE_IMAGE_VIEW, name);
  return UniqueImageView(ctx.device(), v);
}

} // namespace snell::vk
