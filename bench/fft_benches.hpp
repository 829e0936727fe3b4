#pragma once
// The two contenders of snell-bench-fft: a forward 2D C2C FFT of n x n,
// timed with SubmitTimer (median of `runs` after `warmup`).
#include "bench/submit_timer.hpp"

#include <optional>
#include <string>

namespace snell::bench {

struct BenchOptions {
  int warmup = 3;
  int runs = 20;
  bool per_pass = false;  // print each graph pass's GPU time (snell) to stderr
};

// snell's FftPass on an RGBA32F image (the pass always transforms the two complex
// fields a texel holds; one complex field costs the same).
RunTime bench_snell_fft(const vk::Context& ctx, uint32_t n, const BenchOptions& o);

struct VkfftResult {
  std::optional<RunTime> time;  // empty: VkFFT unavailable or failed
  std::string error;            // why, when empty
};
// VkFFT in place on a buffer of `fields` x n*n complex floats (numberBatches = fields).
VkfftResult bench_vkfft(const vk::Context& ctx, uint32_t n, uint32_t fields, const BenchOptions& o);
std::string vkfft_version();

} // namespace snell::bench
