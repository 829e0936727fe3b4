#pragma once
// PassStats: per-pass GPU milliseconds averaged over the frames of one
// reporting interval (the demo prints them once a second).
#include "engine/render/executor.hpp"

#include <string>
#include <vector>

namespace snell::demo {

class PassStats {
public:
  void add(const std::vector<render::PassTiming>& frame);
  int frames() const { return frames_; }
  // "background 0.41 | water_waves 0.20 | ... | gpu 1.73 ms", means over the interval.
  // On CPU drivers, whose timestamps are clock reads at queue flush, a frame
  // records none: the summary then points to the tools that time passes there.
  std::string summary() const;
  void show_per_pass(bool on) { per_pass_ = on; }
  void clear();

private:
  struct Entry {
    std::string name;
    double gpu_ms = 0;
    int count = 0;
  };
  std::vector<Entry> entries_;  // first-seen order
  int frames_ = 0;
  bool per_pass_ = true;
};

} // namespace snell::demo
