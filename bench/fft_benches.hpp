#pragma once
// The two contenders of snell-bench-fft: 2D C2C FFTs of n x n single-precision
// complex fields, timed with SubmitTimer. Each is prepared once (its buffers,
// pipelines and recorded command buffer kept alive by a Contender), then the
// contenders of one row are submitted in turn, round after round, so that a
// host whose speed drifts during the run slows them alike.
#include "bench/submit_timer.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace snell::bench {

struct BenchOptions {
  int warmup = 3;
  int runs = 20;
  bool per_pass = false;  // print each graph pass's GPU time (snell) to stderr
};

// A prepared transform: run() submits it once and times it.
class Contender {
public:
  virtual ~Contender() = default;
  virtual RunTime run() = 0;
};

// The medians of each contender's runs: `warmup` unmeasured rounds, then
// `runs` rounds of one submission each, in turn (a null contender: nullopt).
std::vector<std::optional<RunTime>> interleaved_medians(const std::vector<Contender*>& contenders, int warmup,
                                                        int runs);

// snell's FftPass on a device-local buffer of `fields` (1, 2 or 4) n x n
// complex fields: vec2 elements for 1, vec4 (two fields each) in 1 or 2 layers
// for 2 and 4; one fft.add() of all of them.
std::unique_ptr<Contender> prepare_snell_fft(const vk::Context& ctx, uint32_t n, uint32_t fields, bool inverse);
// --per-pass: each graph pass's median time in the device's true profiling mode, to stderr.
void print_snell_fft_passes(const vk::Context& ctx, uint32_t n, uint32_t fields, bool inverse, const BenchOptions& o);

struct VkfftPrepared {
  std::unique_ptr<Contender> contender;  // null: VkFFT unavailable or failed
  std::string error;                     // why, when null
};
// How VkFFT is told there are several fields: numberBatches = fields, or
// coordinateFeatures = fields. Either way the buffer holds `fields` separate
// n x n complex fields one after the other (the same layout).
enum class VkfftFields { Batches, CoordinateFeatures };
// VkFFT in place on a buffer of `fields` x n*n complex floats.
VkfftPrepared prepare_vkfft(const vk::Context& ctx, uint32_t n, uint32_t fields, bool inverse, VkfftFields how);
std::string vkfft_version();

} // namespace snell::bench
