#pragma once
// Runs a probe program (a small executable that loads one file and reports)
// on one file in a child process limited to mem_bytes of address space
// (RLIMIT_AS) and timeout_s of wall time, capturing its output. Under
// AddressSanitizer, which reserves terabytes of address space at start-up,
// the child's resident set is polled against mem_bytes instead. The damaged-
// EXR corpus (tests/image) and the glTF corpora (tests/gltf) use it.
#include <sys/resource.h>

#include <filesystem>
#include <string>
#include <vector>

namespace snell::test {

struct ProbeResult {
  bool exited = false;
  int exit_code = -1;
  int signal = 0;
  bool timed_out = false;
  bool over_memory = false;  // resident set over the cap (sanitized builds)
  std::string output;        // stdout and stderr, trailing newlines removed
  double seconds = 0;
  long max_rss_kb = 0;
};

ProbeResult run_probe(const std::string& probe, const std::filesystem::path& file, double timeout_s, rlim_t mem_bytes);

// run_probe on every file, `parallel` children at a time (CI has 2 cores).
std::vector<ProbeResult> run_probes(const std::string& probe, const std::vector<std::filesystem::path>& files,
                                    double timeout_s, rlim_t mem_bytes, unsigned parallel = 2);

} // namespace snell::test
