#include "apps/demo/pass_stats.hpp"

#include <fmt/format.h>

namespace snell::demo {

void PassStats::add(const std::vector<render::PassTiming>& frame) {
  for (const auto& t : frame) {
    Entry* e = nullptr;
    for (auto& x : entries_)
      if (x.name == t.name) e = &x;
    if (!e) e = &entries_.emplace_back(Entry{t.name});
    e->gpu_ms += t.gpu_ms;
    ++e->count;
  }
  ++frames_;
}

std::string PassStats::summary() const {
  std::string s;
  double total = 0;
  for (const auto& e : entries_) {
    const double mean = e.count ? e.gpu_ms / e.count : 0;
    total += mean;
    if (per_pass_) s += fmt::format("{} {:.2f} | ", e.name, mean);
  }
  // On a CPU driver the frame records no timestamps (they are not GPU times there).
  if (!per_pass_) return "per-pass times: snell render --profile, snell-bench-frame";
  return s + fmt::format("gpu {:.2f} ms", total);
}

void PassStats::clear() {
  entries_.clear();
  frames_ = 0;
}

} // namespace snell::demo
