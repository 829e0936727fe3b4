#include "bench/fftw_bench.hpp"
#include "engine/core/median.hpp"

#include <chrono>
#include <vector>

#ifdef SNELL_HAVE_FFTW
#include <fftw3.h>
#endif

namespace snell::bench {

#ifdef SNELL_HAVE_FFTW
namespace {
struct Plan {
  fftwf_plan p = nullptr;
  ~Plan() {
    if (p) fftwf_destroy_plan(p);
  }
};
struct Data {
  fftwf_complex* d;
  explicit Data(size_t n) : d(fftwf_alloc_complex(n)) {}
  ~Data() { fftwf_free(d); }
};
} // namespace

FftwResult bench_fftw(uint32_t n, uint32_t fields, bool inverse, int warmup, int runs) {
  const size_t per = size_t(n) * n;
  Data data(per * fields);
  const int dims[2] = {int(n), int(n)};
  Plan plan;
  plan.p = fftwf_plan_many_dft(2, dims, int(fields), data.d, nullptr, 1, int(per), data.d, nullptr, 1, int(per),
                               inverse ? FFTW_BACKWARD : FFTW_FORWARD, FFTW_MEASURE);
  if (!plan.p) return {std::nullopt, "fftwf_plan_many_dft failed"};
  // FFTW_MEASURE overwrote the data while planning; zeros, as for the GPU libraries.
  for (size_t i = 0; i < per * fields; ++i) data.d[i][0] = data.d[i][1] = 0.0f;
  std::vector<double> wall;
  for (int i = 0; i < warmup + runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fftwf_execute(plan.p);
    const auto t1 = std::chrono::steady_clock::now();
    if (i >= warmup) wall.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  const double ms = median(wall);
  return {RunTime{ms, ms}, ""};
}

std::string fftw_version() { return fftwf_version; }
#else
FftwResult bench_fftw(uint32_t, uint32_t, bool, int, int) { return {std::nullopt, "built without FFTW"}; }
std::string fftw_version() { return "none"; }
#endif

} // namespace snell::bench
