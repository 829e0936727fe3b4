// snell-bench-frame: per-pass GPU time of every bundled scene (or those given)
// at several sizes, each pass as a ratio to the fill-rate floor pass and each
// frame as a ratio to the floor frame, measured in the same run.
#include "bench/frame_compare.hpp"
#include "bench/frame_floor.hpp"
#include "engine/core/error.hpp"
#include "engine/core/guarded_main.hpp"
#include "engine/core/median.hpp"
#include "engine/image/atomic_write.hpp"
#include "engine/render/renderer.hpp"
#include "engine/scene/cli_args.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace {

using namespace snell;
namespace fs = std::filesystem;

constexpr VkFormat kDisplayFormat = VK_FORMAT_B8G8R8A8_SRGB;

struct Options {
  int warmup = 2, frames = 8;
  render::PassTimingMode mode{};
  std::vector<std::string> overrides;  // --set, applied to every scene
};

std::vector<fs::path> bundled_scenes() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(SNELL_SOURCE_DIR "/scenes"))
    if (e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

nlohmann::json row(const std::string& scene, const cli::Size& s, const std::string& pass, double ms, double floor,
                   render::PassTimingMode mode) {
  return {{"scene", scene}, {"width", s.width}, {"height", s.height}, {"pass", pass}, {"ms", ms},
          {"floor_ratio", floor > 0 ? ms / floor : 0.0}, {"timing", pass == "frame" || pass == "display_frame" ? "frame-wall-clock" : render::to_string(mode)}};
}

// Rows for one scene at one size: each pass (median over the frames, in the
// profiling mode) and the frame (median wall clock of a normal submission).
nlohmann::json bench_scene(const vk::Context& ctx, const fs::path& path, const cli::Size& size,
                           const bench::FloorTimes& floor, const Options& o) {
  std::vector<std::string> set = o.overrides;
  set.push_back(fmt::format("render.width={}", size.width));
  set.push_back(fmt::format("render.height={}", size.height));
  auto scene = scene::load_scene(path, set);
  render::Renderer r(ctx, scene, kDisplayFormat);
  // A variant (--set) is named with its overrides, so --compare never matches it with the plain scene.
  const std::string name =
      path.stem().string() + (o.overrides.empty() ? "" : fmt::format("[{}]", fmt::join(o.overrides, ",")));
  // The demo's frame: tonemapped into an 8-bit sRGB display image (the format
  // the demo's swapchain prefers) instead of captured.
  vk::ImageSpec display_spec{kDisplayFormat, uint32_t(size.width), uint32_t(size.height)};
  display_spec.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  vk::Image display(ctx, display_spec, "bench display");
  const render::DisplayTarget target{display.get(), display_spec,
                                     {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0, VK_IMAGE_LAYOUT_UNDEFINED},
                                     {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
                                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}};
  std::vector<double> display_ms;
  std::map<std::string, std::vector<double>> pass_ms;
  std::vector<std::string> order;
  std::vector<double> frame_ms;
  for (int i = 0; i < o.warmup + o.frames; ++i) {
    // Each of the four submissions at its own time, 1/240 s apart, so that
    // what steps with time (water.ripples) steps in each, the profiled ones too.
    const double t = 1.0 + i / 60.0;
    fmt::print(stderr, "\r  {} {}x{} frame {}/{}   ", name, size.width, size.height, i + 1, o.warmup + o.frames);
    auto whole = r.capture(t, render::whole_frame_mode_for(ctx));
    auto prof = r.capture(t + 1.0 / 240, o.mode);
    auto shown = r.display_frame(t + 2.0 / 240, target, render::whole_frame_mode_for(ctx));
    auto shown_prof = r.display_frame(t + 3.0 / 240, target, o.mode);
    if (i < o.warmup) continue;
    frame_ms.push_back(whole.frame_ms);
    display_ms.push_back(shown.frame_ms);
    for (const auto& p : shown_prof.passes)
      if (p.name == "tonemap") pass_ms["tonemap"].push_back(p.gpu_ms);
    for (const auto& p : prof.passes) {
      if (!pass_ms.count(p.name)) order.push_back(p.name);
      pass_ms[p.name].push_back(p.gpu_ms);
    }
  }
  fmt::print(stderr, "\n");
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& p : order) rows.push_back(row(name, size, p, median(pass_ms[p]), floor.pass_ms, o.mode));
  rows.push_back(row(name, size, "tonemap", median(pass_ms["tonemap"]), floor.pass_ms, o.mode));
  rows.push_back(row(name, size, "frame", median(frame_ms), floor.frame_ms, o.mode));
  rows.push_back(row(name, size, "display_frame", median(display_ms), floor.frame_ms, o.mode));
  return rows;
}

