#include "engine/vk/pipeline.hpp"
#include "engine/vk/check.hpp"
#include "engine/vk/memory.hpp"

namespace snell::vk {
namespace {

UniqueShaderModule make_module(const Context& ctx, std::span<const uint32_t> spirv, const std::string& name) {
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = spirv.size_bytes();
  ci.pCode = spirv.data();
  VkShaderModule m;
  SNELL_VK(vkCreateShaderModule(ctx.device(), &ci, nullptr, &m));
  ctx.name(m, VK_OBJECT_TYPE_SHADER_MODULE, name);
  return UniqueShaderModule(ctx.device(), m);
}

void make_layout(const Context& ctx, const std::string& name, const std::vector<Binding>& bindings,
                 uint32_t push_bytes, VkShaderStageFlags push_stages, Pipeline& p) {
  std::vector<VkDescriptorSetLayoutBinding> b;
  for (auto& x : bindings) b.push_back({x.binding, x.type, x.count, x.stages, nullptr});
  VkDescriptorSetLayoutCreateInfo dci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dci.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  dci.bindingCount = uint32_t(b.size());
  dci.pBindings = b.data();
  VkDescriptorSetLayout dsl;
  SNELL_VK(vkCreateDescriptorSetLayout(ctx.device(), &dci, nullptr, &dsl));
  p.set_layout = UniqueDescriptorSetLayout(ctx.device(), dsl);
  ctx.name(dsl, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, name + " set layout");

  VkPushConstantRange range{push_stages, 0, push_bytes};
  VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  lci.setLayoutCount = 1;
  lci.pSetLayouts = &dsl;
  lci.pushConstantRangeCount = push_bytes ? 1 : 0;
  lci.pPushConstantRanges = &range;
  VkPipelineLayout pl;
  SNELL_VK(vkCreatePipelineLayout(ctx.device(), &lci, nullptr, &pl));
  p.layout = UniquePipelineLayout(ctx.device(), pl);
  p.push_stages = push_stages;
  ctx.name(pl, VK_OBJECT_TYPE_PIPELINE_LAYOUT, name + " layout");
}

// Map entries for constant_id 0..n-1 over a tightly packed uint32_t array.
struct Specialization {
  explicit Specialization(const std::vector<uint32_t>& values) : values_(values) {
    for (uint32_t i = 0; i < values_.size(); ++i) entries_.push_back({i, i * 4u, 4});
    info_.mapEntryCount = uint32_t(entries_.size());
    info_.pMapEntries = entries_.data();
    info_.dataSize = values_.size() * 4;
    info_.pData = values_.data();
  }
  const VkSpecializationInfo* get() const { return values_.empty() ? nullptr : &info_; }

private:
  std::vector<uint32_t> values_;
  std::vector<VkSpecializationMapEntry> entries_;
  VkSpecializationInfo info_{};
};

} // namespace

Pipeline make_compute_pipeline(const Context& ctx, const std::string& name, std::span<const uint32_t> spirv,
                               const std::vector<Binding>& bindings, uint32_t push_bytes,
                               const std::vector<uint32_t>& specialization) {
  const Specialization spec(specialization);
  Pipeline p;
  p.bind_point = VK_PIPELINE_BIND_POINT_COMPUTE;
  make_layout(ctx, name, bindings, push_bytes, VK_SHADER_STAGE_COMPUTE_BIT, p);
  auto module = make_module(ctx, spirv, name + " cs");
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT,
              module, "main", spec.get()};
  ci.layout = p.layout;
  VkPipeline pipe;
  SNELL_VK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &pipe));
  p.pipeline = UniquePipeline(ctx.device(), pipe);
  ctx.name(pipe, VK_OBJECT_TYPE_PIPELINE, name);
  return p;
}

