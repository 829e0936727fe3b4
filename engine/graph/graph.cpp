#include "engine/graph/graph.hpp"
#include <algorithm>
#include <cmath>

#include "engine/core/error.hpp"
#include "engine/graph/graph_data.hpp"

#include <fmt/format.h>

#include <utility>

namespace snell::graph {

namespace detail {
std::string where(const std::source_location& loc) {
  return fmt::format("{}:{}", loc.file_name(), loc.line());
}
} // namespace detail

using detail::GraphData;
using detail::kNone;
using detail::ResourceRecord;

uint32_t PassBuilder::add(bool is_image, uint32_t index, uint32_t version, Access access, bool write,
                          Subresource range, std::source_location loc) {
  detail::AccessRecord rec;
  rec.pass = pass_;
  rec.is_image = is_image;
  rec.handle_index = index;
  rec.version = version;
  rec.new_version = version;
  rec.access = access;
  rec.write = write;
  rec.range = range;
  rec.loc = loc;
  const auto& table = is_image ? g_->images : g_->buffers;
  const char* kind = is_image ? "image" : "buffer";
  const std::string& pname = g_->passes[pass_].name;
  if (index >= table.size()) {
    rec.error = fmt::format("graph: pass '{}' {} an invalid {} handle (index {}) at {}", pname,
                            write ? "writes" : "reads", kind, index, detail::where(loc));
  } else {
    rec.resource = table[index];
    ResourceRecord& res = g_->resources[rec.resource];
    const uint32_t latest = res.latest();
    if (!write && version > latest) {
      rec.error = fmt::format("graph: pass '{}' reads {} '{}' version {}, which does not exist (latest {}) at {}",
                              pname, kind, res.name, version, latest, detail::where(loc));
    } else if (write && version > latest) {
      rec.error = fmt::format("graph: pass '{}' writes {} '{}' version {}, which does not exist (latest {}) at {}",
                              pname, kind, res.name, version, latest, detail::where(loc));
    } else if (write && version < latest) {
      const auto& prod = g_->accesses[res.version_writers[version]];
      rec.error = fmt::format(
          "graph: pass '{}' writes {} '{}' version {}, but version {} was already written by pass '{}' ({}); "
          "writes must use the latest handle, at {}",
          pname, kind, res.name, version, version + 1, g_->passes[prod.pass].name, detail::where(prod.loc),
          detail::where(loc));
    } else if (write) {
      rec.new_version = latest + 1;
      res.version_writers.push_back(static_cast<uint32_t>(g_->accesses.size()));
    }
  }
  g_->passes[pass_].accesses.push_back(static_cast<uint32_t>(g_->accesses.size()));
  g_->accesses.push_back(std::move(rec));
  return g_->accesses.back().new_version;
}

ImageHandle PassBuilder::read(ImageHandle h, Access a, Subresource r, std::source_location loc) {
  add(true, h.index, h.version, a, false, r, loc);
  return h;
}
ImageHandle PassBuilder::write(ImageHandle h, Access a, Subresource r, std::source_location loc) {
  return ImageHandle{h.index, add(true, h.index, h.version, a, true, r, loc)};
}
BufferHandle PassBuilder::read(BufferHandle h, Access a, std::source_location loc) {
  add(false, h.index, h.version, a, false, Subresource{0, 1, 0, 1}, loc);
  return h;
}
BufferHandle PassBuilder::write(BufferHandle h, Access a, std::source_location loc) {
  return BufferHandle{h.index, add(false, h.index, h.version, a, true, Subresource{0, 1, 0, 1}, loc)};
}
PassBuilder& PassBuilder::render_pass(RenderPassDecl decl, std::source_location loc) {
  auto& p = g_->passes[pass_];
  if (p.render_pass && p.render_pass_error.empty())
    p.render_pass_error = fmt::format("graph: pass '{}' declares a second render pass at {} (the first at {})", p.name,
                                      detail::where(loc), detail::where(p.render_pass_loc));
  p.render_pass = std::move(decl);
  p.render_pass_loc = loc;
  return *this;
}
PassBuilder& PassBuilder::side_effect() {
  g_->passes[pass_].side_effect = true;
  return *this;
}
PassBuilder& PassBuilder::execute(ExecuteFn fn) {
  g_->passes[pass_].fn = std::move(fn);
  return *this;
}

Graph::Graph() : d_(std::make_unique<GraphData>()) {}
Graph::~Graph() = default;
Graph::Graph(Graph&&) noexcept = default;
Graph& Graph::operator=(Graph&&) noexcept = default;

namespace {
uint32_t add_resource(GraphData& d, ResourceRecord r) {
  auto& table = r.is_image ? d.images : d.buffers;
  r.handle_index = static_cast<uint32_t>(table.size());
  table.push_back(static_cast<uint32_t>(d.resources.size()));
  d.resources.push_back(std::move(r));
  return d.resources.back().handle_index;
}
} // namespace

ImageHandle Graph::create_image(std::string name, ImageDesc desc) {
  ResourceRecord r;
  r.name = d_->name_prefix + name;
  r.image = desc;
  return ImageHandle{add_resource(*d_, std::move(r)), 0};
}

std::string Graph::set_name_prefix(std::string prefix) {
  std::swap(prefix, d_->name_prefix);
  return prefix;
}

void Graph::set_output_extent(uint32_t width, uint32_t height) {
  d_->output_width = width;
  d_->output_height = height;
}

ImageDesc Graph::output_relative(VkFormat format, double scale, VkSampleCountFlagBits samples) const {
  if (d_->output_width == 0 || d_->output_height == 0)
    fail(ErrorKind::Internal, "render graph: output_relative({}) before set_output_extent()", scale);
  if (!(scale > 0) || !std::isfinite(scale))
    fail(ErrorKind::Internal, "render graph: output_relative scale {} is not a positive number", scale);
  auto side = [&](uint32_t n) { return uint32_t(std::max(1.0, std::round(n * scale))); };
  ImageDesc d;
  d.format = format;
  d.width = side(d_->output_width);
  d.height = side(d_->output_height);
  d.samples = samples;
  return d;
}

BufferHandle Graph::create_buffer(std::string name, BufferDesc desc) {
  ResourceRecord r;
  r.name = d_->name_prefix + name;
  r.is_image = false;
  r.buffer = desc;
  return BufferHandle{add_resource(*d_, std::move(r)), 0};
}

ImageHandle Graph::import_image(std::string name, ImageDesc desc, ExternalState initial,
                                ExternalState final_state, bool output, VkImage physical) {
  ResourceRecord r;
  r.physical_image = physical;
  r.name = std::move(name);
  r.image = desc;
  r.imported = true;
  r.output = output;
  r.initial = initial;
  r.final_state = final_state;
  return ImageHandle{add_resource(*d_, std::move(r)), 0};
}

BufferHandle Graph::import_buffer(std::string name, BufferDesc desc, ExternalState initial,
                                  ExternalState final_state, bool output, VkBuffer physical) {
  ResourceRecord r;
  r.physical_buffer = physical;
  r.name = std::move(name);
  r.is_image = false;
  r.buffer = desc;
  r.imported = true;
  r.output = output;
  r.initial = initial;
  r.final_state = final_state;
  return BufferHandle{add_resource(*d_, std::move(r)), 0};
}

ImageHandle Graph::import_history(std::string name, ImageDesc desc, ExternalState initial,
                                  ExternalState final_state, VkImage physical) {
  ResourceRecord r;
  r.physical_image = physical;
  r.name = std::move(name);
  r.image = desc;
  r.history = true;
  r.initial = initial;
  r.final_state = final_state;
  return ImageHandle{add_resource(*d_, std::move(r)), 0};
}

PassBuilder Graph::add_pass(std::string name, QueueType queue, std::source_location loc) {
  detail::PassRecord p;
  p.name = d_->name_prefix + name;
  p.queue = queue;
  p.loc = loc;
  d_->passes.push_back(std::move(p));
  return PassBuilder(d_.get(), static_cast<uint32_t>(d_->passes.size() - 1));
}

PassBuilder Graph::pass(uint32_t index) {
  if (index >= d_->passes.size()) bad_input("graph: pass index {} out of range ({} passes)", index, d_->passes.size());
  return PassBuilder(d_.get(), index);
}

namespace {
const detail::PassRecord& pass_at(const GraphData& d, uint32_t i) {
  if (i >= d.passes.size()) bad_input("graph: pass index {} out of range ({} passes)", i, d.passes.size());
  return d.passes[i];
}
const ResourceRecord& res_at(const GraphData& d, bool image, uint32_t i) {
  const auto& t = image ? d.images : d.buffers;
  if (i >= t.size()) bad_input("graph: {} index {} out of range ({})", image ? "image" : "buffer", i, t.size());
  return d.resources[t[i]];
}
} // namespace

uint32_t Graph::pass_count() const { return static_cast<uint32_t>(d_->passes.size()); }
const std::string& Graph::pass_name(uint32_t p) const { return pass_at(*d_, p).name; }
QueueType Graph::pass_queue(uint32_t p) const { return pass_at(*d_, p).queue; }
const ExecuteFn& Graph::pass_execute(uint32_t p) const { return pass_at(*d_, p).fn; }
bool Graph::pass_side_effect(uint32_t p) const { return pass_at(*d_, p).side_effect; }
void Graph::execute_pass(uint32_t p, const PassResources& res, VkCommandBuffer cmd) const {
  const auto& fn = pass_at(*d_, p).fn;
  if (fn) fn(res, cmd);
}

uint32_t Graph::image_count() const { return static_cast<uint32_t>(d_->images.size()); }
const std::string& Graph::image_name(uint32_t i) const { return res_at(*d_, true, i).name; }
const ImageDesc& Graph::image_desc(uint32_t i) const { return res_at(*d_, true, i).image; }
bool Graph::image_imported(uint32_t i) const { return res_at(*d_, true, i).external_v0(); }
bool Graph::image_history(uint32_t i) const { return res_at(*d_, true, i).history; }
VkImage Graph::image_physical(uint32_t i) const { return res_at(*d_, true, i).physical_image; }
VkBuffer Graph::buffer_physical(uint32_t i) const { return res_at(*d_, false, i).physical_buffer; }
ExternalState Graph::image_initial(uint32_t i) const { return res_at(*d_, true, i).initial; }
ExternalState Graph::image_final(uint32_t i) const { return res_at(*d_, true, i).final_state; }

uint32_t Graph::buffer_count() const { return static_cast<uint32_t>(d_->buffers.size()); }
const std::string& Graph::buffer_name(uint32_t i) const { return res_at(*d_, false, i).name; }
const BufferDesc& Graph::buffer_desc(uint32_t i) const { return res_at(*d_, false, i).buffer; }
bool Graph::buffer_imported(uint32_t i) const { return res_at(*d_, false, i).imported; }
ExternalState Graph::buffer_initial(uint32_t i) const { return res_at(*d_, false, i).initial; }
ExternalState Graph::buffer_final(uint32_t i) const { return res_at(*d_, false, i).final_state; }

} // namespace snell::graph