void print_table(const nlohmann::json& rows) {
  fmt::print("{:<16} {:>10} {:<18} {:>10} {:>8}\n", "scene", "size", "pass", "ms", "x floor");
  for (const auto& r : rows)
    fmt::print("{:<16} {:>10} {:<18} {:>10.2f} {:>8.2f}\n", r["scene"].get<std::string>(),
               fmt::format("{}x{}", r["width"].get<int>(), r["height"].get<int>()), r["pass"].get<std::string>(),
               r["ms"].get<double>(), r["floor_ratio"].get<double>());
}

// How each scene's frame cost grows with the pixel count: the exponent of
// ms ~ pixels^e between the smallest and largest size (1 = in proportion).
nlohmann::json scaling(const nlohmann::json& rows) {
  std::map<std::string, std::vector<std::pair<double, double>>> by_scene;
  for (const auto& r : rows)
    if (r["pass"] == "frame")
      by_scene[r["scene"]].push_back({double(r["width"].get<int>()) * r["height"].get<int>(), r["ms"].get<double>()});
  nlohmann::json out = nlohmann::json::array();
  for (auto& [scene, pts] : by_scene) {
    std::sort(pts.begin(), pts.end());
    if (pts.size() < 2 || pts.front().first == pts.back().first) continue;
    const double e = std::log(pts.back().second / pts.front().second) / std::log(pts.back().first / pts.front().first);
    nlohmann::json per_mpix = nlohmann::json::array();
    for (auto& [px, ms] : pts) per_mpix.push_back({{"pixels", px}, {"ms_per_mpix", ms / (px * 1e-6)}});
    out.push_back({{"scene", scene}, {"pixel_exponent", e}, {"points", per_mpix}});
  }
  return out;
}

