#pragma once
// The output of Graph::compile(): plain data the executor walks in order.
// Indices: CompiledPass::pass is the declaration index (Graph::pass_*); image /
// buffer indices are handle indices (ImageHandle::index, BufferHandle::index).
#include "engine/graph/access.hpp"
#include "engine/graph/render_pass.hpp"
#include "engine/graph/resource_desc.hpp"

#include <nlohmann/json_fwd.hpp>
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snell::graph {

struct ImageBarrier {
  uint32_t image;
  Subresource range;  // concrete counts, never kAll
  VkPipelineStageFlags2 src_stage, dst_stage;
  VkAccessFlags2 src_access, dst_access;
  VkImageLayout old_layout, new_layout;
  auto operator<=>(const ImageBarrier&) const = default;
};

struct BufferBarrier {
  uint32_t buffer;
  VkPipelineStageFlags2 src_stage, dst_stage;
  VkAccessFlags2 src_access, dst_access;
  auto operator<=>(const BufferBarrier&) const = default;
};

// One declared access of a pass (for dumps and for executors that want them).
struct PassAccess {
  bool is_image;
  uint32_t resource;     // image or buffer index
  uint32_t version;      // version read, or version written over
  uint32_t new_version;  // writes: the version produced; reads: == version
  Access access;
  bool write;
  Subresource range;     // concrete for images; {0,1,0,1} for buffers
};

struct CompiledPass {
  uint32_t pass;  // declaration index
  std::string name;
  QueueType queue;
  std::vector<ImageBarrier> image_barriers;  // recorded before the pass
  std::vector<BufferBarrier> buffer_barriers;
  std::vector<PassAccess> accesses;
  std::optional<CompiledRenderPass> render_pass;  // graphics passes that declared one (render_pass.hpp)
};

// Positions in CompiledGraph::passes; first == UINT32_MAX when unused.
struct Lifetime {
  uint32_t first = UINT32_MAX, last = 0;
  bool used() const { return first != UINT32_MAX; }
};

constexpr uint32_t kNoSlot = UINT32_MAX;

struct CompiledImage {
  std::string name;
  ImageDesc desc;
  VkImageUsageFlags usage;  // union over the kept accesses of this image
  bool imported, history, output;
  ExternalState initial, final_state;  // imported / history only
  Lifetime lifetime;
  uint32_t slot;  // index into CompiledGraph::image_slots; kNoSlot for imports/history/unused
};

struct CompiledBuffer {
  std::string name;
  BufferDesc desc;
  VkBufferUsageFlags usage;
  bool imported, output;
  ExternalState initial, final_state;
  Lifetime lifetime;
  uint32_t slot;  // index into CompiledGraph::buffer_slots
};

// A physical image shared by transients with equal desc and disjoint lifetimes.
// Key it across frames by (desc, usage, ordinal): ordinal counts slots of that desc.
struct ImageSlot {
  ImageDesc desc;
  VkImageUsageFlags usage;  // union of the occupants' usage
  uint32_t ordinal;
  std::vector<uint32_t> images;  // occupants in execution order
};

struct BufferSlot {
  BufferDesc desc;
  VkBufferUsageFlags usage;
  uint32_t ordinal;
  std::vector<uint32_t> buffers;
};

struct CompiledGraph {
  std::vector<CompiledPass> passes;          // execution order
  std::vector<std::string> culled;           // names, declaration order
  std::vector<CompiledPass> culled_passes;   // no barriers; for dumps
  std::vector<CompiledImage> images;         // by handle index
  std::vector<CompiledBuffer> buffers;
  std::vector<ImageSlot> image_slots;
  std::vector<BufferSlot> buffer_slots;
  std::vector<ImageBarrier> final_image_barriers;  // after the last pass, to final states
  std::vector<BufferBarrier> final_buffer_barriers;
};


// Deterministic text: scheduled passes, culled passes (dashed grey, "(culled)"),
// resources, access edges, barriers.
std::string to_dot(const CompiledGraph&);
// Same content, machine-readable; flag bits as strings ("COMPUTE_SHADER|...").
nlohmann::json to_json(const CompiledGraph&);

} // namespace snell::graph
