// snell-bench-fft: forward 2D C2C FFT, snell's FftPass vs VkFFT, same device, same run.
#include "bench/fft_benches.hpp"
#include "engine/core/error.hpp"
#include "engine/scene/cli_args.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

namespace {

int to_int(const std::string& flag, const std::string& s, int lo, int hi) {
  size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || v < lo || v > hi) snell::bad_input("--{}: '{}' is not an integer in {}..{}", flag, s, lo, hi);
  return v;
}

int run(int argc, char** argv) {
  snell::cli::Parser parser("snell-bench-fft",
                            "Forward 2D complex-to-complex FFT of one n x n complex field: snell's FftPass (compute "
                            "shaders in the render graph) vs VkFFT on the same device. Reports the median over --runs "
                            "submissions after --warmup: wall-clock from vkQueueSubmit2 to the fence, and the GPU "
                            "timestamp interval. snell's FftPass transforms the two complex fields of an RGBA32F texel "
                            "together; the time for one field is the same.");
  parser.flag("sizes", "LIST", "comma-separated powers of two (default 128,256,512,1024)")
      .flag("runs", "N", "measured submissions per size and library (default 20)")
      .flag("warmup", "N", "unmeasured submissions first (default 3)")
      .flag("json", "FILE", "also write [{n, snell_ms, vkfft_ms, ratio, snell_gpu_ms, vkfft_gpu_ms, vkfft_2fields_ms}] to FILE")
      .flag("device", "NAME", "device index or name substring (default: best)")
      .flag("validate", "", "enable the validation layers (slow; for debugging)")
      .flag("per-pass", "", "print the GPU time of each snell graph pass (last run) to stderr");
  auto args = parser.parse_or_exit(argc, argv);
  std::vector<uint32_t> sizes;
  {
    std::stringstream ss(args.get("sizes", "128,256,512,1024"));
    for (std::string item; std::getline(ss, item, ',');) sizes.push_back(uint32_t(to_int("sizes", item, 1, 1 << 20)));
  }
  snell::bench::BenchOptions o;
  o.runs = to_int("runs", args.get("runs", "20"), 1, 100000);
  o.warmup = to_int("warmup", args.get("warmup", "3"), 0, 100000);
  o.per_pass = args.has("per-pass");

  snell::vk::ContextOptions co;
  co.validate = args.has("validate");
  co.device = args.get("device");
  snell::vk::Context ctx(co);
  fmt::print("device: {}   VkFFT {}   median of {} runs after {} warm-up\n", ctx.device_name(),
             snell::bench::vkfft_version(), o.runs, o.warmup);
  fmt::print("{:>5} {:>10} {:>10} {:>8} {:>13} {:>13} {:>14}\n", "n", "snell_ms", "vkfft_ms", "ratio", "snell_gpu_ms",
             "vkfft_gpu_ms", "vkfft_2f_ms");
  nlohmann::json out = nlohmann::json::array();
  std::vector<std::string> notes;
  auto cell = [](const std::optional<snell::bench::RunTime>& t, bool gpu) {
    return t ? fmt::format("{:.3f}", gpu ? t->gpu_ms : t->wall_ms) : std::string("null");
  };
  auto num = [](const std::optional<snell::bench::RunTime>& t, bool gpu) -> nlohmann::json {
    if (!t) return nullptr;
    return gpu ? t->gpu_ms : t->wall_ms;
  };
  for (uint32_t n : sizes) {
    auto s = snell::bench::bench_snell_fft(ctx, n, o);
    auto v = snell::bench::bench_vkfft(ctx, n, 1, o);
    auto v2 = snell::bench::bench_vkfft(ctx, n, 2, o);
    nlohmann::json row = {{"n", n},
                          {"snell_ms", s.wall_ms},
                          {"vkfft_ms", num(v.time, false)},
                          {"ratio", v.time ? nlohmann::json(s.wall_ms / v.time->wall_ms) : nlohmann::json(nullptr)},
                          {"snell_gpu_ms", s.gpu_ms},
                          {"vkfft_gpu_ms", num(v.time, true)},
                          {"vkfft_2fields_ms", num(v2.time, false)}};
    if (!v.time) {
      row["vkfft_error"] = v.error;
      notes.push_back(fmt::format("n={}: VkFFT: {}", n, v.error));
    }
    fmt::print("{:>5} {:>10.3f} {:>10} {:>8} {:>13.3f} {:>13} {:>14}\n", n, s.wall_ms, cell(v.time, false),
               v.time ? fmt::format("{:.3f}", s.wall_ms / v.time->wall_ms) : std::string("null"), s.gpu_ms,
               cell(v.time, true), cell(v2.time, false));
    std::fflush(stdout);
    out.push_back(row);
  }
  fmt::print("snell transforms both complex fields of an RGBA32F texel in one go; vkfft_2f_ms is VkFFT on two\n"
             "fields (numberBatches = 2), the same work.\n");
  for (auto& note : notes) fmt::print("{}\n", note);
  if (auto file = args.value("json")) {
    std::ofstream f(*file);
    if (!f) snell::bad_input("--json: cannot write '{}'", *file);
    f << out.dump(2) << "\n";
    if (!f) snell::bad_input("--json: write to '{}' failed", *file);
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const snell::Error& e) {
    std::fprintf(stderr, "snell-bench-fft: %s\n", e.what());
    return e.exit_code();
  }
}
