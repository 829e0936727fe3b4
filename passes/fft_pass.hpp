#pragma once
// fft (compute): 2D complex FFT of n x n data in an RGBA32F image, declared as
// two render-graph passes, "<name>_rows" then "<name>_cols" (the barrier
// between them comes from the graph). Each texel holds TWO complex numbers,
// (r,g) and (b,a), so an image with L layers carries 2L complex fields.
//   inverse: x[m] = sum_k X[k] e^{+2 pi i k.m / n}   (no 1/n^2 scaling)
//   forward: X[k] = sum_m x[m] e^{-2 pi i k.m / n}   (no scaling)
// Index 0 (DC) is texel (0,0); k = 0..n-1 in the usual FFT order (negative
// frequencies in the upper half). Stockham autosort: each row (column) is done
// by one workgroup in shared memory (radix 16 stages, then 2, 4 or 8; n = 512,
// 1024 as radix 32 x 16 / 32 x 32), several lines per workgroup at small n,
// twiddles from a table computed in double on the CPU. The intermediate between
// the two passes is a transient storage buffer "<name>_tmp<i>" (one per group of
// layers fitting maxStorageBufferRange): on CPU drivers (lavapipe) buffer stores
// cost much less than image stores.
#include "engine/graph/graph.hpp"
#include "engine/vk/memory.hpp"
#include "engine/vk/pipeline.hpp"

#include <string>

namespace snell::passes {

class FftPass {
public:
  // Builds the pipelines for this n. Throws snell::Error: BadInput for n not a
  // power of two or outside 16..4096; Unsupported if n exceeds a device limit
  // (maxComputeSharedMemorySize, maxComputeWorkGroupInvocations, ...; named in the message).
  FftPass(const vk::Context& ctx, uint32_t n);
  // Declares the passes transforming layers [0, layers) of `in` (RGBA32F, n x n,
  // at least `layers` layers). Returns the new version of `in` holding the result.
  // Throws Unsupported if one layer's intermediate exceeds maxStorageBufferRange.
  graph::ImageHandle add(graph::Graph& g, graph::ImageHandle in, uint32_t layers, bool inverse,
                         const std::string& name = "fft") const;
  uint32_t n() const { return n_; }

private:
  const vk::Context& ctx_;
  uint32_t n_;
  uint32_t lines_;          // lines (rows or columns) per workgroup
  vk::Buffer twiddles_;     // n x vec2 e^{+2 pi i m/n}; host-written once, never written by the GPU
  vk::Pipeline pipe_[2][2]; // [array][columns]
};

} // namespace snell::passes
