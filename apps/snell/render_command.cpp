// snell render SCENE.json --out DIR [...]: headless frame capture.
#include "apps/snell/commands.hpp"
#include "engine/core/error.hpp"
#include "engine/core/median.hpp"
#include "engine/core/process_stats.hpp"
#include "engine/image/atomic_write.hpp"
#include "engine/image/exr_write.hpp"
#include "engine/image/png_write.hpp"
#include "engine/image/tonemap.hpp"
#include "engine/render/renderer.hpp"
#include "engine/scene/cli_args.hpp"
#include "engine/scene/motion.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

namespace snell::app {
namespace {

std::string queue_name(graph::QueueType q) { return graph::to_string(q); }

} // namespace

int render_command(int argc, const char* const* argv) {
  cli::Parser p("snell render", "Render a scene headless and write linear EXR, sRGB PNG and per-pass timings.");
  p.positional("scene", "scene file (JSON)")
      .flag("out", "DIR", "output directory (created if missing)")
      .flag("size", "WxH", "override render.width/render.height")
      .flag("frames", "N", "number of frames to render (default 1), 1/60 s apart")
      .flag("time", "SECONDS", "simulation time of the first frame (default 0)")
      .flag("set", "key.path=value", "override a scene field (JSON value or bare string)", true)
      .flag("device", "NAME|INDEX", "Vulkan device to use (default: best GPU, else lavapipe)")
      .flag("validate", "", "enable the Khronos validation layer with synchronization validation; exit 3 on any message")
      .flag("dump-graph", "", "also write graph.dot and graph.json (the compiled render graph)")
      .flag("frame-log", "FILE", "write one JSON line per frame: frame, frame_ms, rss_kib, vulkan_objects "
                                 "(the soak run, scripts/soak.sh)")
      .flag("profile", "", "per-pass times that are true on this device: one submission per pass timed by the wall "
                           "clock on CPU drivers (lavapipe), timestamps on GPUs; passes.json says which");
  auto args = p.parse_or_exit(argc, argv);
  auto scene_path = args.positional("scene");
  if (!scene_path) bad_input("snell render: missing SCENE.json (see --help)");
  if (!args.value("out")) bad_input("snell render: --out DIR is required (see --help)");
  const std::filesystem::path out_dir = *args.value("out");

  auto overrides = args.all("set");
  if (auto size = args.value("size")) {
    auto s = cli::parse_size(*size);
    overrides.push_back(fmt::format("render.width={}", s.width));
    overrides.push_back(fmt::format("render.height={}", s.height));
  }
  const int frames = args.value("frames") ? cli::parse_int(*args.value("frames"), "--frames", 1, 100000) : 1;
  const double t0 = args.value("time") ? cli::parse_double(*args.value("time"), "--time", 0.0, 1e12) : 0.0;

  auto scene = scene::load_scene(*scene_path, overrides);
  if (scene.techniques.refraction == scene::Techniques::Refraction::Reference) {
    for (const char* f : {"validate", "device", "dump-graph", "profile", "frame-log"})
      if (args.has(f)) fmt::print(stderr, "warning: snell render: --{} has no effect with techniques.refraction = reference "
                                          "(the CPU tracer uses no device and no render graph)\n", f);
    return render_reference(scene::scene_at(scene, t0), out_dir, frames);  // moving objects where they are at --time
  }
  vk::ContextOptions opts;
  opts.validate = args.has("validate");
  opts.device = args.get("device");
  vk::Context ctx(opts);
  render::Renderer renderer(ctx, scene);
  const auto timing = args.has("profile") ? render::profiling_mode_for(ctx) : render::whole_frame_mode_for(ctx);
  for (auto& w : renderer.warnings()) fmt::print(stderr, "warning: {}\n", w);

  std::filesystem::create_directories(out_dir);
  std::ofstream frame_log;
  if (auto f = args.value("frame-log")) {
    frame_log.open(*f);
    if (!frame_log) bad_input("snell render: --frame-log {}: cannot open for writing", *f);
  }
  std::map<std::string, std::vector<double>> gpu, cpu;
  std::vector<std::string> order;
  std::vector<double> frame_ms;
  render::FrameCapture last;
  for (int i = 0; i < frames; ++i) {
    last = renderer.capture(t0 + i / 60.0, timing);
    const auto stem = out_dir / fmt::format("frame-{:04d}", i);
    image::write_exr_rgba(stem.string() + ".exr", last.radiance);
    image::write_png_srgb8(stem.string() + ".png", last.radiance.width, last.radiance.height,
                           image::tonemap_to_srgb8(last.radiance, float(scene.render.exposure)));
    frame_ms.push_back(last.frame_ms);
    if (frame_log.is_open())
      frame_log << nlohmann::json{{"frame", i}, {"frame_ms", last.frame_ms}, {"rss_kib", resident_kib()},
                                  {"vulkan_objects", vk::live_objects().load()}}
                       .dump()
                << "\n" << std::flush;
    for (auto& pt : last.passes) {
      if (!gpu.count(pt.name)) order.push_back(pt.name);
      gpu[pt.name].push_back(pt.gpu_ms);
      cpu[pt.name].push_back(pt.cpu_ms);
    }
  }

  nlohmann::json pj;
  pj["device"] = ctx.device_name();
  pj["frames"] = frames;
  pj["frame_ms"] = median(frame_ms);
  pj["timing"] = render::to_string(timing);
  pj["passes"] = nlohmann::json::array();
  for (auto& pt : last.passes)
    pj["passes"].push_back({{"name", pt.name},
                            {"queue", queue_name(pt.queue)},
                            {"gpu_ms", timing == render::PassTimingMode::None ? nlohmann::json(nullptr)
                                                                               : nlohmann::json(median(gpu[pt.name]))},
                            {"cpu_ms", median(cpu[pt.name])}});
  pj["culled"] = last.culled;
  if (!renderer.cube_faces().empty()) pj["cube_faces"] = renderer.cube_faces();
  if (scene.water.enabled)
    pj["water_grid"] = {{"visible", last.grid_visible}, {"on_screen_fraction", last.grid_on_screen}};
  image::write_text_atomically(out_dir / "passes.json", pj.dump(2) + "\n");
  if (args.has("dump-graph")) {
    image::write_text_atomically(out_dir / "graph.dot", last.dot);
    image::write_text_atomically(out_dir / "graph.json", last.graph_json.dump(2) + "\n");
  }
  fmt::print("{}: {} frame(s) {}x{} on {} -> {} (median frame {:.2f} ms; culled: {})\n", scene_path->c_str(), frames,
             scene.render.width, scene.render.height, ctx.device_name(), out_dir.string(), median(frame_ms),
             last.culled.empty() ? "none" : fmt::format("{}", fmt::join(last.culled, ", ")));
  if (opts.validate && ctx.validation_message_count() > 0) {
    fmt::print(stderr, "snell render: {} validation message(s)\n", ctx.validation_message_count());
    return 3;
  }
  return 0;
}

} // namespace snell::app
