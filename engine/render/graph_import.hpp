#pragma once
// Importing a Vulkan object the caller owns into a frame graph, bound at
// import: the graph description comes from the object's own spec, so a module
// that owns a resource declares it in one call and binds nothing later.
#include "engine/graph/graph.hpp"
#include "engine/vk/memory.hpp"

#include <string>

namespace snell::render {

inline graph::ImageHandle import_owned(graph::Graph& g, std::string name, const vk::Image& image,
                                       graph::ExternalState initial, graph::ExternalState final_state,
                                       bool output = false) {
  const vk::ImageSpec& s = image.spec();
  return g.import_image(std::move(name), graph::ImageDesc{s.format, s.width, s.height, s.layers, s.mips, s.samples, s.cube},
                        initial, final_state, output, image.get());
}

inline graph::BufferHandle import_owned(graph::Graph& g, std::string name, const vk::Buffer& buffer,
                                        graph::ExternalState initial, graph::ExternalState final_state,
                                        bool output = false) {
  return g.import_buffer(std::move(name), {buffer.size()}, initial, final_state, output, buffer.get());
}

} // namespace snell::render
