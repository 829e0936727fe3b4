#pragma once
// FFTW (Debian libfftw3-dev, single precision, one thread), the CPU peer of
// snell-bench-fft: the same inverse 2D C2C transform of `fields` n x n complex
// fields, planned with FFTW_MEASURE, timed by the wall clock. Bench only.
#include "bench/submit_timer.hpp"

#include <optional>
#include <string>

namespace snell::bench {

struct FftwResult {
  std::optional<RunTime> time;  // empty when FFTW is not built in
  std::string error;
};
FftwResult bench_fftw(uint32_t n, uint32_t fields, bool inverse, int warmup, int runs);
std::string fftw_version();

} // namespace snell::bench
