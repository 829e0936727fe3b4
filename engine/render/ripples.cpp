#include "engine/render/ripples.hpp"
#include "engine/core/error.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/upload.hpp"
#include "passes/ripples_pass.hpp"
#include "shaders/shared/ripples.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace snell::render {

water::RippleParams ripple_params(const scene::Water& w) {
  water::RippleParams p;
  p.n = w.ripples.resolution;
  p.size_m = w.ripples.size_m;
  p.speed_mps = w.ripples.speed_mps;
  p.damping = w.ripples.damping;
  p.sponge_cells = std::max(4, p.n / 16);
  return p;
}

Ripples::Ripples(const vk::Context& ctx, const water::RippleParams& params, double time_step_s, double warmup_s,
                 double height_bound_m)
    : ctx_(ctx), params_(params), time_step_s_(time_step_s), warmup_s_(warmup_s), height_bound_(height_bound_m),
      pass_(std::make_unique<passes::RipplesPass>(ctx)) {
  if (params.n < 8 || params.n % 8 != 0)
    fail(ErrorKind::Internal, "ripples: {} cells a side (a multiple of 8 is needed)", params.n);
  const VkDeviceSize bytes = VkDeviceSize(params.n) * params.n * 2 * sizeof(float);
  const auto usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                     VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  for (int i = 0; i < 2; ++i)
    state_[i] = vk::Buffer(ctx, bytes, usage, vk::MemoryUse::DeviceLocal, fmt::format("ripples_state{}", i));
  frame_ = vk::Buffer(ctx, sizeof(gpu::RippleFrameGpu), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload,
                      "ripples_frame");
  lines_ = vk::Buffer(ctx, VkDeviceSize(params.n) * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload,
                      "ripples_lines");
}

Ripples::~Ripples() = default;

glm::dvec2 Ripples::centre_of(const Clock& c) const { return glm::dvec2(c.centre_cells) * params_.dx(); }
glm::dvec2 Ripples::centre() const { return centre_of(now_); }

void Ripples::commit() {
  if (pending_) now_ = *pending_;
  pending_.reset();
}

graph::BufferHandle Ripples::declare(graph::Graph& g, Clock& c, double dt, const std::vector<Step>& steps,
                                     std::optional<double> rest, const Sources& sources) {
  const int n = params_.n;
  const double dx = params_.dx();
  const water::RippleStep constants = water::ripple_step(params_, dt > 0 ? dt : time_step_s_);
  gpu::RippleFrameGpu frame{};
  frame.steps[0].grid = glm::ivec4(n, 0, 0, 0);
  const glm::dvec2 centre = centre_of(c), corner = centre - 0.5 * params_.size_m;
  // Step 0's sources also set the water at rest (with no steps: those at *rest).
  const size_t written = std::max<size_t>(steps.size(), rest ? 1 : 0);
  for (size_t k = 0; k < written; ++k) {
    gpu::RippleStepGpu& s = frame.steps[k];
    s.step = glm::vec4(float(constants.courant2), float(constants.gamma_dt), float(constants.inv_beta),
                       float(constants.a));
    const double at = k < steps.size() ? steps[k].t : *rest;
    std::vector<water::RippleSource> src = sources ? sources(at) : std::vector<water::RippleSource>{};
    // Only those whose dip reaches the grid, the nearest to its centre first.
    const double half = 0.5 * params_.size_m;
    std::erase_if(src, [&](const water::RippleSource& r) {
      const glm::dvec2 d = glm::abs(r.centre - centre);
      const double reach = water::kSourceCutoff * r.radius_m;
      return !(d.x < half + reach && d.y < half + reach) || !(r.radius_m > 0) || !(r.depth_m != 0);
    });
    std::sort(src.begin(), src.end(), [&](const auto& a, const auto& b) {
      return glm::length(a.centre - centre) < glm::length(b.centre - centre);
    });
    const int count = std::min<int>(int(src.size()), water::kMaxRippleSources);
    s.history = glm::vec4(k == 0 && c.last_dt > 0 && !rest ? float(dt / c.last_dt) : 1.0f, 0.0f, 0.0f, 0.0f);
    const glm::ivec2 shift = k < steps.size() ? steps[k].shift : glm::ivec2(0);
    s.grid = glm::ivec4(n, shift.x, shift.y, count);
    for (int i = 0; i < count; ++i) {
      const glm::dvec2 cell = (src[size_t(i)].centre - corner) / dx;
      const double r = src[size_t(i)].radius_m / dx;
      s.sources[i] = glm::vec4(float(cell.x), float(cell.y), float(1.0 / (r * r)), float(src[size_t(i)].depth_m));
    }
  }
  frame.surface = glm::vec4(float(height_bound_), float(0.5 / dx), 0.0f, 0.0f);
  std::memcpy(frame_.mapped(), &frame, sizeof(frame));
  const auto table = water::ripple_line_table(params_, constants);
  std::memcpy(lines_.mapped(), table.data(), table.size() * sizeof(table[0]));

  passes::RippleInputs in{import_owned(g, "ripples_frame", frame_, kHostWritten, {}),
                          import_owned(g, "ripples_lines", lines_, kHostWritten, {}), uint32_t(n)};
  const graph::ExternalState initial = c.valid ? kStorageInCompute : graph::ExternalState{};
  graph::BufferHandle state[2] = {
      import_owned(g, "ripples_state0", state_[0], initial, kStorageInCompute, true),
      import_owned(g, "ripples_state1", state_[1], initial, kStorageInCompute, true)};
  if (rest) state[c.current] = pass_->add_rest(g, in, state[c.current]);
  for (size_t k = 0; k < steps.size(); ++k) {
    const graph::NameScope scope(g, fmt::format("ripples/step{}", k));
    state[1 - c.current] = pass_->add_step(g, in, uint32_t(k), state[c.current], state[1 - c.current]);
    c.current = 1 - c.current;
  }
  c.valid = true;
  c.steps_last_frame = int(steps.size());
  if (rest) c.last_dt = 0;
  if (!steps.empty()) c.last_dt = dt;
  frame_h_ = in.frame, lines_h_ = in.lines;
  return state[c.current];
}

