// Declaration checks: handles, descs, subresource ranges, access kinds, and
// conflicting accesses inside one pass.
#include "engine/core/error.hpp"
#include "engine/graph/compiler_internal.hpp"
#include "engine/graph/vk_names.hpp"

#include <fmt/format.h>

namespace snell::graph::detail {

const char* to_string(EdgeKind k) {
  switch (k) {
  case EdgeKind::Raw: return "read-after-write";
  case EdgeKind::War: return "write-after-read";
  case EdgeKind::Waw: return "write-after-write";
  }
  return "?";
}

std::string pass_label(const GraphData& g, uint32_t pass) {
  const PassRecord& p = g.passes[pass];
  return fmt::format("pass '{}' (declared at {})", p.name, where(p.loc));
}

std::string access_label(const GraphData& g, const AccessRecord& a) {
  const ResourceRecord& r = g.resources[a.resource];
  return fmt::format("{} '{}' version {}", r.kind(), r.name, a.version);
}

namespace {

void validate_desc(const ResourceRecord& r) {
  if (!r.is_image) {
    if (r.buffer.size == 0) bad_input("graph: buffer '{}' has size 0", r.name);
    return;
  }
  const ImageDesc& d = r.image;
  if (d.width == 0 || d.height == 0)
    bad_input("graph: image '{}' has extent {}x{}; both must be >= 1", r.name, d.width, d.height);
  if (d.layers == 0) bad_input("graph: image '{}' has layers = 0", r.name);
  if (d.mips == 0) bad_input("graph: image '{}' has mips = 0", r.name);
  uint32_t max_mips = 1;
  for (uint32_t e = d.width > d.height ? d.width : d.height; e > 1; e >>= 1) ++max_mips;
  if (d.mips > max_mips)
    bad_input("graph: image '{}' has mips = {} but a {}x{} image has at most {}", r.name, d.mips, d.width,
              d.height, max_mips);
  if (d.cube && d.layers % 6 != 0)
    bad_input("graph: image '{}' is a cube but layers = {} is not a multiple of 6", r.name, d.layers);
  if (d.cube && d.width != d.height)
    bad_input("graph: image '{}' is a cube but its extent {}x{} is not square", r.name, d.width, d.height);
}

Range resolve(const GraphData& g, const AccessRecord& a) {
  const ResourceRecord& r = g.resources[a.resource];
  if (!r.is_image) return Range{};
  const Subresource& s = a.range;
  const uint32_t mips = r.image.mips, layers = r.image.layers;
  auto bad = [&](const char* what) {
    bad_input("graph: {} uses {} with {} (mips {}+{}, layers {}+{}; kAll = {}) but the image has {} mips, {} "
              "layers; access {} at {}",
              pass_label(g, a.pass), access_label(g, a), what, s.base_mip, s.mip_count, s.base_layer,
              s.layer_count, kAll, mips, layers, to_string(a.access), where(a.loc));
  };
  if (s.base_mip >= mips) bad("base_mip out of range");
  if (s.base_layer >= layers) bad("base_layer out of range");
  Range out;
  out.m0 = s.base_mip;
  out.l0 = s.base_layer;
  out.mc = s.mip_count == kAll ? mips - s.base_mip : s.mip_count;
  out.lc = s.layer_count == kAll ? layers - s.base_layer : s.layer_count;
  if (out.mc == 0 || out.lc == 0) bad("an empty range");
  if (uint64_t{out.m0} + out.mc > mips) bad("mips past the end");
  if (uint64_t{out.l0} + out.lc > layers) bad("layers past the end");
  return out;
}

void validate_kind(const GraphData& g, const AccessRecord& a) {
  const AccessInfo& info = access_info(a.access);
  const ResourceRecord& r = g.resources[a.resource];
  if (r.is_image && !info.is_image)
    bad_input("graph: {} uses {} with buffer-only access {} at {}", pass_label(g, a.pass), access_label(g, a),
              info.name, where(a.loc));
  if (!r.is_image && !info.is_buffer)
    bad_input("graph: {} uses {} with image-only access {} at {}", pass_label(g, a.pass), access_label(g, a),
              info.name, where(a.loc));
  const QueueType q = g.passes[a.pass].queue;
  if (info.stage != 0 && (info.stage & queue_stages(q)) == 0)
    bad_input("graph: {} runs on a {} queue but uses {} with access {} (stages {}) at {}", pass_label(g, a.pass),
              to_string(q), access_label(g, a), info.name, stage_string(info.stage), where(a.loc));
  if (a.write && !info.writes)
    bad_input("graph: {} calls write() on {} with read-only access {} at {}; use read()", pass_label(g, a.pass),
              access_label(g, a), info.name, where(a.loc));
}

// Two accesses of one pass to overlapping parts of one resource.
void check_pair(const GraphData& g, const AccessRecord& a, const AccessRecord& b) {
  const AccessInfo& ia = access_info(a.access);
  const AccessInfo& ib = access_info(b.access);
  const char* what = nullptr;
  if (a.write && b.write) what = "writes it twice";
  else if (a.write != b.write && a.access != b.access) what = "reads and writes it as different accesses (feedback loop)";
  else if (g.resources[a.resource].is_image && ia.layout != ib.layout) what = "uses it in two layouts";
  if (!what) return;
  bad_input("graph: {} {}: {} as {}{} at {} and {} as {}{} at {}", pass_label(g, a.pass), what,
            access_label(g, a), ia.name,
            g.resources[a.resource].is_image ? fmt::format(" ({})", layout_string(ia.layout)) : std::string(),
            where(a.loc), access_label(g, b), ib.name,
            g.resources[b.resource].is_image ? fmt::format(" ({})", layout_string(ib.layout)) : std::string(),
            where(b.loc));
}

} // namespace

std::vector<Range> validate(const GraphData& g) {
  for (const ResourceRecord& r : g.resources) validate_desc(r);
  std::vector<Range> ranges(g.accesses.size());
  for (size_t i = 0; i < g.accesses.size(); ++i) {
    const AccessRecord& a = g.accesses[i];
    if (!a.error.empty()) throw Error(ErrorKind::BadInput, a.error);
    validate_kind(g, a);
    ranges[i] = resolve(g, a);
  }
  for (uint32_t p = 0; p < g.passes.size(); ++p) {
    const auto& list = g.passes[p].accesses;
    for (size_t i = 0; i < list.size(); ++i) {
      const AccessRecord& a = g.accesses[list[i]];
      bool load_matched = false;
      for (size_t j = 0; j < list.size(); ++j) {
        const AccessRecord& b = g.accesses[list[j]];
        if (i == j || a.resource != b.resource || !ranges[list[i]].overlaps(ranges[list[j]])) continue;
        if (j > i) check_pair(g, a, b);
        if (!a.write && b.write && a.access == b.access) load_matched = true;
      }
      // read() with a writing access declares a load of the range the pass also writes.
      if (!a.write && access_info(a.access).writes && !load_matched)
        bad_input("graph: {} reads {} with writing access {} at {} but does not write an overlapping range with "
                  "it; use write()",
                  pass_label(g, p), access_label(g, a), to_string(a.access), where(a.loc));
    }
  }
  return ranges;
}

} // namespace snell::graph::detail
