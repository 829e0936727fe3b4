// snell-bench-ocean: per-stage time of the FFT ocean (ocean_spectrum,
// ocean_fft_rows, ocean_fft_cols, ocean_combine, ocean_combine_copy) for N = 128 .. 1024, with the
// wall-clock of the whole submission beside it. Medians over --runs frames.
#include "engine/core/error.hpp"
#include "engine/core/median.hpp"
#include "engine/core/guarded_main.hpp"
#include "engine/image/atomic_write.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/frame_submit.hpp"
#include "engine/render/ocean.hpp"
#include "engine/scene/cli_args.hpp"
#include "water/ocean_reference.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace {

using namespace snell;

const char* kStages[] = {"ocean_spectrum", "ocean_fft_rows", "ocean_fft_cols", "ocean_combine", "ocean_combine_copy"};

nlohmann::json bench_size(const vk::Context& ctx, uint32_t n, int warmup, int runs, render::PassTimingMode mode) {
  water::OceanParams p;
  p.resolution = int(n);
  p.patch_m = 256;
  render::Executor executor(ctx);
  render::Ocean ocean(ctx, executor, p, "snell-bench-ocean");
  std::map<std::string, std::vector<double>> gpu;
  std::vector<double> wall, total;
  for (int i = 0; i < warmup + runs; ++i) {
    graph::Graph g;
    auto surface = ocean.add(g, 0.5 * i);
    // A sink that keeps the chain alive without adding work (what water_surface reads).
    auto sink = g.add_pass("sink", graph::QueueType::Compute);
    sink.read(surface.displacement, graph::Access::SampledCompute);
    sink.read(surface.normal, graph::Access::SampledCompute);
    sink.side_effect();
    auto compiled = g.compile();
    // The whole frame's ocean work in one submission (wall clock), then per
    // stage in the profiling mode that is true on this device.
    const auto whole = render::submit_frame(ctx, executor, g, compiled, render::whole_frame_mode_for(ctx));
    const auto staged = render::submit_frame(ctx, executor, g, compiled, mode);
    if (i < warmup) continue;
    wall.push_back(whole.frame_ms);
    double sum = 0;
    for (auto& t : staged.passes) {
      gpu[t.name].push_back(t.gpu_ms);
      sum += t.gpu_ms;
    }
    total.push_back(sum);
  }
  nlohmann::json row{{"n", n}, {"wall_ms", median(wall)}, {"gpu_total_ms", median(total)},
                     {"height_rel_rms", render::height_rel_rms(ctx, executor, ocean, 123.25)}};
  for (auto s : kStages) row[std::string(s) + "_ms"] = median(gpu[s]);
  return row;
}

int run(int argc, char** argv) {
  cli::Parser parser("snell-bench-ocean",
                     "Per-stage time of the FFT ocean at each N in the profiling mode that is true on the device "
                     "(one submission per stage timed by the wall clock on CPU drivers such as lavapipe, timestamp "
                     "queries on GPUs), and the wall-clock from submit to fence of the whole frame's ocean work in one "
                     "submission; medians over --runs frames after --warmup; and the relative RMS error of the GPU "
                     "height against the double-precision CPU reference.");
  parser.flag("sizes", "LIST", "comma-separated powers of two (default 128,256,512,1024)")
      .flag("runs", "N", "measured frames per size (default 15)")
      .flag("warmup", "N", "unmeasured frames first (default 3)")
      .flag("json", "FILE", "also write the rows as JSON to FILE")
      .flag("device", "NAME|INDEX", "Vulkan device (default: best)");
  auto args = parser.parse_or_exit(argc, argv);
  std::vector<uint32_t> sizes;
  std::stringstream ss(args.get("sizes", "128,256,512,1024"));
  for (std::string item; std::getline(ss, item, ',');) sizes.push_back(uint32_t(cli::parse_int(item, "--sizes", 16, 4096)));
  const int runs = args.value("runs") ? cli::parse_int(*args.value("runs"), "--runs", 1, 100000) : 15;
  const int warmup = args.value("warmup") ? cli::parse_int(*args.value("warmup"), "--warmup", 0, 100000) : 3;
  vk::ContextOptions co;
  co.device = args.get("device");
  vk::Context ctx(co);
  fmt::print("device: {}   stage timing: {}   median of {} frames after {} warm-up\n", ctx.device_name(),
             render::to_string(render::profiling_mode_for(ctx)), runs, warmup);
  fmt::print("{:>5} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12} {:>10} {:>15}\n", "n", "spectrum_ms", "fft_rows_ms",
             "fft_cols_ms", "combine_ms", "copy_ms", "stages_ms", "wall_ms", "height_rel_rms");
  nlohmann::json rows = nlohmann::json::array();
  for (uint32_t n : sizes) {
    auto r = bench_size(ctx, n, warmup, runs, render::profiling_mode_for(ctx));
    fmt::print("{:>5} {:>12.3f} {:>12.3f} {:>12.3f} {:>12.3f} {:>12.3f} {:>12.3f} {:>10.3f} {:>15.2e}\n", n,
               r["ocean_spectrum_ms"].get<double>(), r["ocean_fft_rows_ms"].get<double>(),
               r["ocean_fft_cols_ms"].get<double>(), r["ocean_combine_ms"].get<double>(),
               r["ocean_combine_copy_ms"].get<double>(),
               r["gpu_total_ms"].get<double>(), r["wall_ms"].get<double>(), r["height_rel_rms"].get<double>());
    std::fflush(stdout);
    rows.push_back(r);
  }
  if (auto f = args.value("json")) image::write_text_atomically(*f, rows.dump(2) + "\n");
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  return snell::guarded_main("snell-bench-ocean", [&] { return run(argc, argv); });
}