Pipeline make_graphics_pipeline(const Context& ctx, const std::string& name, const GraphicsPipelineDesc& d) {
  Pipeline p;
  p.bind_point = VK_PIPELINE_BIND_POINT_GRAPHICS;
  make_layout(ctx, name, d.bindings, d.push_constant_bytes,
              VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, p);
  auto vs = make_module(ctx, d.vertex_spirv, name + " vs");
  auto fs = make_module(ctx, d.fragment_spirv, name + " fs");
  const Specialization spec(d.specialization);
  VkPipelineShaderStageCreateInfo stages[2] = {
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vs, "main", spec.get()},
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, fs, "main", spec.get()}};

  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = uint32_t(d.vertex_bindings.size());
  vi.pVertexBindingDescriptions = d.vertex_bindings.data();
  vi.vertexAttributeDescriptionCount = uint32_t(d.vertex_attributes.size());
  vi.pVertexAttributeDescriptions = d.vertex_attributes.data();
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = d.topology;
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = d.cull;
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = d.samples;
  ms.alphaToCoverageEnable = d.alpha_to_coverage;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = d.depth_test;
  ds.depthWriteEnable = d.depth_write;
  ds.depthCompareOp = d.depth_compare;
  if (d.stencil != GraphicsPipelineDesc::Stencil::None) {
    const bool mark = d.stencil == GraphicsPipelineDesc::Stencil::Mark;
    VkStencilOpState st{};
    st.failOp = VK_STENCIL_OP_KEEP;
    st.passOp = mark ? VK_STENCIL_OP_REPLACE : VK_STENCIL_OP_KEEP;
    st.depthFailOp = VK_STENCIL_OP_KEEP;
    st.compareOp = mark ? VK_COMPARE_OP_ALWAYS : VK_COMPARE_OP_EQUAL;
    st.compareMask = 0xFF;
    st.writeMask = mark ? 0xFF : 0;
    st.reference = 1;
    ds.stencilTestEnable = VK_TRUE;
    ds.front = ds.back = st;
  }
  std::vector<VkPipelineColorBlendAttachmentState> blends(d.color_formats.size());
  for (auto& b : blends) {
    b.colorWriteMask = d.color_write ? 0xF : 0;
    if (d.blend) {
      b.blendEnable = VK_TRUE;
      b.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
      b.dstColorBlendFactor = d.additive ? VK_BLEND_FACTOR_ONE : VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      b.colorBlendOp = VK_BLEND_OP_ADD;
      b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
      b.dstAlphaBlendFactor = d.additive ? VK_BLEND_FACTOR_ONE : VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      b.alphaBlendOp = VK_BLEND_OP_ADD;
    }
  }
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = uint32_t(blends.size());
  cb.pAttachments = blends.data();
  // Front face and cull mode: core in Vulkan 1.3 (extended dynamic state).
  std::vector<VkDynamicState> dyn = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  if (d.dynamic_front_face) dyn.push_back(VK_DYNAMIC_STATE_FRONT_FACE);
  if (d.dynamic_cull_mode) dyn.push_back(VK_DYNAMIC_STATE_CULL_MODE);
  VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dy.dynamicStateCount = uint32_t(dyn.size());
  dy.pDynamicStates = dyn.data();
  VkPipelineRenderingCreateInfo ri{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  ri.viewMask = d.view_mask;
  ri.colorAttachmentCount = uint32_t(d.color_formats.size());
  ri.pColorAttachmentFormats = d.color_formats.data();
  ri.depthAttachmentFormat = d.depth_format;
  if (has_stencil(d.depth_format)) ri.stencilAttachmentFormat = d.depth_format;

  VkGraphicsPipelineCreateInfo ci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &ri};
  ci.stageCount = 2;
  ci.pStages = stages;
  ci.pVertexInputState = &vi;
  ci.pInputAssemblyState = &ia;
  ci.pViewportState = &vp;
  ci.pRasterizationState = &rs;
  ci.pMultisampleState = &ms;
  ci.pDepthStencilState = &ds;
  ci.pColorBlendState = &cb;
  ci.pDynamicState = &dy;
  ci.layout = p.layout;
  VkPipeline pipe;
  SNELL_VK(vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &pipe));
  p.pipeline = UniquePipeline(ctx.device(), pipe);
  ctx.name(pipe, VK_OBJECT_TYPE_PIPELINE, name);
  return p;
}

PushDescriptors& PushDescriptors::sampled(uint32_t binding, VkImageView view, VkSampler sampler,
                                          VkImageLayout layout, uint32_t element) {
  entries_.push_back({binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, images_.size(), element});
  images_.push_back({sampler, view, layout});
  return *this;
}
PushDescriptors& PushDescriptors::storage_image(uint32_t binding, VkImageView view) {
  entries_.push_back({binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, images_.size()});
  images_.push_back({VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL});
  return *this;
}
PushDescriptors& PushDescriptors::storage_buffer(uint32_t binding, VkBuffer b, VkDeviceSize size,
                                                VkDeviceSize offset) {
  entries_.push_back({binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffers_.size()});
  buffers_.push_back({b, offset, size});
  return *this;
}
PushDescriptors& PushDescriptors::uniform_buffer(uint32_t binding, VkBuffer b, VkDeviceSize size) {
  entries_.push_back({binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffers_.size()});
  buffers_.push_back({b, 0, size});
  return *this;
}

void PushDescriptors::push(const Context& ctx, VkCommandBuffer cmd, const Pipeline& p) {
  std::vector<VkWriteDescriptorSet> writes;
  for (size_t k = 0; k < entries_.size(); ++k) {
    const auto& e = entries_[k];
    // Consecutive elements of one image array go in one write: lavapipe
    // (Mesa 22.3) drops dstArrayElement in pushed writes, so one write per
    // element put every element into element 0 and left the rest empty.
    if (!writes.empty() && k > 0) {
      VkWriteDescriptorSet& last = writes.back();
      const auto& prev = entries_[k - 1];
      if (last.pImageInfo && e.type == last.descriptorType && e.binding == last.dstBinding &&
          e.element == last.dstArrayElement + last.descriptorCount && prev.binding == e.binding &&
          e.index == prev.index + 1) {
        ++last.descriptorCount;
        continue;
      }
    }
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = e.binding;
    w.dstArrayElement = e.element;
    w.descriptorCount = 1;
    w.descriptorType = e.type;
    if (e.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER || e.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)
      w.pBufferInfo = &buffers_[e.index];
    else
      w.pImageInfo = &images_[e.index];
    writes.push_back(w);
  }
  ctx.cmd_push_descriptor_set(cmd, p.bind_point, p.layout, 0, uint32_t(writes.size()), writes.data());
}

UniqueSampler make_sampler(const Context& ctx, const std::string& name, VkFilter filter,
                           VkSamplerAddressMode address, float max_lod, std::optional<VkSamplerAddressMode> address_u) {
  VkSamplerCreateInfo ci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  ci.magFilter = filter;
  ci.minFilter = filter;
  ci.mipmapMode = filter == VK_FILTER_LINEAR ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
  ci.addressModeU = ci.addressModeV = ci.addressModeW = address;
  if (address_u) ci.addressModeU = *address_u;
  ci.maxLod = max_lod;
  VkSampler s;
  SNELL_VK(vkCreateSampler(ctx.device(), &ci, nullptr, &s));
  ctx.name(s, VK_OBJECT_TYPE_SAMPLER, name);
  return UniqueSampler(ctx.device(), s);
}

} // namespace snell::vk