int run(int argc, char** argv) {
  cli::Parser p("snell-bench-frame",
                "Per-pass GPU time of each scene at each size, every pass as a ratio to a fill-rate floor pass "
                "(fullscreen, 64 dependent FMAs per pixel, RGBA16F) and every frame as a ratio to the floor frame "
                "(six floor passes), all measured in the same run. Pass times use the profiling mode that is true "
                "on the device (one submission per pass timed by the wall clock on CPU drivers, timestamps on "
                "GPUs); frame times are the wall clock of one normal submission. Medians over --frames.");
  p.repeated_positional("scenes", "scene files (default: every scenes/*.json of the source tree)")
      .flag("sizes", "LIST", "comma-separated WxH (default 320x180,640x360,1280x720,1920x1080)")
      .flag("frames", "N", "measured frames per scene and size (default 8)")
      .flag("warmup", "N", "unmeasured frames first (default 2)")
      .flag("json", "FILE", "also write the rows as JSON")
      .flag("compare", "OLD.json", "print the rows whose floor ratio grew by more than --threshold; exit 1 if any")
      .flag("threshold", "PERCENT", "regression threshold for --compare (default 10)")
      .flag("device", "NAME|INDEX", "Vulkan device (default: best)")
      .flag("set", "KEY=VALUE", "override a field of every scene (a variant, named scene[KEY=VALUE,...] in the rows)",
            true);
  auto args = p.parse_or_exit(argc, argv);
  Options o;
  if (auto v = args.value("frames")) o.frames = cli::parse_int(*v, "--frames", 1, 100000);
  if (auto v = args.value("warmup")) o.warmup = cli::parse_int(*v, "--warmup", 0, 100000);
  o.overrides = args.all("set");
  const double threshold = args.value("threshold") ? cli::parse_double(*args.value("threshold"), "--threshold", 0, 1e6) / 100 : 0.1;
  std::vector<cli::Size> sizes;
  std::stringstream ss(args.get("sizes", "320x180,640x360,1280x720,1920x1080"));
  for (std::string item; std::getline(ss, item, ',');) sizes.push_back(cli::parse_size(item, "--sizes"));
  std::vector<fs::path> scenes;
  for (const auto& s : args.positionals()) scenes.emplace_back(s);
  if (scenes.empty()) scenes = bundled_scenes();
  // A --set that does not fit a scene (a bad value, an entry it lacks) fails
  // here, naming that scene, before anything is measured. The floor pass has
  // no scene: the overrides are the scenes' only.
  for (const auto& s : scenes) scene::load_scene(s, o.overrides);
  nlohmann::json old;
  if (auto f = args.value("compare")) {
    std::ifstream in(*f);
    if (!in) bad_input("snell-bench-frame: --compare {}: cannot open", *f);
    try {
      old = nlohmann::json::parse(in).at("rows");
    } catch (const std::exception& e) {
      bad_input("snell-bench-frame: --compare {}: not a snell-bench-frame JSON file ({})", *f, e.what());
    }
  }

  vk::ContextOptions co;
  co.device = args.get("device");
  vk::Context ctx(co);
  o.mode = render::profiling_mode_for(ctx);
  fmt::print("device: {}   pass timing: {}   median of {} frames after {} warm-up\n", ctx.device_name(),
             render::to_string(o.mode), o.frames, o.warmup);
  nlohmann::json rows = nlohmann::json::array(), skipped = nlohmann::json::array();
  for (const auto& size : sizes) {
    fmt::print(stderr, "floor {}x{}\n", size.width, size.height);
    const auto floor = bench::time_floor(ctx, size.width, size.height, o.mode, o.warmup, o.frames);
    const cli::Size sz = size;
    rows.push_back(row("floor", sz, "floor", floor.pass_ms, floor.pass_ms, o.mode));
    rows.push_back(row("floor", sz, "frame", floor.frame_ms, floor.frame_ms, o.mode));
    for (const auto& s : scenes) {
      try {
        for (auto& r : bench_scene(ctx, s, size, floor, o)) rows.push_back(r);
      } catch (const Error& e) {
        if (e.exit_code() != 2) throw;
        fmt::print(stderr, "  skipped {}: {}\n", s.string(), e.what());
        skipped.push_back({{"scene", s.stem().string()}, {"width", size.width}, {"height", size.height}, {"why", e.what()}});
      }
    }
  }
  print_table(rows);
  const auto growth = scaling(rows);
  fmt::print("\nframe cost against pixel count (ms ~ pixels^e, smallest to largest size):\n");
  for (const auto& g : growth) fmt::print("  {:<16} e = {:.2f}\n", g["scene"].get<std::string>(), g["pixel_exponent"].get<double>());
  if (auto f = args.value("json")) {
    nlohmann::json doc{{"device", ctx.device_name()}, {"timing", render::to_string(o.mode)}, {"frames", o.frames},
                       {"rows", rows}, {"scaling", growth}, {"skipped", skipped}};
    image::write_text_atomically(*f, doc.dump(2) + "\n");
  }
  if (!old.is_null()) {
    auto reg = bench::find_regressions(old, rows, threshold);
    fmt::print("\n--compare: {} row(s) slower by more than {:.0f}% (floor ratio)\n", reg.size(), threshold * 100);
    for (const auto& r : reg) fmt::print("  {}: {:.2f} -> {:.2f} x floor\n", r.key, r.old_ratio, r.new_ratio);
    if (!reg.empty()) return 1;
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  return snell::guarded_main("snell-bench-frame", [&] { return run(argc, argv); });
}
