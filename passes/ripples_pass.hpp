#pragma once
// The ripple solver's compute passes (water/ripples.hpp; the state and the
// time stepping are engine/render/ripples.hpp's). Where the field starts,
// ripples_rest sets it to the water at rest under the first step's sources.
// Per step k of a frame:
//   ripples_rhs   reads the state (h, h_prev), writes the ADI right-hand side
//                 and the partial next state (2h - h_prev, h) into the other
//                 state buffer;
//   ripples_rows  the tridiagonal solve along each row, in place;
//   ripples_cols  along each column, completing the next state (sponge
//                 included).
// Then ripples_surface writes the field as a surface cascade's texels, which
// ripples_copy copies into its images. Every pass reads the frame's
// constants (shaders/shared/ripples.h) and the line table.
#include "engine/graph/graph.hpp"
#include "engine/vk/pipeline.hpp"
#include "passes/water_waves_pass.hpp"

#include <glm/vec2.hpp>

#include <initializer_list>

namespace snell::passes {

struct RippleInputs {
  graph::BufferHandle frame;  // gpu::RippleFrameGpu
  graph::BufferHandle lines;  // n x vec4: water::ripple_line_table
  uint32_t n = 0;
};

class RipplesPass {
public:
  explicit RipplesPass(const vk::Context& ctx);
  // Water at rest under step 0's sources into `state` (ripples_rest): h = h_prev = eta0.
  graph::BufferHandle add_rest(graph::Graph& g, const RippleInputs& in, graph::BufferHandle state) const;
  // Step `step` of the frame from state `in` into `out`; returns out's new version.
  graph::BufferHandle add_step(graph::Graph& g, const RippleInputs& in, uint32_t step, graph::BufferHandle from,
                               graph::BufferHandle to) const;
  // The field of `state` as a cascade of side size_m centred at `centre`.
  SurfaceImages add_surface(graph::Graph& g, const RippleInputs& in, graph::BufferHandle state, double size_m,
                            glm::dvec2 centre) const;

private:
  // A storage buffer of one ripples pass: read, or written (its handle then
  // takes the new version), at its binding.
  struct Bound {
    uint32_t binding;
    graph::BufferHandle* buffer;
    graph::Access access;
    bool write;
  };
  // Declares the compute pass `name`: the frame's constants and the line
  // table at bindings 0 and 1, `buffers` at theirs, `step` as the push
  // constant, groups_x x groups_y workgroups.
  void add_compute(graph::Graph& g, const char* name, const vk::Pipeline& pipeline, const RippleInputs& in,
                   uint32_t step, std::initializer_list<Bound> buffers, uint32_t groups_x, uint32_t groups_y) const;
  const vk::Context& ctx_;
  vk::Pipeline rest_, rhs_, rows_, cols_, surface_;
};

} // namespace snell::passes