passes::SurfaceImages Ripples::add(graph::Graph& g, double t, glm::dvec2 camera_xz, const Sources& sources) {
  const double dx = params_.dx();
  const glm::i64vec2 want(std::llround(camera_xz.x / dx), std::llround(camera_xz.y / dx));
  Clock c = now_;
  std::vector<Step> steps;
  double dt = 0;
  const bool reset = !c.valid || !c.t_prev || t < *c.t_prev || t - *c.t_prev > std::max(warmup_s_, 1.0);
  if (reset) {
    c.centre_cells = want;
    c.valid = false;
    if (warmup_s_ > 0) {
      const int k = std::clamp(int(std::ceil(warmup_s_ / time_step_s_ - 1e-9)), 1, SNELL_MAX_RIPPLE_STEPS);
      dt = warmup_s_ / k;
      for (int i = 0; i < k; ++i) steps.push_back({t - warmup_s_ + i * dt, {0, 0}});
    }
  } else if (t > *c.t_prev) {
    const double gap = t - *c.t_prev;
    const int k = std::clamp(int(std::ceil(gap / time_step_s_ - 1e-9)), 1, kMaxStepsPerFrame);
    dt = gap / k;
    for (int i = 0; i < k; ++i) steps.push_back({*c.t_prev + i * dt, {0, 0}});
    // The grid follows the camera on frames that step (the first step reads the state shifted).
    const glm::i64vec2 moved = glm::clamp(want - c.centre_cells, glm::i64vec2(-params_.n), glm::i64vec2(params_.n));
    steps.front().shift = glm::ivec2(moved);
    c.centre_cells = want;
  }
  const std::optional<double> rest = reset ? std::optional(t - warmup_s_) : std::nullopt;
  const graph::BufferHandle state = declare(g, c, dt, steps, rest, sources);
  c.t_prev = t;
  pending_ = c;
  const passes::RippleInputs in{frame_h_, lines_h_, uint32_t(params_.n)};
  return pass_->add_surface(g, in, state, params_.size_m, centre_of(c));
}

void Ripples::add_steps(graph::Graph& g, double dt, int count, const std::vector<water::RippleSource>& sources) {
  if (count < 0 || count > SNELL_MAX_RIPPLE_STEPS)
    fail(ErrorKind::Internal, "ripples: {} steps in one graph (at most {})", count, SNELL_MAX_RIPPLE_STEPS);
  const std::vector<Step> steps(size_t(count), Step{});
  declare(g, now_, dt, steps, now_.valid ? std::nullopt : std::optional(0.0), [&](double) { return sources; });
  pending_.reset();
}

namespace {

// One transfer pass, run and waited for: `bytes` of `from` (found in
// `from_state`, left in `from_final`) into `to` (left in `to_state`).
void copy_once(const vk::Context& ctx, Executor& executor, const char* name, const vk::Buffer& from,
               const graph::ExternalState& from_state, const graph::ExternalState& from_final, const vk::Buffer& to,
               const graph::ExternalState& to_state, VkDeviceSize bytes) {
  graph::Graph g;
  auto src = import_owned(g, "from", from, from_state, from_final);
  auto dst = import_owned(g, "to", to, {}, to_state, true);
  auto pass = g.add_pass(name, graph::QueueType::Transfer);
  pass.read(src, graph::Access::TransferSrc);
  dst = pass.write(dst, graph::Access::TransferDst);
  pass.execute([src, dst, bytes](const graph::PassResources& r, VkCommandBuffer cmd) {
    const VkBufferCopy region{0, 0, bytes};
    vkCmdCopyBuffer(cmd, r.buffer(src), r.buffer(dst), 1, &region);
  });
  run_once(ctx, executor, g);
}

} // namespace

void Ripples::set_state(Executor& executor, const std::vector<float>& h, const std::vector<float>& h_prev) {
  const size_t cells = size_t(params_.n) * params_.n;
  if (h.size() != cells || h_prev.size() != cells)
    fail(ErrorKind::Internal, "ripples: set_state with {} and {} values for {} cells", h.size(), h_prev.size(), cells);
  vk::Buffer staging(ctx_, cells * 8, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUse::Upload, "ripples staging");
  auto* dst = static_cast<float*>(staging.mapped());
  for (size_t k = 0; k < cells; ++k) dst[2 * k] = h[k], dst[2 * k + 1] = h_prev[k];
  copy_once(ctx_, executor, "ripples_set_state", staging, kHostWritten, {}, state_[now_.current], kStorageInCompute,
            cells * 8);
  now_.valid = true;
  now_.last_dt = 0;
  pending_.reset();
}

std::pair<std::vector<float>, std::vector<float>> Ripples::read_state(Executor& executor) const {
  const size_t cells = size_t(params_.n) * params_.n;
  vk::Buffer readback(ctx_, cells * 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "ripples readback");
  copy_once(ctx_, executor, "ripples_read_state", state_[now_.current], kStorageInCompute, kStorageInCompute, readback,
            kHostRead, cells * 8);
  readback.invalidate();
  const auto* src = static_cast<const float*>(readback.mapped());
  std::pair<std::vector<float>, std::vector<float>> out{std::vector<float>(cells), std::vector<float>(cells)};
  for (size_t k = 0; k < cells; ++k) out.first[k] = src[2 * k], out.second[k] = src[2 * k + 1];
  return out;
}

} // namespace snell::render
