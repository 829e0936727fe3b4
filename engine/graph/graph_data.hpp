#pragma once
// Internal declaration records of a Graph (shared by graph.cpp and the compiler).
#include "engine/graph/access.hpp"
#include "engine/graph/pass_resources.hpp"
#include "engine/graph/render_pass.hpp"
#include "engine/graph/resource_desc.hpp"

#include <cstdint>
#include <optional>
#include <source_location>
#include <string>
#include <vector>

namespace snell::graph::detail {

constexpr uint32_t kNone = UINT32_MAX;

struct ResourceRecord {
  std::string name;
  bool is_image = true;
  uint32_t handle_index = 0;  // index among images or among buffers
  ImageDesc image;
  BufferDesc buffer;
  bool imported = false, history = false, output = false;
  ExternalState initial, final_state;
  VkImage physical_image = VK_NULL_HANDLE;    // imports: bound at import (may stay null: bound later)
  VkBuffer physical_buffer = VK_NULL_HANDLE;
  std::vector<uint32_t> version_writers;  // version_writers[v-1] = access record producing v
  uint32_t latest() const { return static_cast<uint32_t>(version_writers.size()); }
  bool external_v0() const { return imported || history; }
  const char* kind() const { return is_image ? "image" : "buffer"; }
};

struct AccessRecord {
  uint32_t pass = kNone;
  uint32_t resource = kNone;  // index into GraphData::resources; kNone for a bad handle
  bool is_image = true;
  uint32_t handle_index = kNone;
  uint32_t version = 0;      // the version read, or the version written over
  uint32_t new_version = 0;  // writes: version produced
  Access access{};
  bool write = false;
  Subresource range;
  std::source_location loc;
  std::string error;  // a declaration-time problem, thrown by compile()
};

struct PassRecord {
  std::string name;
  QueueType queue = QueueType::Graphics;
  std::source_location loc;
  bool side_effect = false;
  ExecuteFn fn;
  std::vector<uint32_t> accesses;  // indices into GraphData::accesses
  std::optional<RenderPassDecl> render_pass;
  std::source_location render_pass_loc;
  std::string render_pass_error;  // declared twice: thrown by compile()
};

struct GraphData {
  std::vector<ResourceRecord> resources;
  std::vector<uint32_t> images;   // handle index -> resource
  std::vector<uint32_t> buffers;  // handle index -> resource
  std::vector<PassRecord> passes;
  std::vector<AccessRecord> accesses;
  uint32_t output_width = 0, output_height = 0;  // set_output_extent(); 0 = not set
  std::string name_prefix;  // NameScope: prepended to the names of passes and created resources
};

// "file.cpp:42" for messages.
std::string where(const std::source_location& loc);

} // namespace snell::graph::detail
