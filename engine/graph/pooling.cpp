// Physical-slot pooling: transients with equal desc and disjoint lifetimes share
// a slot (first fit over slots in creation order, occupants by first use).
#include "engine/graph/compiler_internal.hpp"

#include <algorithm>
#include <numeric>

namespace snell::graph::detail {
namespace {

template <class Res, class Slot, class Members>
void pool(const std::vector<uint32_t>& handle_to_resource, std::vector<Res>& res, std::vector<Slot>& slots,
          Members members, std::vector<uint32_t>& alias_prev) {
  std::vector<uint32_t> ids;
  for (uint32_t i = 0; i < res.size(); ++i) {
    const bool external = res[i].imported || [&] {
      if constexpr (requires { res[i].history; }) return res[i].history;
      return false;
    }();
    if (!external && res[i].lifetime.used()) ids.push_back(i);
  }
  std::stable_sort(ids.begin(), ids.end(),
                   [&](uint32_t a, uint32_t b) { return res[a].lifetime.first < res[b].lifetime.first; });
  std::vector<uint32_t> slot_end;  // last position used per slot
  for (uint32_t i : ids) {
    Res& r = res[i];
    uint32_t chosen = kNoSlot;
    for (uint32_t s = 0; s < slots.size(); ++s)
      if (slots[s].desc == r.desc && slot_end[s] < r.lifetime.first) {
        chosen = s;
        break;
      }
    if (chosen == kNoSlot) {
      Slot slot{};
      slot.desc = r.desc;
      slot.usage = 0;
      slot.ordinal = static_cast<uint32_t>(
          std::count_if(slots.begin(), slots.end(), [&](const Slot& o) { return o.desc == r.desc; }));
      slots.push_back(slot);
      slot_end.push_back(0);
      chosen = static_cast<uint32_t>(slots.size() - 1);
    } else {
      alias_prev[handle_to_resource[i]] = handle_to_resource[(slots[chosen].*members).back()];
    }
    Slot& slot = slots[chosen];
    slot.usage |= r.usage;
    (slot.*members).push_back(i);
    slot_end[chosen] = r.lifetime.last;
    r.slot = chosen;
  }
}

} // namespace

std::vector<uint32_t> assign_slots(const GraphData& g, CompiledGraph& out) {
  std::vector<uint32_t> alias_prev(g.resources.size(), kNone);
  pool(g.images, out.images, out.image_slots, &ImageSlot::images, alias_prev);
  pool(g.buffers, out.buffers, out.buffer_slots, &BufferSlot::buffers, alias_prev);
  return alias_prev;
}

} // namespace snell::graph::detail
