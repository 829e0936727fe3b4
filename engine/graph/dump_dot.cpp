// to_dot(): deterministic Graphviz text of a compiled graph.
#include "engine/graph/compiled_graph.hpp"
#include "engine/graph/vk_names.hpp"

#include <fmt/format.h>

namespace snell::graph {
namespace {

std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string range_text(const CompiledGraph& g, const PassAccess& a) {
  if (!a.is_image) return {};
  const ImageDesc& d = g.images[a.resource].desc;
  const Subresource& r = a.range;
  if (r.base_mip == 0 && r.mip_count == d.mips && r.base_layer == 0 && r.layer_count == d.layers) return {};
  return fmt::format(" [mip {}+{} layer {}+{}]", r.base_mip, r.mip_count, r.base_layer, r.layer_count);
}

// "\ncolor hdr: CLEAR/STORE -> resolve hdr_resolved" per attachment of a render pass.
std::string attachments_text(const CompiledGraph& g, const CompiledPass& p) {
  if (!p.render_pass) return {};
  std::string t;
  auto one = [&](const char* role, const CompiledAttachment& a) {
    t += fmt::format("\\n{} {}: {}/{}", role, esc(g.images[a.image].name), load_op_string(a.load),
                     store_op_string(a.store));
    if (a.resolve != UINT32_MAX) t += fmt::format(" -> resolve {}", esc(g.images[a.resolve].name));
  };
  for (const auto& c : p.render_pass->color) one("color", c);
  if (p.render_pass->depth) one(p.render_pass->depth->stencil ? "depth+stencil" : "depth", *p.render_pass->depth);
  return t;
}

void pass_node(std::string& out, const CompiledGraph& g, const CompiledPass& p, const char* pos, bool culled) {
  out += fmt::format("  \"p{}\" [shape=box{}, label=\"{}{}\\n{}{}{}\"];\n", p.pass,
                     culled ? ", style=dashed, color=grey, fontcolor=grey" : "", pos, esc(p.name),
                     to_string(p.queue), attachments_text(g, p), culled ? "\\n(culled)" : "");
}

void access_edges(std::string& out, const CompiledGraph& g, const CompiledPass& p, bool culled) {
  const char* style = culled ? ", style=dashed, color=grey" : "";
  for (const PassAccess& a : p.accesses) {
    const char prefix = a.is_image ? 'i' : 'b';
    if (a.write)
      out += fmt::format("  \"p{}\" -> \"{}{}\" [label=\"{} v{}->v{}{}\"{}];\n", p.pass, prefix, a.resource,
                         to_string(a.access), a.version, a.new_version, range_text(g, a), style);
    else
      out += fmt::format("  \"{}{}\" -> \"p{}\" [label=\"{} v{}{}\"{}];\n", prefix, a.resource, p.pass,
                         to_string(a.access), a.version, range_text(g, a), style);
  }
}

std::string image_barrier_text(const CompiledGraph& g, const ImageBarrier& b) {
  return fmt::format("image '{}' mip {}+{} layer {}+{}: {}/{} -> {}/{}, {} -> {}\\l", esc(g.images[b.image].name),
                     b.range.base_mip, b.range.mip_count, b.range.base_layer, b.range.layer_count,
                     stage_string(b.src_stage), access_string(b.src_access), stage_string(b.dst_stage),
                     access_string(b.dst_access), layout_string(b.old_layout), layout_string(b.new_layout));
}

std::string buffer_barrier_text(const CompiledGraph& g, const BufferBarrier& b) {
  return fmt::format("buffer '{}': {}/{} -> {}/{}\\l", esc(g.buffers[b.buffer].name), stage_string(b.src_stage),
                     access_string(b.src_access), stage_string(b.dst_stage), access_string(b.dst_access));
}

void barrier_note(std::string& out, const CompiledGraph& g, const std::string& id, const std::string& target,
                  const std::vector<ImageBarrier>& ib, const std::vector<BufferBarrier>& bb) {
  if (ib.empty() && bb.empty()) return;
  std::string label;
  for (const ImageBarrier& b : ib) label += image_barrier_text(g, b);
  for (const BufferBarrier& b : bb) label += buffer_barrier_text(g, b);
  out += fmt::format("  \"{}\" [shape=note, label=\"{}\"];\n", id, label);
  if (!target.empty()) out += fmt::format("  \"{}\" -> \"{}\" [style=dotted, arrowhead=none];\n", id, target);
}

std::string kind_text(bool imported, bool history, bool output, uint32_t slot) {
  std::string k = history ? "history" : imported ? "imported" : "transient";
  if (output) k += ", output";
  if (slot != kNoSlot) k += fmt::format(", slot {}", slot);
  return k;
}

} // namespace

std::string to_dot(const CompiledGraph& g) {
  std::string out = "digraph \"render_graph\" {\n  rankdir=LR;\n  node [fontname=\"monospace\", fontsize=10];\n";
  for (size_t i = 0; i < g.passes.size(); ++i) pass_node(out, g, g.passes[i], fmt::format("#{} ", i).c_str(), false);
  for (const CompiledPass& p : g.culled_passes) pass_node(out, g, p, "", true);
  for (size_t i = 0; i < g.images.size(); ++i) {
    const CompiledImage& im = g.images[i];
    out += fmt::format("  \"i{}\" [shape=ellipse, label=\"{}\\n{}x{} {}{}{}{}\\n{}\"];\n", i, esc(im.name),
                       im.desc.width, im.desc.height, format_string(im.desc.format),
                       im.desc.mips > 1 ? fmt::format(" mips {}", im.desc.mips) : "",
                       im.desc.layers > 1 ? fmt::format(" layers {}", im.desc.layers) : "",
                       im.desc.cube ? " cube" : "", kind_text(im.imported, im.history, im.output, im.slot));
  }
  for (size_t i = 0; i < g.buffers.size(); ++i) {
    const CompiledBuffer& b = g.buffers[i];
    out += fmt::format("  \"b{}\" [shape=ellipse, label=\"{}\\n{} bytes\\n{}\"];\n", i, esc(b.name), b.desc.size,
                       kind_text(b.imported, false, b.output, b.slot));
  }
  for (const CompiledPass& p : g.passes) access_edges(out, g, p, false);
  for (const CompiledPass& p : g.culled_passes) access_edges(out, g, p, true);
  for (const CompiledPass& p : g.passes)
    barrier_note(out, g, fmt::format("barriers_p{}", p.pass), fmt::format("p{}", p.pass), p.image_barriers,
                 p.buffer_barriers);
  barrier_note(out, g, "final_barriers", "", g.final_image_barriers, g.final_buffer_barriers);
  out += "}\n";
  return out;
}

} // namespace snell::graph
