// compile_render_passes(): each scheduled pass's attachments with their load
// and store ops, derived from its accesses and the compiled lifetimes.
#include "engine/core/error.hpp"
#include "engine/graph/compiler_internal.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <initializer_list>

namespace snell::graph::detail {
namespace {

bool has_stencil(VkFormat f) {
  return f == VK_FORMAT_D32_SFLOAT_S8_UINT || f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D16_UNORM_S8_UINT ||
         f == VK_FORMAT_S8_UINT;
}

struct Context {
  const GraphData& g;
  CompiledGraph& out;
  const CompiledPass& cp;
  uint32_t position;

  [[noreturn]] void error(const std::string& what) const {
    throw Error(ErrorKind::BadInput, fmt::format("graph: pass '{}' render pass (declared at {}): {}", cp.name,
                                                 where(g.passes[cp.pass].render_pass_loc), what));
  }

  std::string image_name(uint32_t image) const {
    return image < out.images.size() ? "image '" + out.images[image].name + "'" : fmt::format("image #{}", image);
  }

  // The pass's access of `image` among `kinds` (a write preferred: a pass that
  // loads its depth declares a read and a write of it).
  const PassAccess& find(uint32_t image, std::initializer_list<Access> kinds, const char* role) const {
    const PassAccess* found = nullptr;
    for (const PassAccess& a : cp.accesses)
      if (a.is_image && a.resource == image && std::find(kinds.begin(), kinds.end(), a.access) != kinds.end())
        if (!found || (a.write && !found->write)) found = &a;
    if (!found) {
      std::string names;
      for (Access k : kinds) names += std::string(names.empty() ? "" : " or ") + to_string(k);
      error(fmt::format("{} is its {} but the pass does not access it as {}", image_name(image), role, names));
    }
    if (found->range.mip_count != 1)
      error(fmt::format("{} ({}) is accessed over {} mips; an attachment is one mip", image_name(image), role,
                        found->range.mip_count));
    return *found;
  }

  VkAttachmentLoadOp load_op(const PassAccess& a, Load intent) const {
    const bool loads = access_info(a.access).loads || a.access == Access::DepthStencilRead;
    const CompiledImage& im = out.images[a.resource];
    if (intent == Load::Clear) {
      if (a.access == Access::DepthStencilRead) error(fmt::format("{} is read-only and cannot be cleared", image_name(a.resource)));
      return VK_ATTACHMENT_LOAD_OP_CLEAR;
    }
    if (intent == Load::Discard) {
      if (loads) error(fmt::format("{} is discarded but accessed as {}, which reads it", image_name(a.resource),
                                   to_string(a.access)));
      return VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    }
    const bool holds = im.imported || im.history || im.lifetime.first < position;
    if (holds) return VK_ATTACHMENT_LOAD_OP_LOAD;  // (an access that reads what nothing wrote fails in validate())
    return intent == Load::KeepOrClear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  }

  VkAttachmentStoreOp store_op(const PassAccess& a) const {
    if (!a.write) return VK_ATTACHMENT_STORE_OP_NONE;  // tested only
    const CompiledImage& im = out.images[a.resource];
    const bool read_later = im.lifetime.last > position || im.output || im.imported || im.history;
    return read_later ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
  }

  CompiledAttachment attachment(const PassAccess& a, Load intent) const {
    CompiledAttachment c;
    c.image = a.resource;
    c.range = a.range;
    c.layout = access_info(a.access).layout;
    c.load = load_op(a, intent);
    c.store = store_op(a);
    c.stencil = has_stencil(out.images[a.resource].desc.format);
    return c;
  }

