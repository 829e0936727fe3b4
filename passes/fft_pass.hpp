#pragma once
// fft (compute): 2D complex FFT of n x n data in a storage buffer, in place,
// declared as two render-graph passes, "<name>_rows" then "<name>_cols" (the
// barrier between them comes from the graph). The buffer holds `layers` layers
// of n x n elements, row-major, layer after layer; an element holds one complex
// number (vec2, fields_per_element = 1) or two, (x,y) and (z,w), transformed
// together (vec4, fields_per_element = 2), so a buffer carries layers x
// fields_per_element complex fields.
//   inverse: x[m] = sum_k X[k] e^{+2 pi i k.m / n}   (no 1/n^2 scaling)
//   forward: X[k] = sum_m x[m] e^{-2 pi i k.m / n}   (no scaling)
// Index 0 (DC) is element (0,0); k = 0..n-1 in the usual FFT order (negative
// frequencies in the upper half). Stockham autosort: each row (column) is done
// by one workgroup in shared memory (radix 16 stages, then 2, 4 or 8; n = 512,
// 1024 as radix 32 x 16 / 32 x 32), several lines per workgroup at small n,
// with one field two adjacent lines per invocation (the vec4 arithmetic of two),
// twiddles from a table computed in double on the CPU. The intermediate between
// the two passes is a transient storage buffer "<name>_tmp<i>" (one per group of
// layers fitting maxStorageBufferRange, each group one dispatch). Buffers, not
// images, in and out: on CPU drivers (lavapipe) an image store costs several
// times a buffer store (the column pass writing an image cost 3-5x the row pass).
#include "engine/graph/graph.hpp"
#include "engine/vk/memory.hpp"
#include "engine/vk/pipeline.hpp"

#include <string>

namespace snell::passes {

class FftPass {
public:
  // Builds the pipelines for this n. Throws snell::Error: BadInput for n not a
  // power of two or outside 16..4096, or fields_per_element not 1 or 2;
  // Unsupported if n exceeds a device limit (maxComputeSharedMemorySize,
  // maxComputeWorkGroupInvocations, ...; named in the message).
  FftPass(const vk::Context& ctx, uint32_t n, uint32_t fields_per_element = 2);
  // Why this device cannot run an FftPass of n (a device limit, named), or ""
  // if it can. For checking a scene before any work is done.
  static std::string unsupported_reason(const vk::Context& ctx, uint32_t n, uint32_t fields_per_element);
  // Declares the passes transforming layers [0, layers) of `data` in place.
  // Returns the new version of `data` holding the result. Throws BadInput if
  // the buffer is smaller than bytes(layers), Unsupported if one layer exceeds
  // maxStorageBufferRange.
  graph::BufferHandle add(graph::Graph& g, graph::BufferHandle data, uint32_t layers, bool inverse,
                          const std::string& name = "fft") const;
  uint32_t n() const { return n_; }
  uint32_t fields_per_element() const { return fields_; }
  VkDeviceSize element_bytes() const { return 8u * fields_; }
  VkDeviceSize bytes(uint32_t layers) const { return VkDeviceSize(layers) * n_ * n_ * element_bytes(); }

private:
  const vk::Context& ctx_;
  uint32_t n_;
  uint32_t fields_;
  uint32_t lines_;          // lines (rows or columns) per workgroup
  vk::Buffer twiddles_;     // n x vec2 e^{+2 pi i m/n}; host-written once, never written by the GPU
  vk::Pipeline rows_, cols_;
};

} // namespace snell::passes
