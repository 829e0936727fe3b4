#pragma once
// Uploads host data into a whole image through a one-pass render graph (a
// staging buffer and a transfer pass), so the barriers come from the graph.
#include "engine/render/executor.hpp"

#include <cstdint>
#include <vector>

namespace snell::render {

// Mip 0 of every layer, tightly packed, layer after layer. Leaves the image in `final_state`.
void upload_image(const vk::Context& ctx, Executor& executor, const vk::Image& image, const void* data, size_t bytes,
                  const graph::ExternalState& final_state);

// Every mip level of layer 0: levels[k] holds level k, tightly packed.
void upload_image_levels(const vk::Context& ctx, Executor& executor, const vk::Image& image,
                         const std::vector<std::vector<uint8_t>>& levels, const graph::ExternalState& final_state);

} // namespace snell::render
