// Dependencies between passes from versioned accesses, tracked per subresource
// (mip x layer): each version has a map subresource -> writer pass.
#include "engine/core/error.hpp"
#include "engine/graph/compiler_internal.hpp"

#include <algorithm>
#include <tuple>
#include <fmt/format.h>

namespace snell::graph::detail {
namespace {

using WriterMap = std::vector<uint32_t>;  // per subresource: pass, kNone or kExternal

template <class F>
void for_each_sub(const Range& r, uint32_t layers, F&& f) {
  for (uint32_t m = r.m0; m < r.m0 + r.mc; ++m)
    for (uint32_t l = r.l0; l < r.l0 + r.lc; ++l) f(m * layers + l, m, l);
}

[[noreturn]] void unwritten(const GraphData& g, const AccessRecord& a, uint32_t version, uint32_t mip,
                            uint32_t layer, const char* how) {
  const ResourceRecord& r = g.resources[a.resource];
  const std::string sub = r.is_image ? fmt::format(" (mip {}, layer {})", mip, layer) : std::string();
  bad_input("graph: {} {} {} '{}' version {}{} as {} at {}, but no pass wrote it{}", pass_label(g, a.pass), how,
            r.kind(), r.name, version, sub, to_string(a.access), where(a.loc),
            r.external_v0() ? "" : " (a created resource has no content before its first write)");
}

} // namespace

void build_dependencies(const GraphData& g, Analysis& an) {
  an.edges.clear();
  an.final_writers.assign(g.resources.size(), {});
  // Per resource: writer maps for every version.
  std::vector<std::vector<WriterMap>> maps(g.resources.size());
  for (uint32_t ri = 0; ri < g.resources.size(); ++ri) {
    const ResourceRecord& r = g.resources[ri];
    auto& vm = maps[ri];
    vm.reserve(r.latest() + 1);
    vm.emplace_back(sub_count(r), r.external_v0() ? kExternal : kNone);
    for (uint32_t v = 1; v <= r.latest(); ++v) {
      const uint32_t rec = r.version_writers[v - 1];
      WriterMap next = vm.back();
      for_each_sub(an.ranges[rec], layer_count(r), [&](uint32_t s, uint32_t, uint32_t) { next[s] = g.accesses[rec].pass; });
      vm.push_back(std::move(next));
    }
    an.final_writers[ri] = vm.back();
  }

  auto add = [&](uint32_t from, uint32_t to, uint32_t res, uint32_t version, EdgeKind k) {
    if (from != to && from != kNone && from != kExternal) an.edges.push_back(Edge{from, to, res, version, k});
  };

  for (uint32_t ai = 0; ai < g.accesses.size(); ++ai) {
    const AccessRecord& a = g.accesses[ai];
    const ResourceRecord& r = g.resources[a.resource];
    const auto& vm = maps[a.resource];
    const uint32_t layers = layer_count(r);
    if (a.write) {
      const bool loads = access_info(a.access).loads;
      for_each_sub(an.ranges[ai], layers, [&](uint32_t s, uint32_t m, uint32_t l) {
        const uint32_t prev = vm[a.version][s];
        if (loads && prev == kNone) unwritten(g, a, a.version, m, l, "loads");
        add(prev, a.pass, a.resource, a.version, loads ? EdgeKind::Raw : EdgeKind::Waw);
      });
      continue;
    }
    for_each_sub(an.ranges[ai], layers, [&](uint32_t s, uint32_t m, uint32_t l) {
      const uint32_t w = vm[a.version][s];
      if (w == kNone) unwritten(g, a, a.version, m, l, "reads");
      add(w, a.pass, a.resource, a.version, EdgeKind::Raw);
      // The first later write of this subresource must wait for this read.
      for (uint32_t u = a.version + 1; u <= r.latest(); ++u) {
        const uint32_t wrec = r.version_writers[u - 1];
        if (an.ranges[wrec].contains(m, l)) {
          add(a.pass, g.accesses[wrec].pass, a.resource, a.version, EdgeKind::War);
          break;
        }
      }
    });
  }
  std::sort(an.edges.begin(), an.edges.end(), [](const Edge& x, const Edge& y) {
    return std::tie(x.from, x.to, x.kind, x.resource, x.version) < std::tie(y.from, y.to, y.kind, y.resource, y.version);
  });
  an.edges.erase(std::unique(an.edges.begin(), an.edges.end()), an.edges.end());
}

} // namespace snell::graph::detail
