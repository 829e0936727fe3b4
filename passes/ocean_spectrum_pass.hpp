#pragma once
// ocean_spectrum (compute): time evolution of the FFT ocean's h0 grid into the
// packed spectra of height, choppy displacement, slopes and displacement
// derivatives (shaders/ocean_spectrum.comp). Reads the persistent h0 image
// (2 layers: h0(k) | conj h0(-k), and m | kx | kz) and the phase table
// buffer; writes a new buffer of 2 layers of n x n vec4 (two complex fields
// each; the FFT's layout, passes/fft_pass.hpp).
#include "engine/graph/graph.hpp"
#include "engine/vk/pipeline.hpp"

#include <string>

namespace snell::passes {

class OceanSpectrumPass {
public:
  explicit OceanSpectrumPass(const vk::Context& ctx);
  graph::BufferHandle add(graph::Graph& g, graph::ImageHandle h0, graph::BufferHandle phases, uint32_t n,
                         float choppiness, const std::string& suffix = "") const;  // suffix names cascades

private:
  vk::Pipeline pipeline_;
  const vk::Context& ctx_;
};

} // namespace snell::passes
