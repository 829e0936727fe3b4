#include "engine/render/executor.hpp"
#include "engine/render/begin_rendering.hpp"
#include "engine/core/error.hpp"

#include <chrono>

namespace snell::render {
namespace {

constexpr uint32_t kMaxTimedPasses = 128;

vk::ImageSpec spec_of(const graph::ImageDesc& d, VkImageUsageFlags usage) {
  return {d.format, d.width, d.height, d.layers, d.mips, d.samples, d.cube, usage};
}

VkImageSubresourceRange range_of(const vk::ImageSpec& s, const graph::Subresource& r) {
  uint32_t mips = r.mip_count == graph::kAll ? s.mips - r.base_mip : r.mip_count;
  uint32_t layers = r.layer_count == graph::kAll ? s.layers - r.base_layer : r.layer_count;
  return {vk::aspect_of(s.format), r.base_mip, mips, r.base_layer, layers};
}

} // namespace

class Executor::Resources final : public graph::PassResources {
public:
  explicit Resources(const Executor& e) : e_(e) {}
  VkImage image(graph::ImageHandle h) const override { return e_.images_.at(h.index).image; }
  VkImageView view(graph::ImageHandle h, graph::Subresource r) const override { return e_.view(h.index, r, true); }
  VkBuffer buffer(graph::BufferHandle h) const override { return e_.buffers_.at(h.index); }
  void begin_rendering(VkCommandBuffer cmd) const override {
    const auto& p = e_.compiled_->passes.at(e_.recording_);
    if (!p.render_pass)
      fail(ErrorKind::Internal, "executor: pass '{}' begins rendering but declared no render pass "
                                "(PassBuilder::render_pass)", p.name);
    render::begin_rendering(cmd, *p.render_pass,
                            [this](uint32_t image, const graph::Subresource& r) { return e_.view(image, r, false); });
  }

private:
  const Executor& e_;
};

Executor::Executor(const vk::Context& ctx) : ctx_(ctx), timer_(ctx, kMaxTimedPasses) {}
Executor::~Executor() = default;

void Executor::bind_image(graph::ImageHandle h, VkImage image, const vk::ImageSpec& spec) {
  bound_images_[h.index] = {image, spec};
}

void Executor::bind_buffer(graph::BufferHandle h, VkBuffer buffer) { bound_buffers_[h.index] = buffer; }

void Executor::resolve(const graph::Graph& g, const graph::CompiledGraph& c) {
  images_.assign(c.images.size(), {});
  image_names_.assign(c.images.size(), {});
  for (uint32_t i = 0; i < c.images.size(); ++i) {
    const auto& ci = c.images[i];
    image_names_[i] = ci.name;
    if (ci.imported || ci.history) {
      auto it = bound_images_.find(i);
      if (it != bound_images_.end()) {
        images_[i] = it->second;
      } else if (VkImage physical = g.image_physical(i)) {
        images_[i] = {physical, spec_of(ci.desc, ci.usage)};  // bound at import
      } else if (ci.lifetime.used()) {
        fail(ErrorKind::Internal, "render graph: imported image '{}' used by a pass but not bound to the executor",
             ci.name);
      }
      continue;
    }
    if (ci.slot == graph::kNoSlot) continue;
    const auto& slot = c.image_slots[ci.slot];
    ImageKey key{slot.desc, slot.usage, slot.ordinal};
    auto it = image_pool_.find(key);
    if (it == image_pool_.end()) {
      std::string name = ci.name;
      for (size_t k = 1; k < slot.images.size(); ++k) name += "+" + c.images[slot.images[k]].name;
      it = image_pool_.emplace(key, vk::Image(ctx_, spec_of(slot.desc, slot.usage), name)).first;
    }
    images_[i] = {it->second.get(), it->second.spec()};
  }
  buffers_.assign(c.buffers.size(), VK_NULL_HANDLE);
  for (uint32_t i = 0; i < c.buffers.size(); ++i) {
    const auto& cb = c.buffers[i];
    if (cb.imported) {
      auto it = bound_buffers_.find(i);
      if (it != bound_buffers_.end()) {
        buffers_[i] = it->second;
      } else if (VkBuffer physical = g.buffer_physical(i)) {
        buffers_[i] = physical;  // bound at import
      } else if (cb.lifetime.used()) {
        fail(ErrorKind::Internal, "render graph: imported buffer '{}' used by a pass but not bound", cb.name);
      }
      continue;
    }
    if (cb.slot == graph::kNoSlot) continue;
    const auto& slot = c.buffer_slots[cb.slot];
    BufferKey key{slot.desc.size, slot.usage, slot.ordinal};
    auto it = buffer_pool_.find(key);
    if (it == buffer_pool_.end())
      it = buffer_pool_.emplace(key, vk::Buffer(ctx_, slot.desc.size, slot.usage, vk::MemoryUse::DeviceLocal, cb.name))
               .first;
    buffers_[i] = it->second.get();
  }
}

VkImageView Executor::view(uint32_t image, graph::Subresource r, bool sampled) const {
  const Physical& p = images_.at(image);
  auto range = range_of(p.spec, r);
  bool cube = p.spec.cube && range.baseArrayLayer % 6 == 0 && range.layerCount % 6 == 0 && range.levelCount >= 1 &&
              r.layer_count == graph::kAll;
  // A depth-stencil image's depth alone for a shader; both aspects as an attachment.
  const bool depth_only = sampled && range.aspectMask == (VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT);
  ViewKey key{p.image, range.baseMipLevel, range.levelCount, range.baseArrayLayer, range.layerCount, cube, depth_only};
  auto it = views_.find(key);
  if (it == views_.end()) {
    std::string name = fmt::format("{} view mip {}+{} layer {}+{}", image_names_.at(image), range.baseMipLevel,
                                   range.levelCount, range.baseArrayLayer, range.layerCount);
    it = views_.emplace(key, vk::make_view(ctx_, p.image, p.spec, range.baseMipLevel, range.levelCount,
                                           range.baseArrayLayer, range.layerCount, cube, name, depth_only))
             .first;
  }
  return it->second.get();
}

namespace {

void record_barriers(VkCommandBuffer cmd, const std::vector<graph::ImageBarrier>& ib,
                     const std::vector<graph::BufferBarrier>& bb, const std::vector<VkImage>& images,
                     const std::vector<vk::ImageSpec>& specs, const std::vector<VkBuffer>& buffers) {
  if (ib.empty() && bb.empty()) return;
  std::vector<VkImageMemoryBarrier2> imb;
  std::vector<VkBufferMemoryBarrier2> bmb;
  for (auto& b : ib) {
    VkImageMemoryBarrier2 x{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    x.srcStageMask = b.src_stage;
    x.srcAccessMask = b.src_access;
    x.dstStageMask = b.dst_stage;
    x.dstAccessMask = b.dst_access;
    x.oldLayout = b.old_layout;
    x.newLayout = b.new_layout;
    x.srcQueueFamilyIndex = x.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    x.image = images.at(b.image);
    x.subresourceRange = range_of(specs.at(b.image), b.range);
    imb.push_back(x);
  }
  for (auto& b : bb) {
    VkBufferMemoryBarrier2 x{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    x.srcStageMask = b.src_stage;
    x.srcAccessMask = b.src_access;
    x.dstStageMask = b.dst_stage;
    x.dstAccessMask = b.dst_access;
    x.srcQueueFamilyIndex = x.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    x.buffer = buffers.at(b.buffer);
    x.size = VK_WHOLE_SIZE;
    bmb.push_back(x);
  }
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = uint32_t(imb.size());
  dep.pImageMemoryBarriers = imb.data();
  dep.bufferMemoryBarrierCount = uint32_t(bmb.size());
  dep.pBufferMemoryBarriers = bmb.data();
  vkCmdPipelineBarrier2(cmd, &dep);
}

} // namespace

void Executor::begin(const graph::Graph& g, const graph::CompiledGraph& c, VkCommandBuffer cmd, bool timestamps) {
  resolve(g, c);
  graph_ = &g;
  compiled_ = &c;
  frame_images_.assign(images_.size(), VK_NULL_HANDLE);
  frame_specs_.assign(images_.size(), {});
  for (size_t i = 0; i < images_.size(); ++i) {
    frame_images_[i] = images_[i].image;
    frame_specs_[i] = images_[i].spec;
  }
  timed_ = timestamps ? uint32_t(std::min<size_t>(c.passes.size(), kMaxTimedPasses)) : 0;
  if (timed_) timer_.reset(cmd, timed_);
  last_.clear();
}

void Executor::record_pass(uint32_t i, VkCommandBuffer cmd) {
  if (!compiled_ || i >= compiled_->passes.size())
    fail(ErrorKind::Internal, "executor: record_pass({}) outside begin()/finish() or past the {} scheduled passes", i,
         compiled_ ? compiled_->passes.size() : 0);
  const auto& p = compiled_->passes[i];
  recording_ = i;
  Resources res(*this);
  auto t0 = std::chrono::steady_clock::now();
  record_barriers(cmd, p.image_barriers, p.buffer_barriers, frame_images_, frame_specs_, buffers_);
  if (i < timed_) timer_.begin(cmd, i);
  graph_->execute_pass(p.pass, res, cmd);
  if (i < timed_) timer_.end(cmd, i);
  auto t1 = std::chrono::steady_clock::now();
  last_.push_back({p.name, p.queue, 0.0, std::chrono::duration<double, std::milli>(t1 - t0).count()});
}

void Executor::finish(VkCommandBuffer cmd) {
  if (!compiled_) fail(ErrorKind::Internal, "executor: finish() without begin()");
  record_barriers(cmd, compiled_->final_image_barriers, compiled_->final_buffer_barriers, frame_images_,
                  frame_specs_, buffers_);
  bound_images_.clear();
  bound_buffers_.clear();
  graph_ = nullptr;
  compiled_ = nullptr;
}

void Executor::record(const graph::Graph& g, const graph::CompiledGraph& c, VkCommandBuffer cmd, bool timestamps) {
  begin(g, c, cmd, timestamps);
  for (uint32_t i = 0; i < c.passes.size(); ++i) record_pass(i, cmd);
  finish(cmd);
}

std::vector<PassTiming> Executor::timings() const {
  auto out = last_;
  auto ms = timer_.read(std::min<uint32_t>(uint32_t(out.size()), timed_));
  for (size_t i = 0; i < ms.size(); ++i) out[i].gpu_ms = ms[i];
  return out;
}

} // namespace snell::render
