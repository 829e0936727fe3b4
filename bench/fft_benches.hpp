#pragma once
// The two contenders of snell-bench-fft: 2D C2C FFTs of n x n single-precision
// complex fields, timed with SubmitTimer (median of `runs` after `warmup`).
#include "bench/submit_timer.hpp"

#include <optional>
#include <string>

namespace snell::bench {

struct BenchOptions {
  int warmup = 3;
  int runs = 20;
  bool per_pass = false;  // print each graph pass's GPU time (snell) to stderr
};

// snell's FftPass on a device-local buffer of `fields` (1, 2 or 4) n x n
// complex fields: vec2 elements for 1, vec4 (two fields each) in 1 or 2 layers
// for 2 and 4; one fft.add() of all of them.
RunTime bench_snell_fft(const vk::Context& ctx, uint32_t n, uint32_t fields, bool inverse, const BenchOptions& o);

struct VkfftResult {
  std::optional<RunTime> time;  // empty: VkFFT unavailable or failed
  std::string error;            // why, when empty
};
// How VkFFT is told there are several fields: numberBatches = fields, or
// coordinateFeatures = fields. Either way the buffer holds `fields` separate
// n x n complex fields one after the other (the same layout).
enum class VkfftFields { Batches, CoordinateFeatures };
// VkFFT in place on a buffer of `fields` x n*n complex floats.
VkfftResult bench_vkfft(const vk::Context& ctx, uint32_t n, uint32_t fields, bool inverse, VkfftFields how,
                        const BenchOptions& o);
std::string vkfft_version();

} // namespace snell::bench
