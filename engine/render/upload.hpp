#pragma once
// Uploads host data into a whole image through a one-pass render graph (a
// staging buffer and a transfer pass), so the barriers come from the graph.
#include "engine/render/executor.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace snell::render {

// Compiles a one-off graph (uploads, per-scene precomputation, readbacks),
// records it and waits for it.
void run_once(const vk::Context& ctx, Executor& executor, graph::Graph& g);

// Mip 0 of every layer, tightly packed, layer after layer. Leaves the image in `final_state`.
void upload_image(const vk::Context& ctx, Executor& executor, const vk::Image& image, const void* data, size_t bytes,
                  const graph::ExternalState& final_state);

// Every mip level given: levels[k] holds level k of every layer, tightly packed, layer after layer.
void upload_image_levels(const vk::Context& ctx, Executor& executor, const vk::Image& image,
                         const std::vector<std::span<const uint8_t>>& levels, const graph::ExternalState& final_state);

} // namespace snell::render
