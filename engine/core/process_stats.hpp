#pragma once
// This process's resident set, for the soak run's frame log.
#include <cstdint>
#include <fstream>
#include <unistd.h>

namespace snell {

// Resident set size in KiB from /proc/self/statm (0 where it cannot be read).
inline int64_t resident_kib() {
  std::ifstream f("/proc/self/statm");
  int64_t size = 0, resident = 0;
  if (!(f >> size >> resident)) return 0;
  return resident * int64_t(sysconf(_SC_PAGESIZE)) / 1024;
}

} // namespace snell
