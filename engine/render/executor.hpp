#pragma once
// Executor: records a compiled render graph into a command buffer. It owns the
// physical transient images and buffers, pooled across frames by
// (description, usage, slot ordinal), the views the passes ask for, and the
// per-pass GPU timestamps and CPU record times.
#include "engine/graph/graph.hpp"
#include "engine/vk/memory.hpp"
#include "engine/vk/timestamps.hpp"

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

namespace snell::render {

struct PassTiming {
  std::string name;
  graph::QueueType queue;
  double gpu_ms = 0;  // per the timing mode (frame_submit.hpp); 0 when the frame had none
  double cpu_ms = 0;  // time to record the pass's commands
};

class Executor {
public:
  explicit Executor(const vk::Context& ctx);
  ~Executor();

  // Physical objects behind the graph's imported resources, for the next record().
  void bind_image(graph::ImageHandle h, VkImage image, const vk::ImageSpec& spec);
  void bind_buffer(graph::BufferHandle h, VkBuffer buffer);

  // Records barriers, timestamps and each scheduled pass, in compiled order:
  // begin(), record_pass(i) for every i, finish(). The three may go into
  // different command buffers submitted in order to the one queue (the
  // per-pass-submit profiling mode); the graph's barriers stay valid across
  // submissions. timestamps = false records no queries: on a CPU driver they
  // are not GPU times, and each costs a flush.
  void begin(const graph::Graph& g, const graph::CompiledGraph& c, VkCommandBuffer cmd, bool timestamps);
  void record_pass(uint32_t i, VkCommandBuffer cmd);
  void finish(VkCommandBuffer cmd);
  // All of the above into one command buffer.
  void record(const graph::Graph& g, const graph::CompiledGraph& c, VkCommandBuffer cmd, bool timestamps = false);
  // Per-pass timings of the last recorded frame; call after its submission
  // completed. gpu_ms comes from the timestamps (0 if begin() had none).
  std::vector<PassTiming> timings() const;

  size_t pooled_image_count() const { return image_pool_.size(); }
  size_t pooled_buffer_count() const { return buffer_pool_.size(); }

private:
  class Resources;
  struct Physical {
    VkImage image = VK_NULL_HANDLE;
    vk::ImageSpec spec;
  };
  using ImageKey = std::tuple<graph::ImageDesc, VkImageUsageFlags, uint32_t>;
  using BufferKey = std::tuple<VkDeviceSize, VkBufferUsageFlags, uint32_t>;
  using ViewKey = std::tuple<VkImage, uint32_t, uint32_t, uint32_t, uint32_t, bool, bool>;

  void resolve(const graph::Graph& g, const graph::CompiledGraph& c);
  // sampled: for a descriptor (a depth-stencil image's depth alone), not an attachment.
  VkImageView view(uint32_t image, graph::Subresource r, bool sampled) const;

  const vk::Context& ctx_;
  std::map<ImageKey, vk::Image> image_pool_;
  std::map<BufferKey, vk::Buffer> buffer_pool_;
  std::map<uint32_t, Physical> bound_images_;
  std::map<uint32_t, VkBuffer> bound_buffers_;
  std::vector<Physical> images_;        // per graph image, this frame
  std::vector<std::string> image_names_;
  std::vector<VkBuffer> buffers_;       // per graph buffer, this frame
  mutable std::map<ViewKey, vk::UniqueImageView> views_;
  uint32_t recording_ = 0;  // position of the pass record_pass() is recording
  vk::GpuTimer timer_;
  std::vector<PassTiming> last_;
  // The frame being recorded (begin() .. finish()).
  const graph::Graph* graph_ = nullptr;
  const graph::CompiledGraph* compiled_ = nullptr;
  std::vector<VkImage> frame_images_;
  std::vector<vk::ImageSpec> frame_specs_;
  uint32_t timed_ = 0;
};

} // namespace snell::render
