#pragma once
// vk_check: turns a failed VkResult into a snell::Error naming the call and its site.
#include "engine/core/error.hpp"
#include <source_location>
#include <vulkan/vulkan.h>

namespace snell::vk {

const char* result_name(VkResult r);

inline void check(VkResult r, const char* what,
                  std::source_location loc = std::source_location::current()) {
  if (r >= 0) return;
  fail(ErrorKind::Internal, "{} failed: {} ({}:{})", what, result_name(r), loc.file_name(), loc.line());
}

} // namespace snell::vk

#define SNELL_VK(call) ::snell::vk::check((call), #call)
