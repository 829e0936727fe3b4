// Graph::compile(): validation, dependencies, culling, ordering, lifetimes,
// usage; then render passes (render_pass.cpp), pooling (pooling.cpp) and
// barriers (barriers.cpp).
#include "engine/core/error.hpp"
#include "engine/graph/compiler_internal.hpp"
#include "engine/graph/graph.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <queue>

namespace snell::graph {
namespace detail {
namespace {

[[noreturn]] void report_cycle(const GraphData& g, const Analysis& an, const std::vector<bool>& remaining) {
  // Every remaining pass has a remaining predecessor: walk predecessors until one repeats.
  auto pred_edge = [&](uint32_t to) -> const Edge* {
    for (const Edge& e : an.edges)
      if (e.to == to && remaining[e.from]) return &e;
    return nullptr;
  };
  uint32_t start = 0;
  while (!remaining[start]) ++start;
  std::vector<uint32_t> path;
  std::vector<const Edge*> via;
  std::vector<uint32_t> pos(g.passes.size(), kNone);
  uint32_t cur = start;
  while (pos[cur] == kNone) {
    pos[cur] = static_cast<uint32_t>(path.size());
    path.push_back(cur);
    const Edge* e = pred_edge(cur);
    if (!e) fail(ErrorKind::Internal, "graph: cycle report found no predecessor of pass '{}'", g.passes[cur].name);
    via.push_back(e);
    cur = e->from;
  }
  // path[pos[cur]..] walked backwards: reverse into forward order.
  std::string msg = "graph: cycle between passes: ";
  const uint32_t first = pos[cur];
  for (size_t i = path.size(); i-- > first;) {
    const Edge* e = via[i];  // e: e->from -> path[i]
    const ResourceRecord& r = g.resources[e->resource];
    msg += fmt::format("{} -> [{} '{}' version {}, {}] -> ", pass_label(g, e->from), r.kind(), r.name, e->version,
                       to_string(e->kind));
  }
  msg += pass_label(g, cur);
  throw Error(ErrorKind::BadInput, msg);
}

} // namespace

std::vector<uint32_t> schedule(const GraphData& g, const Analysis& an, const std::vector<bool>& keep) {
  const uint32_t n = static_cast<uint32_t>(g.passes.size());
  std::vector<uint32_t> indeg(n, 0);
  std::vector<std::vector<uint32_t>> succ(n);
  for (const Edge& e : an.edges) {
    if (!keep[e.from] || !keep[e.to]) continue;
    succ[e.from].push_back(e.to);
    ++indeg[e.to];
  }
  std::priority_queue<uint32_t, std::vector<uint32_t>, std::greater<>> ready;
  uint32_t kept = 0;
  for (uint32_t p = 0; p < n; ++p) {
    if (!keep[p]) continue;
    ++kept;
    if (indeg[p] == 0) ready.push(p);
  }
  std::vector<uint32_t> order;
  std::vector<bool> remaining = keep;
  while (!ready.empty()) {
    const uint32_t p = ready.top();
    ready.pop();
    order.push_back(p);
    remaining[p] = false;
    for (uint32_t s : succ[p])
      if (--indeg[s] == 0) ready.push(s);
  }
  if (order.size() != kept) report_cycle(g, an, remaining);
  return order;
}

} // namespace detail

using namespace detail;

CompiledGraph Graph::compile() const {
  const GraphData& g = *d_;
  Analysis an;
  an.ranges = validate(g);
  build_dependencies(g, an);
  const uint32_t n = static_cast<uint32_t>(g.passes.size());
  schedule(g, an, std::vector<bool>(n, true));  // any cycle is a declaration error, culled or not

  // Culling: keep side effects and writers of output / history final versions, then producers.
  std::vector<bool> keep(n, false);
  std::vector<uint32_t> stack;
  auto mark = [&](uint32_t p) {
    if (p < n && !keep[p]) {
      keep[p] = true;
      stack.push_back(p);
    }
  };
  for (uint32_t p = 0; p < n; ++p)
    if (g.passes[p].side_effect) mark(p);
  for (uint32_t ri = 0; ri < g.resources.size(); ++ri)
    if (g.resources[ri].output || g.resources[ri].history)
      for (uint32_t w : an.final_writers[ri]) mark(w);
  while (!stack.empty()) {
    const uint32_t p = stack.back();
    stack.pop_back();
    for (const Edge& e : an.edges)
      if (e.to == p && e.kind == EdgeKind::Raw) mark(e.from);
  }
  const std::vector<uint32_t> order = schedule(g, an, keep);

  CompiledGraph out;
  out.images.resize(g.images.size());
  out.buffers.resize(g.buffers.size());
  for (const ResourceRecord& r : g.resources) {
    if (r.is_image) {
      CompiledImage& ci = out.images[r.handle_index];
      ci.name = r.name;
      ci.desc = r.image;
      ci.usage = r.image.cube ? VK_IMAGE_USAGE_SAMPLED_BIT : 0;
      ci.imported = r.imported;
      ci.history = r.history;
      ci.output = r.output;
      ci.initial = r.initial;
      ci.final_state = r.final_state;
      ci.slot = kNoSlot;
    } else {
      CompiledBuffer& cb = out.buffers[r.handle_index];
      cb.name = r.name;
      cb.desc = r.buffer;
      cb.usage = 0;
      cb.imported = r.imported;
      cb.output = r.output;
      cb.initial = r.initial;
      cb.final_state = r.final_state;
      cb.slot = kNoSlot;
    }
  }
  auto make_pass = [&](uint32_t p) {
    CompiledPass cp;
    cp.pass = p;
    cp.name = g.passes[p].name;
    cp.queue = g.passes[p].queue;
    for (uint32_t ai : g.passes[p].accesses) {
      const AccessRecord& a = g.accesses[ai];
      const Range& rg = an.ranges[ai];
      cp.accesses.push_back(PassAccess{a.is_image, a.handle_index, a.version, a.new_version, a.access, a.write,
                                       Subresource{rg.m0, rg.mc, rg.l0, rg.lc}});
    }
    return cp;
  };
  for (uint32_t pos = 0; pos < order.size(); ++pos) {
    CompiledPass cp = make_pass(order[pos]);
    for (const PassAccess& a : cp.accesses) {
      Lifetime& lt = a.is_image ? out.images[a.resource].lifetime : out.buffers[a.resource].lifetime;
      lt.first = std::min(lt.first, pos);
      lt.last = std::max(lt.last, pos);
      const AccessInfo& info = access_info(a.access);
      if (a.is_image) out.images[a.resource].usage |= info.image_usage;
      else out.buffers[a.resource].usage |= info.buffer_usage;
    }
    out.passes.push_back(std::move(cp));
  }
  for (uint32_t p = 0; p < n; ++p) {
    if (keep[p]) continue;
    out.culled.push_back(g.passes[p].name);
    out.culled_passes.push_back(make_pass(p));
  }
  compile_render_passes(g, out);
  const std::vector<uint32_t> alias_prev = assign_slots(g, out);
  compute_barriers(g, an, alias_prev, out);
  return out;
}

} // namespace snell::graph
