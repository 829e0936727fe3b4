#pragma once
// Internal stages of Graph::compile(): validate -> dependencies -> cull/order
// -> lifetimes -> pooling -> barriers. Each in its own .cpp.
#include "engine/graph/compiled_graph.hpp"
#include "engine/graph/graph_data.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace snell::graph::detail {

constexpr uint32_t kExternal = UINT32_MAX - 1;  // "written before the frame" (imports, history v0)

struct Range {
  uint32_t m0 = 0, mc = 1, l0 = 0, lc = 1;
  bool overlaps(const Range& o) const {
    return m0 < o.m0 + o.mc && o.m0 < m0 + mc && l0 < o.l0 + o.lc && o.l0 < l0 + lc;
  }
  bool contains(uint32_t mip, uint32_t layer) const {
    return mip >= m0 && mip < m0 + mc && layer >= l0 && layer < l0 + lc;
  }
};

inline uint32_t layer_count(const ResourceRecord& r) { return r.is_image ? r.image.layers : 1; }
inline uint32_t sub_count(const ResourceRecord& r) { return r.is_image ? r.image.mips * r.image.layers : 1; }

enum class EdgeKind : uint8_t { Raw, War, Waw };
const char* to_string(EdgeKind k);

// from must execute before to. Raw edges are data dependencies (used for culling).
struct Edge {
  uint32_t from, to;
  uint32_t resource;
  uint32_t version;  // the version read (Raw/War) or written over (Waw)
  EdgeKind kind;
  auto operator<=>(const Edge&) const = default;
};

struct Analysis {
  std::vector<Range> ranges;  // resolved, per access record
  std::vector<Edge> edges;    // sorted, unique
  std::vector<std::vector<uint32_t>> final_writers;  // per resource, per subresource
};

// Message prefix naming a pass and its declaration site.
std::string pass_label(const GraphData& g, uint32_t pass);
// "image 'name' version v" for an access record.
std::string access_label(const GraphData& g, const AccessRecord& a);

// Throws on bad handles, descs, ranges, accesses of the wrong kind and in-pass conflicts.
std::vector<Range> validate(const GraphData& g);
// Fills edges and final_writers; throws on reads of versions nothing wrote.
void build_dependencies(const GraphData& g, Analysis& an);
// Declaration-order topological order of the passes with keep[p]; throws on a cycle.
std::vector<uint32_t> schedule(const GraphData& g, const Analysis& an, const std::vector<bool>& keep);
// Slots for transients; returns per resource the previous occupant of its slot (kNone if first).
std::vector<uint32_t> assign_slots(const GraphData& g, CompiledGraph& out);
// Each scheduled pass's declared render pass, its load and store ops derived
// from the accesses and the lifetimes in out; throws naming pass, image and
// declaration site on an attachment the pass does not access as one.
void compile_render_passes(const GraphData& g, CompiledGraph& out);
// Per-pass and final barriers into out.passes / out.final_*.
void compute_barriers(const GraphData& g, const Analysis& an, const std::vector<uint32_t>& alias_prev,
                      CompiledGraph& out);

} // namespace snell::graph::detail
