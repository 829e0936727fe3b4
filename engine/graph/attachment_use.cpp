// attachment_use(): load and store needs of an attachment, from the compiled lifetimes.
#include "engine/graph/compiled_graph.hpp"

namespace snell::graph {

AttachmentUse attachment_use(const CompiledGraph& c, uint32_t position, uint32_t image) {
  const CompiledImage& im = c.images.at(image);
  const bool from_outside = im.imported || im.history;
  const bool read_outside = im.output || im.imported || im.history;
  return {im.lifetime.first == position && !from_outside, im.lifetime.last == position && !read_outside};
}

} // namespace snell::graph
