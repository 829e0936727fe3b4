// snell-bench-fft: 2D C2C FFTs, snell's FftPass vs VkFFT on the same device and
// FFTW on the CPU (one thread), same run; the headline is the ocean's
// per-cascade frame transform (inverse, 4 complex fields), with 1 and 2 fields beside it.
#include "bench/fft_benches.hpp"
#include "bench/fftw_bench.hpp"
#include "engine/core/error.hpp"
#include "engine/core/guarded_main.hpp"
#include "engine/image/atomic_write.hpp"
#include "engine/scene/cli_args.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <optional>
#include <sstream>
#include <vector>

namespace {

// Median wall-clock (or GPU) ms of a result, or JSON null / "null".
// (GPU times are < 0 where the device has no real timestamps.)
std::string cell(const std::optional<snell::bench::RunTime>& t, bool gpu) {
  if (!t || (gpu && t->gpu_ms < 0)) return "null";
  return fmt::format("{:.3f}", gpu ? t->gpu_ms : t->wall_ms);
}
nlohmann::json num(const std::optional<snell::bench::RunTime>& t, bool gpu) {
  if (!t || (gpu && t->gpu_ms < 0)) return nullptr;
  return gpu ? t->gpu_ms : t->wall_ms;
}

int run(int argc, char** argv) {
  snell::cli::Parser parser(
      "snell-bench-fft",
      "2D complex-to-complex FFTs, snell's FftPass (compute shaders in the render graph) vs VkFFT on the same device "
      "and FFTW (single precision, one thread) on the CPU. Headline (snell_ms, vkfft_ms, ratio): the transform one "
      "frame of the FFT ocean needs per cascade, an INVERSE transform of 4 separate n x n single-precision complex "
      "fields in one buffer (snell: 2 layers of vec4 elements; VkFFT: numberBatches = 4 and coordinateFeatures = 4 "
      "are both timed, the faster counts). Beside it: 2 fields (snell: 1 layer of vec4) and 1 field (snell: vec2 "
      "elements) against VkFFT numberBatches, and FFTW on the 4 fields. GPU times are the median over --runs "
      "submissions after --warmup, snell's and VkFFT's taken in turn (one submission each a round, so that a host "
      "whose speed drifts slows both alike): wall-clock from vkQueueSubmit2 to the fence, and the GPU timestamp "
      "interval; "
      "FFTW's the median wall clock of fftwf_execute.");
  parser.flag("sizes", "LIST", "comma-separated powers of two (default 64,128,256,512,1024,2048)")
      .flag("runs", "N", "measured submissions per size and library (default 20)")
      .flag("warmup", "N", "unmeasured submissions first (default 3)")
      .flag("json", "FILE",
            "also write [{n, snell_ms, vkfft_ms, ratio, snell_gpu_ms, vkfft_gpu_ms, vkfft_mode, snell_2f_ms, "
            "vkfft_2f_ms, ratio_2f, snell_1f_ms, vkfft_1f_ms, ratio_1f, fftw_ms, ratio_fftw}] to FILE "
            "(headline = 4-field frame transform; ratios = snell / peer)")
      .flag("device", "NAME", "device index or name substring (default: best)")
      .flag("validate", "", "enable the validation layers (slow; for debugging)")
      .flag("per-pass", "", "print the GPU time of each snell graph pass (last run) to stderr");
  auto args = parser.parse_or_exit(argc, argv);
  std::vector<uint32_t> sizes;
  {
    std::stringstream ss(args.get("sizes", "64,128,256,512,1024,2048"));
    for (std::string item; std::getline(ss, item, ',');)
      sizes.push_back(uint32_t(snell::cli::parse_int(item, "--sizes", 1, 1 << 20)));
  }
  snell::bench::BenchOptions o;
  o.runs = snell::cli::parse_int(args.get("runs", "20"), "--runs", 1, 100000);
  o.warmup = snell::cli::parse_int(args.get("warmup", "3"), "--warmup", 0, 100000);
  o.per_pass = args.has("per-pass");

  snell::vk::ContextOptions co;
  co.validate = args.has("validate");
  co.device = args.get("device");
  snell::vk::Context ctx(co);
  using snell::bench::VkfftFields;
  struct VkfftResult {
    std::optional<snell::bench::RunTime> time;  // empty: VkFFT unavailable or failed
    std::string error;                          // why, when empty
  };
  fmt::print("device: {}   VkFFT {}   FFTW {} (1 thread)   median of {} runs after {} warm-up\n", ctx.device_name(),
             snell::bench::vkfft_version(), snell::bench::fftw_version(), o.runs, o.warmup);
  fmt::print("inverse 2D C2C, n x n single-precision complex fields, wall-clock medians in ms\n");
  fmt::print("{:>5} | {:>9} {:>9} {:>6} {:>6} | {:>9} {:>9} {:>6} | {:>9} {:>9} {:>6} | {:>9} {:>6}\n", "n",
             "snell_4f", "vkfft_4f", "ratio", "vkmode", "snell_2f", "vkfft_2f", "ratio", "snell_1f", "vkfft_1f",
             "ratio", "fftw_4f", "ratio");
  nlohmann::json out = nlohmann::json::array();
  std::vector<std::string> notes;
  auto ratio = [](double a, const std::optional<snell::bench::RunTime>& b) {
    return b ? nlohmann::json(a / b->wall_ms) : nlohmann::json(nullptr);
  };
  auto ratio_cell = [](double a, const std::optional<snell::bench::RunTime>& b) {
    return b ? fmt::format("{:.3f}", a / b->wall_ms) : std::string("null");
  };
  for (uint32_t n : sizes) {
    // Each row's contenders take turns, one submission each a round (three
    // groups by field count, so that at most one group's buffers are alive).
    fmt::print(stderr, "n = {}: snell and VkFFT in turn (4, 2, 1 fields), FFTW\n", n);
    std::optional<snell::bench::RunTime> s4, s2, s1;
    VkfftResult vb, vc, v1, v2;
    const auto group = [&](uint32_t fields, const std::vector<std::pair<VkfftFields, VkfftResult*>>& peers,
                           std::optional<snell::bench::RunTime>& ours) {
      auto snell_fft = snell::bench::prepare_snell_fft(ctx, n, fields, true);
      std::vector<snell::bench::VkfftPrepared> prepared;
      std::vector<snell::bench::Contender*> turn{snell_fft.get()};
      for (const auto& [how, result] : peers) {
        prepared.push_back(snell::bench::prepare_vkfft(ctx, n, fields, true, how));
        turn.push_back(prepared.back().contender.get());
      }
      const auto medians = snell::bench::interleaved_medians(turn, o.warmup, o.runs);
      ours = medians[0];
      for (size_t i = 0; i < peers.size(); ++i) *peers[i].second = {medians[i + 1], prepared[i].error};
      if (o.per_pass) snell::bench::print_snell_fft_passes(ctx, n, fields, true, o);
    };
    group(4, {{VkfftFields::Batches, &vb}, {VkfftFields::CoordinateFeatures, &vc}}, s4);
    group(2, {{VkfftFields::Batches, &v2}}, s2);
    group(1, {{VkfftFields::Batches, &v1}}, s1);
    auto fw = snell::bench::bench_fftw(n, 4, true, o.warmup, o.runs);
    // The faster of VkFFT's two ways of doing 4 fields is the one we compare with.
    const bool use_c = vc.time && (!vb.time || vc.time->wall_ms < vb.time->wall_ms);
    const auto& v = use_c ? vc : vb;
    const auto& alt = use_c ? vb : vc;
    const std::string mode = use_c ? "coordinateFeatures" : "numberBatches";
    nlohmann::json row = {{"n", n},
                          {"snell_ms", s4->wall_ms},
                          {"vkfft_ms", num(v.time, false)},
                          {"ratio", ratio(s4->wall_ms, v.time)},
                          {"snell_gpu_ms", num(s4, true)},
                          {"vkfft_gpu_ms", num(v.time, true)},
                          {"vkfft_mode", v.time ? nlohmann::json(mode) : nlohmann::json(nullptr)},
                          {"vkfft_4f_other_mode_ms", num(alt.time, false)},
                          {"snell_2f_ms", s2->wall_ms},
                          {"vkfft_2f_ms", num(v2.time, false)},
                          {"ratio_2f", ratio(s2->wall_ms, v2.time)},
                          {"snell_1f_ms", s1->wall_ms},
                          {"vkfft_1f_ms", num(v1.time, false)},
                          {"ratio_1f", ratio(s1->wall_ms, v1.time)},
                          {"fftw_ms", num(fw.time, false)},
                          {"ratio_fftw", ratio(s4->wall_ms, fw.time)}};
    if (!v.time) {
      row["vkfft_error"] = v.error;
      notes.push_back(fmt::format("n={}: VkFFT: {}", n, v.error));
    }
    if (!fw.time) notes.push_back(fmt::format("n={}: FFTW: {}", n, fw.error));
    fmt::print("{:>5} | {:>9.3f} {:>9} {:>6} {:>6} | {:>9.3f} {:>9} {:>6} | {:>9.3f} {:>9} {:>6} | {:>9} {:>6}\n", n,
               s4->wall_ms, cell(v.time, false), ratio_cell(s4->wall_ms, v.time), v.time ? (use_c ? "coord" : "batch") : "-",
               s2->wall_ms, cell(v2.time, false), ratio_cell(s2->wall_ms, v2.time), s1->wall_ms, cell(v1.time, false),
               ratio_cell(s1->wall_ms, v1.time), cell(fw.time, false), ratio_cell(s4->wall_ms, fw.time));
    std::fflush(stdout);
    out.push_back(row);
  }
  fmt::print("ratio = snell / peer (< 1: snell faster). vkmode: VkFFT's faster 4-field layout (batch = numberBatches,\n"
             "coord = coordinateFeatures). fftw_4f: FFTW on the CPU, one thread, the same 4 fields.\n");
  for (auto& note : notes) fmt::print("{}\n", note);
  if (auto file = args.value("json")) snell::image::write_text_atomically(*file, out.dump(2) + "\n");
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  return snell::guarded_main("snell-bench-fft", [&] { return run(argc, argv); });
}
