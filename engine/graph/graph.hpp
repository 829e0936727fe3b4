#pragma once
// Render-graph declaration API. Declare resources and passes, then compile()
// to plain data (order, culling, lifetimes, barriers, slots): compiled_graph.hpp.
#include "engine/graph/access.hpp"
#include "engine/graph/compiled_graph.hpp"
#include "engine/graph/handles.hpp"
#include "engine/graph/pass_resources.hpp"
#include "engine/graph/render_pass.hpp"
#include "engine/graph/resource_desc.hpp"

#include <memory>
#include <source_location>
#include <string>

namespace snell::graph {

namespace detail { struct GraphData; }

// Returned by Graph::add_pass. Stays usable after other passes are added (it
// points at the graph's heap data, which survives moving the Graph).
class PassBuilder {
public:
  ImageHandle read(ImageHandle, Access, Subresource = {},
                   std::source_location = std::source_location::current());
  // Returns the NEW version. The handle passed must be the latest version.
  ImageHandle write(ImageHandle, Access, Subresource = {},
                    std::source_location = std::source_location::current());
  BufferHandle read(BufferHandle, Access, std::source_location = std::source_location::current());
  BufferHandle write(BufferHandle, Access, std::source_location = std::source_location::current());
  // The pass's attachments, among the images it declared attachment accesses
  // for; load and store ops are derived at compile (render_pass.hpp). Once per pass.
  PassBuilder& render_pass(RenderPassDecl, std::source_location = std::source_location::current());
  PassBuilder& side_effect();  // never culled
  PassBuilder& execute(ExecuteFn);
  uint32_t index() const { return pass_; }

private:
  friend class Graph;
  PassBuilder(detail::GraphData* g, uint32_t pass) : g_(g), pass_(pass) {}
  uint32_t add(bool is_image, uint32_t index, uint32_t version, Access, bool write, Subresource,
               std::source_location);
  detail::GraphData* g_;
  uint32_t pass_;
};

class Graph {
public:
  Graph();
  ~Graph();
  Graph(Graph&&) noexcept;
  Graph& operator=(Graph&&) noexcept;
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;

  ImageHandle create_image(std::string name, ImageDesc);  // transient: pooled by the executor
  // Sizes relative to the output (Granite's SizeClass): the frame's output
  // extent, and a description `scale` times it (each side rounded, at least 1),
  // so a pass declares a half-resolution target without knowing the size.
  // Throws snell::Error (Internal) when the extent was never set.
  void set_output_extent(uint32_t width, uint32_t height);
  ImageDesc output_relative(VkFormat format, double scale = 1.0,
                            VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT) const;
  BufferHandle create_buffer(std::string name, BufferDesc);
  // Imported: swapchain image, capture target, persistent texture. If `output`,
  // the passes contributing to its final version are kept. `physical` binds
  // the Vulkan object at import (Filament's import), so whoever owns a
  // resource imports it whole; the executor may still bind one later.
  ImageHandle import_image(std::string name, ImageDesc, ExternalState initial, ExternalState final_state,
                           bool output, VkImage physical = VK_NULL_HANDLE);
  BufferHandle import_buffer(std::string name, BufferDesc, ExternalState initial,
                             ExternalState final_state, bool output, VkBuffer physical = VK_NULL_HANDLE);
  // History: version 0 is last frame's content; the last version written this
  // frame is kept for the next frame. `final_state` (added): if its layout is
  // not UNDEFINED, every subresource is transitioned to it after the frame;
  // otherwise it is left as the last pass left it (see CompiledImage::final_state).
  ImageHandle import_history(std::string name, ImageDesc, ExternalState initial,
                             ExternalState final_state = {}, VkImage physical = VK_NULL_HANDLE);
  // Prepended to the names of the passes and created resources declared
  // after it (not imports); returns the previous prefix. See NameScope.
  std::string set_name_prefix(std::string prefix);
  PassBuilder add_pass(std::string name, QueueType,
                       std::source_location = std::source_location::current());
  // A builder for an existing pass (same as the one add_pass returned).
  PassBuilder pass(uint32_t index);

  // Throws snell::Error (BadInput) naming pass, resource, version and file:line.
  CompiledGraph compile() const;

  // Accessors for the executor (indices: declaration order / handle index).
  uint32_t pass_count() const;
  const std::string& pass_name(uint32_t pass) const;
  QueueType pass_queue(uint32_t pass) const;
  const ExecuteFn& pass_execute(uint32_t pass) const;  // may be empty
  bool pass_side_effect(uint32_t pass) const;
  // Runs the pass's execute callback if it has one.
  void execute_pass(uint32_t pass, const PassResources&, VkCommandBuffer) const;

  uint32_t image_count() const;
  const std::string& image_name(uint32_t image) const;
  const ImageDesc& image_desc(uint32_t image) const;
  bool image_imported(uint32_t image) const;  // imported or history
  bool image_history(uint32_t image) const;
  ExternalState image_initial(uint32_t image) const;
  ExternalState image_final(uint32_t image) const;
  VkImage image_physical(uint32_t image) const;  // bound at import, or VK_NULL_HANDLE

  uint32_t buffer_count() const;
  const std::string& buffer_name(uint32_t buffer) const;
  const BufferDesc& buffer_desc(uint32_t buffer) const;
  bool buffer_imported(uint32_t buffer) const;
  ExternalState buffer_initial(uint32_t buffer) const;
  ExternalState buffer_final(uint32_t buffer) const;
  VkBuffer buffer_physical(uint32_t buffer) const;

private:
  std::unique_ptr<detail::GraphData> d_;
};

// Names what is declared while it lives with a prefix, so that a technique
// can declare the same passes for several views ("cube_ball_px/water_surface")
// and every pass and resource still has a name of its own. Nests.
class NameScope {
public:
  NameScope(Graph& g, const std::string& prefix) : g_(g), previous_(g.set_name_prefix("")) {
    g_.set_name_prefix(previous_ + prefix + "/");
  }
  ~NameScope() { g_.set_name_prefix(previous_); }
  NameScope(const NameScope&) = delete;
  NameScope& operator=(const NameScope&) = delete;

private:
  Graph& g_;
  std::string previous_;
};

} // namespace snell::graph
