// Every file in openexr-images/damaged/ (fuzzed / broken EXRs) is loaded with
// read_envmap by the exr_probe helper in a child process limited to 2 GiB of
// address space (RLIMIT_AS) and 10 s wall time. Under AddressSanitizer, which
// reserves terabytes of address space at start-up, the child's resident set
// is polled against the same 2 GiB instead. Each child must exit
// normally, printing "ok WxH ..." (exit 0) or "error: <message naming the
// file>" (exit 2): a crash, hang, abort or stray exception fails the file.
#include "engine/image/exr_write.hpp"
#include "test_assets.hpp"
#include "tests/support/probe_process.hpp"

#include <fstream>
#include <random>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {
using snell::test::ProbeResult;
using snell::test::run_probe;

// Checks one probe result; returns "" when fine, else what is wrong.
std::string judge(const fs::path& file, const ProbeResult& r) {
  if (r.timed_out) return "timed out";
  if (r.over_memory) return "resident set over the memory cap";
  if (!r.exited) return "killed by signal " + std::to_string(r.signal) + " (" + strsignal(r.signal) + ")";
  if (r.exit_code == 0) return r.output.rfind("ok ", 0) == 0 ? "" : "exit 0 without 'ok': " + r.output;
  if (r.exit_code != 2) return "exit code " + std::to_string(r.exit_code) + ": " + r.output;
  if (r.output.rfind("error: ", 0) != 0) return "exit 2 without 'error: ': " + r.output;
  if (r.output.size() <= 7) return "empty error message";
  if (r.output.find(file.string()) == std::string::npos) return "error message does not name the file: " + r.output;
  return "";
}

constexpr double kTimeout = 10.0;
constexpr rlim_t kMem = rlim_t(2) << 30;

} // namespace

TEST(ExrDamaged, EveryFileLoadsOrFailsCleanly) {
  const fs::path dir = snell::image::test::assets_dir() / "openexr-images" / "damaged";
  SNELL_REQUIRE_ASSET_DIR(dir);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 100u) << "expected 170+ files in " << dir;

  // Two children at a time (the machine has 2 cores).
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<ProbeResult> results = snell::test::run_probes(SNELL_EXR_PROBE, files, kTimeout, kMem);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  size_t loaded = 0, errors = 0, slowest = 0, biggest = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string bad = judge(files[i], results[i]);
    EXPECT_EQ(bad, "") << files[i].filename().string();
    (results[i].exit_code == 0 ? loaded : errors)++;
    if (results[i].seconds > results[slowest].seconds) slowest = i;
    if (results[i].max_rss_kb > results[biggest].max_rss_kb) biggest = i;
  }
  std::printf("damaged corpus: %zu files, %zu loaded, %zu errors, %.2f s total (2 at a time)\n", files.size(), loaded,
              errors, total);
  std::printf("slowest: %s %.3f s\npeak memory: %s %.1f MiB max RSS\n", files[slowest].filename().c_str(),
              results[slowest].seconds, files[biggest].filename().c_str(), results[biggest].max_rss_kb / 1024.0);
}

TEST(ExrDamaged, SharedEnvMapsLoadInTheProbe) {
  const fs::path dir = snell::image::test::assets_dir() / "openexr-images" / "env";
  SNELL_REQUIRE_ASSET_DIR(dir);
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".exr") continue;
    const ProbeResult r = run_probe(SNELL_EXR_PROBE, e.path(), kTimeout, kMem);
    EXPECT_EQ(judge(e.path(), r), "");
    EXPECT_EQ(r.exit_code, 0) << e.path() << ": " << r.output;
    ++n;
  }
  EXPECT_GE(n, 4u);
}

TEST(ExrDamaged, ProbeHarnessDetectsFailures) {
  // The harness itself must be able to fail: a missing file is an error
  // naming the file, and a child that hangs is reported as timed out.
  const fs::path missing = fs::temp_directory_path() / "snell_missing_probe_input.exr";
  const ProbeResult r = run_probe(SNELL_EXR_PROBE, missing, kTimeout, kMem);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(judge(missing, r), "");
  EXPECT_NE(judge(fs::path("other_name.exr"), r), "");
  ProbeResult hung;
  hung.timed_out = true;
  EXPECT_EQ(judge(missing, hung), "timed out");
}

TEST(ExrDamaged, RandomByteFlipsOfValidFilesFailCleanly) {
  // 120 mutants (1-8 bytes overwritten, mostly in the header and offset
  // table) of a written scan-line EXR and, when present, of a shared tiled
  // mip-mapped env map; each must load or fail cleanly like the corpus.
  snell::image::test::TempDir tmp;
  std::vector<std::pair<std::string, std::string>> sources; // name, bytes
  {
    snell::image::FloatImage im(64, 32, 4);
    for (size_t i = 0; i < im.data.size(); ++i) im.data[i] = float(i % 97) * 0.01f;
    const fs::path p = tmp.path / "src.exr";
    snell::image::write_exr_rgba(p, im);
    std::ifstream in(p, std::ios::binary);
    sources.emplace_back("scanline", std::string(std::istreambuf_iterator<char>(in), {}));
  }
  const fs::path env = snell::image::test::assets_dir() / "openexr-images" / "env" / "WavyLinesCube.exr";
  if (fs::exists(env)) {
    std::ifstream in(env, std::ios::binary);
    sources.emplace_back("tiled", std::string(std::istreambuf_iterator<char>(in), {}));
  }
  std::mt19937 rng(11);
  std::vector<fs::path> files;
  for (int i = 0; i < 120; ++i) {
    std::string bytes = sources[size_t(i) % sources.size()].second;
    const size_t hot = std::min<size_t>(bytes.size(), 2048);
    const int flips = 1 + int(rng() % 8);
    for (int k = 0; k < flips; ++k) {
      const size_t at = (rng() % 4 != 0) ? rng() % hot : rng() % bytes.size();
      bytes[at] = char(rng() % 256);
    }
    files.push_back(tmp.path / ("mutant_" + std::to_string(i) + "_" + sources[size_t(i) % sources.size()].first));
    std::ofstream(files.back(), std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  }
  const std::vector<ProbeResult> results = snell::test::run_probes(SNELL_EXR_PROBE, files, kTimeout, kMem);
  size_t loaded = 0;
  double slowest = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    EXPECT_EQ(judge(files[i], results[i]), "") << files[i].filename().string();
    loaded += results[i].exit_code == 0;
    slowest = std::max(slowest, results[i].seconds);
  }
  std::printf("mutants: %zu files, %zu loaded, slowest %.3f s\n", files.size(), loaded, slowest);
}
