#include "bench/fft_benches.hpp"
#include "engine/core/median.hpp"

namespace snell::bench {

std::vector<std::optional<RunTime>> interleaved_medians(const std::vector<Contender*>& contenders, int warmup,
                                                        int runs) {
  const size_t k = contenders.size();
  std::vector<std::vector<double>> wall(k), gpu(k);
  for (int round = 0; round < warmup + runs; ++round)
    for (size_t i = 0; i < k; ++i) {
      if (!contenders[i]) continue;
      const RunTime r = contenders[i]->run();
      if (round < warmup) continue;
      wall[i].push_back(r.wall_ms);
      gpu[i].push_back(r.gpu_ms);
    }
  std::vector<std::optional<RunTime>> out(k);
  for (size_t i = 0; i < k; ++i)
    if (contenders[i]) out[i] = RunTime{median(wall[i]), gpu[i].front() >= 0 ? median(gpu[i]) : -1.0};
  return out;
}

} // namespace snell::bench
