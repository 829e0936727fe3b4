// Synchronization2 barriers, simulated per subresource (mip x layer) along the
// execution order, then merged into ranges. Buffers are one subresource.
#include "engine/graph/compiler_internal.hpp"
#include "engine/graph/vk_names.hpp"

#include <algorithm>
#include <map>
#include <optional>

namespace snell::graph::detail {
namespace {

struct SubState {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 write_stage = 0;  // last write (or layout transition) to wait for
  VkAccessFlags2 write_access = 0;        // its write bits to make available
  VkPipelineStageFlags2 read_stages = 0;  // readers since the last write (WAR)
  VkPipelineStageFlags2 synced_stage = 0; // stages/accesses the last write is visible to
  VkAccessFlags2 synced_access = 0;
  bool touched = false;
};

struct Use {
  VkPipelineStageFlags2 stage = 0;
  VkAccessFlags2 access = 0;
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  bool writes = false;
  bool used = false;
};

struct Bar {
  VkPipelineStageFlags2 src_stage, dst_stage;
  VkAccessFlags2 src_access, dst_access;
  VkImageLayout old_layout, new_layout;
  bool operator==(const Bar&) const = default;
};

using Bars = std::vector<std::optional<Bar>>;  // per subresource

// Source scope: readers since the last write if any (they already wait for it), else the write.
void source(const SubState& st, Bar& b) {
  if (st.read_stages) {
    b.src_stage = st.read_stages;
    b.src_access = 0;
  } else {
    b.src_stage = st.write_stage;
    b.src_access = st.write_access;
  }
}

std::optional<Bar> sync(SubState& st, const Use& u, bool is_image) {
  std::optional<Bar> out;
  const bool transition = is_image && st.layout != u.layout;
  st.touched = true;
  if (transition || u.writes) {
    Bar b{0, u.stage, 0, u.access, st.layout, u.layout};
    source(st, b);
    if (transition || b.src_stage || b.src_access) out = b;
    if (u.writes) {
      st.write_stage = u.stage;
      st.write_access = write_access_bits(u.access);
      st.read_stages = 0;
      st.synced_stage = 0;
      st.synced_access = 0;
    } else {  // a read with a layout transition: later users chain on this reader
      st.write_stage = u.stage;
      st.write_access = 0;
      st.read_stages = u.stage;
      st.synced_stage = u.stage;
      st.synced_access = u.access;
    }
    st.layout = u.layout;
    return out;
  }
  // Read in the current layout: a barrier only if the last write is not yet visible here.
  const bool pending = st.write_stage || st.write_access;
  if (pending && ((u.stage & ~st.synced_stage) || (u.access & ~st.synced_access))) {
    out = Bar{st.write_stage, u.stage, st.write_access, u.access, st.layout, st.layout};
    st.synced_stage |= u.stage;
    st.synced_access |= u.access;
  }
  st.read_stages |= u.stage;
  return out;
}

// Merge identical barriers of adjacent layers, then of adjacent mips with equal layer runs.
void merge(uint32_t image, uint32_t mips, uint32_t layers, const Bars& bars, std::vector<ImageBarrier>& out) {
  std::vector<ImageBarrier> rects;
  std::vector<size_t> open;  // rects ending at the previous mip
  for (uint32_t m = 0; m < mips; ++m) {
    std::vector<size_t> now;
    for (uint32_t l = 0; l < layers;) {
      const auto& b = bars[m * layers + l];
      if (!b) {
        ++l;
        continue;
      }
      uint32_t e = l + 1;
      while (e < layers && bars[m * layers + e] == b) ++e;
      bool extended = false;
      for (size_t oi : open) {
        ImageBarrier& r = rects[oi];
        const Bar rb{r.src_stage, r.dst_stage, r.src_access, r.dst_access, r.old_layout, r.new_layout};
        if (r.range.base_layer == l && r.range.layer_count == e - l && rb == *b) {
          ++r.range.mip_count;
          now.push_back(oi);
          extended = true;
          break;
        }
      }
      if (!extended) {
        rects.push_back(ImageBarrier{image, Subresource{m, 1, l, e - l}, b->src_stage, b->dst_stage, b->src_access,
                                     b->dst_access, b->old_layout, b->new_layout});
        now.push_back(rects.size() - 1);
      }
      l = e;
    }
    open = std::move(now);
  }
  std::stable_sort(rects.begin(), rects.end(), [](const ImageBarrier& a, const ImageBarrier& b) {
    return std::pair(a.range.base_mip, a.range.base_layer) < std::pair(b.range.base_mip, b.range.base_layer);
  });
  out.insert(out.end(), rects.begin(), rects.end());
}

void emit(const ResourceRecord& r, const Bars& bars, std::vector<ImageBarrier>& images,
          std::vector<BufferBarrier>& buffers) {
  if (r.is_image) {
    merge(r.handle_index, r.image.mips, r.image.layers, bars, images);
  } else if (bars[0]) {
    const Bar& b = *bars[0];
    buffers.push_back(BufferBarrier{r.handle_index, b.src_stage, b.dst_stage, b.src_access, b.dst_access});
  }
}

} // namespace

void compute_barriers(const GraphData& g, const Analysis& an, const std::vector<uint32_t>& alias_prev,
                      CompiledGraph& out) {
  std::vector<std::vector<SubState>> state(g.resources.size());
  std::vector<bool> started(g.resources.size(), false);
  for (uint32_t ri = 0; ri < g.resources.size(); ++ri) {
    const ResourceRecord& r = g.resources[ri];
    SubState s;
    if (r.external_v0()) {
      s.layout = r.is_image ? r.initial.layout : VK_IMAGE_LAYOUT_UNDEFINED;
      // An initial state without write bits was a read: later reads need no barrier, writes wait for it.
      s.write_access = write_access_bits(r.initial.access);
      if (s.write_access) s.write_stage = r.initial.stage;
      else s.read_stages = r.initial.stage;
    }
    state[ri].assign(sub_count(r), s);
  }

  for (CompiledPass& cp : out.passes) {
    std::map<uint32_t, std::vector<Use>> uses;  // by resource, ordered
    for (uint32_t ai : g.passes[cp.pass].accesses) {
      const AccessRecord& a = g.accesses[ai];
      const ResourceRecord& r = g.resources[a.resource];
      auto& u = uses[a.resource];
      u.resize(sub_count(r));
      const AccessInfo& info = access_info(a.access);
      const Range& rg = an.ranges[ai];
      for (uint32_t m = rg.m0; m < rg.m0 + rg.mc; ++m)
        for (uint32_t l = rg.l0; l < rg.l0 + rg.lc; ++l) {
          Use& x = u[m * layer_count(r) + l];
          x.used = true;
          x.stage |= info.stage & queue_stages(cp.queue);
          x.access |= info.access;
          x.layout = r.is_image ? info.layout : VK_IMAGE_LAYOUT_UNDEFINED;
          x.writes = x.writes || a.write;
        }
    }
    for (auto& [ri, u] : uses) {
      auto& st = state[ri];
      if (!started[ri] && alias_prev[ri] != kNone) {
        // The slot's previous occupant: its last accesses must finish before we reuse the memory.
        VkPipelineStageFlags2 stages = 0;
        VkAccessFlags2 writes = 0;
        for (const SubState& p : state[alias_prev[ri]]) {
          stages |= p.write_stage | p.read_stages;
          writes |= p.write_access;
        }
        for (SubState& s : st) {
          s.write_stage = stages;
          s.write_access = writes;
        }
      }
      started[ri] = true;
      const ResourceRecord& r = g.resources[ri];
      Bars bars(u.size());
      for (size_t s = 0; s < u.size(); ++s)
        if (u[s].used) bars[s] = sync(st[s], u[s], r.is_image);
      emit(r, bars, cp.image_barriers, cp.buffer_barriers);
    }
  }

  // Imports (and history with a final layout) go to their final state after the frame.
  for (uint32_t ri = 0; ri < g.resources.size(); ++ri) {
    const ResourceRecord& r = g.resources[ri];
    if (!r.external_v0()) continue;
    const ExternalState& f = r.final_state;
    auto& st = state[ri];
    if (r.history && f.layout == VK_IMAGE_LAYOUT_UNDEFINED) {
      // Report where the frame left it, so the caller can pass it as next frame's initial state.
      ExternalState end{0, 0, st[0].layout};
      for (const SubState& s : st) {
        end.stage |= s.read_stages ? s.read_stages : s.write_stage;
        end.access |= s.read_stages ? 0 : s.write_access;
        if (s.layout != end.layout) end.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // mixed
      }
      out.images[r.handle_index].final_state = end;
      continue;
    }
    Bars bars(st.size());
    for (size_t s = 0; s < st.size(); ++s) {
      const VkImageLayout target = (r.is_image && f.layout != VK_IMAGE_LAYOUT_UNDEFINED) ? f.layout : st[s].layout;
      const bool transition = r.is_image && target != st[s].layout;
      if (!transition && !(st[s].touched && (f.stage || f.access))) continue;
      // Read-only this frame, read next: same layout, nothing to make visible, no hazard.
      if (!transition && st[s].write_access == 0 && write_access_bits(f.access) == 0) continue;
      Bar b{0, f.stage, 0, f.access, st[s].layout, target};
      source(st[s], b);
      bars[s] = b;
    }
    emit(r, bars, out.final_image_barriers, out.final_buffer_barriers);
  }
}

} // namespace snell::graph::detail
