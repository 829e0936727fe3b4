#pragma once
// Pipelines with one push-descriptor set and a push-constant block: the only
// shape snell's passes use, so each pass states its bindings and nothing else.
#include "engine/vk/context.hpp"
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace snell::vk {

struct Binding {
  uint32_t binding;
  VkDescriptorType type;
  VkShaderStageFlags stages;
  uint32_t count = 1;  // array size
};

struct Pipeline {
  UniqueDescriptorSetLayout set_layout;
  UniquePipelineLayout layout;
  UniquePipeline pipeline;
  VkPipelineBindPoint bind_point = VK_PIPELINE_BIND_POINT_COMPUTE;
  VkShaderStageFlags push_stages = 0;
};

// Specialization constants: constant_id i takes specialization[i] (32-bit each),
// so a shader carries no branch for what the scene lacks.
Pipeline make_compute_pipeline(const Context& ctx, const std::string& name, std::span<const uint32_t> spirv,
                               const std::vector<Binding>& bindings, uint32_t push_constant_bytes,
                               const std::vector<uint32_t>& specialization = {});

struct GraphicsPipelineDesc {
  std::span<const uint32_t> vertex_spirv;
  std::span<const uint32_t> fragment_spirv;
  std::vector<Binding> bindings;
  uint32_t push_constant_bytes = 0;
  std::vector<VkFormat> color_formats;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkCullModeFlags cull = VK_CULL_MODE_NONE;
  // The front face is set per view (vkCmdSetFrontFace): a mirrored view
  // reverses every triangle's winding (passes/render_targets.hpp set_front_face).
  bool dynamic_front_face = false;
  // The cull mode is set per draw (vkCmdSetCullMode): closed and single-sided
  // meshes cull back faces, double-sided ones nothing, in one pipeline.
  bool dynamic_cull_mode = false;
  bool depth_test = false;
  bool depth_write = false;
  // Stencil (a depth format with stencil): Mark writes reference 1 wherever
  // a fragment passes the depth test; Equal draws only where the stencil is 1.
  enum class Stencil { None, Mark, Equal } stencil = Stencil::None;
  bool color_write = true;          // false: the colour attachments are left as they are
  VkCompareOp depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL; // reversed-Z
  bool blend = false;               // premultiplied-alpha "over"
  bool additive = false;            // with blend: src + dst instead
  // Vertex input (empty: the shader pulls its vertices from buffers or makes them).
  std::vector<VkVertexInputBindingDescription> vertex_bindings;
  std::vector<VkVertexInputAttributeDescription> vertex_attributes;
  bool alpha_to_coverage = false;
  uint32_t view_mask = 0;           // multiview: the render pass's view mask (graph::RenderPassDecl::view_mask)
  std::vector<uint32_t> specialization;  // constant_id i = specialization[i], both stages
};

Pipeline make_graphics_pipeline(const Context& ctx, const std::string& name, const GraphicsPipelineDesc& d);

// Collects descriptor writes for one vkCmdPushDescriptorSetKHR call.
class PushDescriptors {
public:
  PushDescriptors& sampled(uint32_t binding, VkImageView view, VkSampler sampler,
                           VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, uint32_t element = 0);
  PushDescriptors& storage_image(uint32_t binding, VkImageView view);
  PushDescriptors& storage_buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize size = VK_WHOLE_SIZE,
                                  VkDeviceSize offset = 0);
  PushDescriptors& uniform_buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize size = VK_WHOLE_SIZE);
  void push(const Context& ctx, VkCommandBuffer cmd, const Pipeline& p);

private:
  std::vector<VkDescriptorImageInfo> images_;
  std::vector<VkDescriptorBufferInfo> buffers_;
  struct Entry { uint32_t binding; VkDescriptorType type; size_t index; uint32_t element = 0; };
  std::vector<Entry> entries_;
};

template <typename T>
void push_constants(VkCommandBuffer cmd, const Pipeline& p, const T& value) {
  vkCmdPushConstants(cmd, p.layout, p.push_stages, 0, sizeof(T), &value);
}

// address applies to v and w, and to u unless address_u is given.
UniqueSampler make_sampler(const Context& ctx, const std::string& name, VkFilter filter,
                           VkSamplerAddressMode address, float max_lod = VK_LOD_CLAMP_NONE,
                           std::optional<VkSamplerAddressMode> address_u = std::nullopt);

} // namespace snell::vk
