// to_json(): the compiled graph as JSON, flag bits as '|'-joined names.
#include "engine/graph/compiled_graph.hpp"
#include "engine/graph/vk_names.hpp"

#include <nlohmann/json.hpp>

namespace snell::graph {
namespace {

using nlohmann::json;

json range_json(const Subresource& r) {
  return {{"base_mip", r.base_mip}, {"mip_count", r.mip_count}, {"base_layer", r.base_layer},
          {"layer_count", r.layer_count}};
}

json state_json(const ExternalState& s) {
  return {{"stage", stage_string(s.stage)}, {"access", access_string(s.access)}, {"layout", layout_string(s.layout)}};
}

json image_barrier_json(const CompiledGraph& g, const ImageBarrier& b) {
  return {{"image", b.image},
          {"name", g.images[b.image].name},
          {"range", range_json(b.range)},
          {"src_stage", stage_string(b.src_stage)},
          {"dst_stage", stage_string(b.dst_stage)},
          {"src_access", access_string(b.src_access)},
          {"dst_access", access_string(b.dst_access)},
          {"old_layout", layout_string(b.old_layout)},
          {"new_layout", layout_string(b.new_layout)}};
}

json buffer_barrier_json(const CompiledGraph& g, const BufferBarrier& b) {
  return {{"buffer", b.buffer},
          {"name", g.buffers[b.buffer].name},
          {"src_stage", stage_string(b.src_stage)},
          {"dst_stage", stage_string(b.dst_stage)},
          {"src_access", access_string(b.src_access)},
          {"dst_access", access_string(b.dst_access)}};
}

json barriers_json(const CompiledGraph& g, const std::vector<ImageBarrier>& ib, const std::vector<BufferBarrier>& bb,
                   json& buffers_out) {
  json images = json::array();
  for (const auto& b : ib) images.push_back(image_barrier_json(g, b));
  buffers_out = json::array();
  for (const auto& b : bb) buffers_out.push_back(buffer_barrier_json(g, b));
  return images;
}

json attachment_json(const CompiledGraph& g, const CompiledAttachment& a) {
  json j = {{"image", a.image},
            {"name", g.images[a.image].name},
            {"range", range_json(a.range)},
            {"layout", layout_string(a.layout)},
            {"load", load_op_string(a.load)},
            {"store", store_op_string(a.store)}};
  if (a.stencil) j["stencil"] = true;
  if (a.resolve != UINT32_MAX) j["resolve"] = {{"image", a.resolve}, {"name", g.images[a.resolve].name}};
  return j;
}

json render_pass_json(const CompiledGraph& g, const CompiledRenderPass& rp) {
  json color = json::array();
  for (const auto& c : rp.color) color.push_back(attachment_json(g, c));
  return {{"color", color},
          {"depth", rp.depth ? attachment_json(g, *rp.depth) : json(nullptr)},
          {"width", rp.width},
          {"height", rp.height},
          {"layers", rp.layers},
          {"view_mask", rp.view_mask}};
}

json pass_json(const CompiledGraph& g, const CompiledPass& p) {
  json accesses = json::array();
  for (const PassAccess& a : p.accesses) {
    json j = {{"kind", a.is_image ? "image" : "buffer"},
              {"resource", a.resource},
              {"name", a.is_image ? g.images[a.resource].name : g.buffers[a.resource].name},
              {"access", to_string(a.access)},
              {"write", a.write},
              {"version", a.version},
              {"new_version", a.new_version}};
    if (a.is_image) j["range"] = range_json(a.range);
    accesses.push_back(std::move(j));
  }
  json buffers;
  json images = barriers_json(g, p.image_barriers, p.buffer_barriers, buffers);
  json j = {{"pass", p.pass},         {"name", p.name},           {"queue", to_string(p.queue)},
            {"accesses", accesses}, {"image_barriers", images}, {"buffer_barriers", buffers}};
  if (p.render_pass) j["render_pass"] = render_pass_json(g, *p.render_pass);
  return j;
}

json lifetime_json(const Lifetime& l) {
  if (!l.used()) return nullptr;
  return {{"first", l.first}, {"last", l.last}};
}

json slot_json(uint32_t slot) { return slot == kNoSlot ? json(nullptr) : json(slot); }

} // namespace

nlohmann::json to_json(const CompiledGraph& g) {
  json j;
  j["passes"] = json::array();
  for (const auto& p : g.passes) j["passes"].push_back(pass_json(g, p));
  j["culled"] = g.culled;
  j["culled_passes"] = json::array();
  for (const auto& p : g.culled_passes) j["culled_passes"].push_back(pass_json(g, p));
  j["images"] = json::array();
  for (const CompiledImage& im : g.images) {
    j["images"].push_back({{"name", im.name},
                           {"format", format_string(im.desc.format)},
                           {"width", im.desc.width},
                           {"height", im.desc.height},
                           {"layers", im.desc.layers},
                           {"mips", im.desc.mips},
                           {"samples", static_cast<uint32_t>(im.desc.samples)},
                           {"cube", im.desc.cube},
                           {"usage", image_usage_string(im.usage)},
                           {"imported", im.imported},
                           {"history", im.history},
                           {"output", im.output},
                           {"initial", state_json(im.initial)},
                           {"final", state_json(im.final_state)},
                           {"lifetime", lifetime_json(im.lifetime)},
                           {"slot", slot_json(im.slot)}});
  }
  j["buffers"] = json::array();
  for (const CompiledBuffer& b : g.buffers) {
    j["buffers"].push_back({{"name", b.name},
                            {"size", b.desc.size},
                            {"usage", buffer_usage_string(b.usage)},
                            {"imported", b.imported},
                            {"output", b.output},
                            {"initial", state_json(b.initial)},
                            {"final", state_json(b.final_state)},
                            {"lifetime", lifetime_json(b.lifetime)},
                            {"slot", slot_json(b.slot)}});
  }
  j["image_slots"] = json::array();
  for (const ImageSlot& s : g.image_slots)
    j["image_slots"].push_back({{"format", format_string(s.desc.format)},
                                {"width", s.desc.width},
                                {"height", s.desc.height},
                                {"usage", image_usage_string(s.usage)},
                                {"ordinal", s.ordinal},
                                {"images", s.images}});
  j["buffer_slots"] = json::array();
  for (const BufferSlot& s : g.buffer_slots)
    j["buffer_slots"].push_back({{"size", s.desc.size},
                                 {"usage", buffer_usage_string(s.usage)},
                                 {"ordinal", s.ordinal},
                                 {"buffers", s.buffers}});
  json fb;
  j["final_image_barriers"] = barriers_json(g, g.final_image_barriers, g.final_buffer_barriers, fb);
  j["final_buffer_barriers"] = fb;
  return j;
}

} // namespace snell::graph
