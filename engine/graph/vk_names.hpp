#pragma once
// Short names for the Vulkan flag bits and enums the graph uses, for DOT/JSON
// dumps and error messages: "COMPUTE_SHADER|TRANSFER", "SHADER_READ_ONLY_OPTIMAL".
// Multiple bits join with '|'; zero prints "NONE"; unknown bits print as hex.
#include <vulkan/vulkan_core.h>

#include <string>

namespace snell::graph {

std::string stage_string(VkPipelineStageFlags2 stages);
std::string access_string(VkAccessFlags2 access);
std::string layout_string(VkImageLayout layout);
std::string format_string(VkFormat format);
std::string image_usage_string(VkImageUsageFlags usage);
std::string buffer_usage_string(VkBufferUsageFlags usage);
std::string load_op_string(VkAttachmentLoadOp op);    // "LOAD", "CLEAR", "DONT_CARE"
std::string store_op_string(VkAttachmentStoreOp op);  // "STORE", "DONT_CARE", "NONE"

// The write bits of an access mask (what a barrier needs to make available).
VkAccessFlags2 write_access_bits(VkAccessFlags2 access);

} // namespace snell::graph