  // Every attachment: the same extent, layer count and sample count.
  void check_shape(CompiledRenderPass& rp, const CompiledAttachment& c, const char* role, bool resolve,
                   VkSampleCountFlagBits& samples, bool& first) const {
    const uint32_t image = resolve ? c.resolve : c.image;
    const Subresource& r = resolve ? c.resolve_range : c.range;
    const ImageDesc& d = out.images[image].desc;
    const uint32_t w = std::max(1u, d.width >> r.base_mip), h = std::max(1u, d.height >> r.base_mip);
    if (first) {
      rp.width = w, rp.height = h, rp.layers = r.layer_count;
      first = false;
    } else if (w != rp.width || h != rp.height || r.layer_count != rp.layers) {
      error(fmt::format("{} ({}) is {}x{} with {} layers where the other attachments are {}x{} with {}",
                        image_name(image), role, w, h, r.layer_count, rp.width, rp.height, rp.layers));
    }
    if (resolve) return;
    if (samples == 0) samples = d.samples;
    else if (d.samples != samples)
      error(fmt::format("{} ({}) has {} samples where the other attachments have {}", image_name(image), role,
                        uint32_t(d.samples), uint32_t(samples)));
  }
};

} // namespace

void compile_render_passes(const GraphData& g, CompiledGraph& out) {
  for (uint32_t pos = 0; pos < out.passes.size(); ++pos) {
    CompiledPass& cp = out.passes[pos];
    const PassRecord& pr = g.passes[cp.pass];
    if (!pr.render_pass_error.empty()) throw Error(ErrorKind::BadInput, pr.render_pass_error);
    if (!pr.render_pass) continue;
    const Context cx{g, out, cp, pos};
    const RenderPassDecl& decl = *pr.render_pass;
    if (cp.queue != QueueType::Graphics) cx.error(fmt::format("a {} pass has no render pass", to_string(cp.queue)));
    if (decl.color.empty() && !decl.depth) cx.error("no attachment");
    CompiledRenderPass rp;
    VkSampleCountFlagBits samples{};
    bool first = true;
    for (const ColorAttachment& ca : decl.color) {
      const PassAccess& a = cx.find(ca.image.index, {Access::ColorAttachmentWrite, Access::ColorAttachmentReadWrite},
                                    "colour attachment");
      CompiledAttachment c = cx.attachment(a, ca.load);
      c.clear.color = ca.clear;
      cx.check_shape(rp, c, "colour attachment", false, samples, first);
      if (ca.resolve) {
        const PassAccess& r = cx.find(ca.resolve->index, {Access::ResolveWrite}, "resolve attachment");
        c.resolve = r.resource;
        c.resolve_range = r.range;
        c.resolve_layout = access_info(r.access).layout;
        cx.check_shape(rp, c, "resolve attachment", true, samples, first);
        if (out.images[r.resource].desc.samples != VK_SAMPLE_COUNT_1_BIT || samples == VK_SAMPLE_COUNT_1_BIT)
          cx.error(fmt::format("{} resolves {} samples into {} with {}", cx.image_name(c.image), uint32_t(samples),
                               cx.image_name(r.resource), uint32_t(out.images[r.resource].desc.samples)));
      }
      rp.color.push_back(c);
    }
    if (decl.depth) {
      const PassAccess& a =
          cx.find(decl.depth->image.index, {Access::DepthStencilWrite, Access::DepthStencilRead}, "depth attachment");
      CompiledAttachment c = cx.attachment(a, decl.depth->load);
      c.clear.depthStencil = {decl.depth->clear_depth, decl.depth->clear_stencil};
      cx.check_shape(rp, c, "depth attachment", false, samples, first);
      rp.depth = c;
    }
    rp.view_mask = decl.view_mask;
    if (decl.view_mask) {
      if (rp.layers >= 32 || (decl.view_mask >> rp.layers) != 0)
        cx.error(fmt::format("view mask {:#x} names views beyond the attachments' {} layers", decl.view_mask, rp.layers));
      rp.layers = 1;  // multiview: layerCount is ignored
    }
    cp.render_pass = std::move(rp);
  }
}

} // namespace snell::graph::detail
