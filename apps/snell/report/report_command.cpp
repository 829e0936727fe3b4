// snell report --out DIR [--families LIST] [--quick] [--device ...]: every
// family's error against its run time (report.hpp), written as report.json,
// report.md and one plot per family; progress on stderr.
#include "apps/snell/commands.hpp"
#include "apps/snell/report/report.hpp"
#include "apps/snell/report/report_output.hpp"
#include "apps/snell/report/report_pareto.hpp"
#include "engine/core/error.hpp"
#include "engine/image/atomic_write.hpp"
#include "engine/scene/cli_args.hpp"

#include <chrono>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

namespace snell::app {
namespace report {

const std::vector<Family>& families() {
  static const std::vector<Family> all = {
      {"fft", "the FFT ocean: N from 64 to 1024 x 1 to 4 cascades", fft_family},
      {"grid", "the projected grid's density: water.grid_spacing_px 2 to 32", grid_family},
      {"fresnel", "Schlick, Cg (fitted) and exact Fresnel for n = 1.333, 1.5, 2.42 and Schlick for five metals",
       fresnel_family},
      {"environment", "the reflections' map at equal memory: cube, sphere, dual-paraboloid, lat-long",
       environment_family},
      {"refraction", "glass: single and double refraction on the GPU against the reference tracer", refraction_family},
      {"screen-refraction", "glass looking through to the objects behind it: 1 to 8 steps along each ray, or none",
       screen_refraction_family},
      {"planar-reflection", "the water's planar reflection at 1/4, 1/2 and full resolution", planar_reflection_family},
      {"cube-maps", "a mirror ball's dynamic cube map: resolution x update policy, and the environment alone",
       cube_map_family},
      {"huge-time", "stiff: the FFT ocean at t = 1 s to 1e12 s", huge_time_family},
      {"wind", "extreme: the FFT ocean at 0.5 to 40 m/s of wind", wind_family},
      {"depth", "extreme: the FFT ocean (TMA) in 0.1 m to 10 km of water", depth_family},
      {"phase-time", "stiff: the FFT ocean's frame at t = 1e3 to 1e9 s against the frame at t mod T", phase_time_family},
      {"gerstner-query", "stiff: the Gerstner height query, fixed point and Newton, as the steepness goes to 1",
       gerstner_query_family},
      {"optics-edges", "stiff: the shaders' Fresnel and refraction at grazing, the critical angle and an index of 1 + 1e-6",
       optics_edges_family},
      {"ripples", "stiff: the ripple solver's time step from 1/4 to 20 x the explicit limit, ADI against leapfrog",
       ripples_family},
  };
  return all;
}

} // namespace report

int report_command(int argc, const char* const* argv) {
  std::string names;
  for (const auto& f : report::families()) names += (names.empty() ? "" : ", ") + f.name;
  cli::Parser p("snell report",
                "Measure each approximation's error against its run time on this device and write report.json, "
                "report.md and one PNG plot per family (error against ms, log-log, the Pareto front marked, the "
                "default setting ringed). Families: " + names + ".");
  p.flag("out", "DIR", "output directory (created if missing)")
      .flag("families", "LIST", "comma-separated families to run (default: all)")
      .flag("quick", "", "the small subset CI runs: small images, fewer settings (well under a minute on lavapipe)")
      .flag("device", "NAME|INDEX", "Vulkan device to use (default: best GPU, else lavapipe)")
      .flag("validate", "", "enable the Khronos validation layer with synchronization validation; exit 3 on any message");
  auto args = p.parse_or_exit(argc, argv);
  if (!args.value("out")) bad_input("snell report: --out DIR is required (see --help)");
  const std::filesystem::path out = *args.value("out");

  std::vector<const report::Family*> chosen;
  if (auto list = args.value("families")) {
    std::stringstream ss(*list);
    for (std::string name; std::getline(ss, name, ',');) {
      const report::Family* found = nullptr;
      for (const auto& f : report::families())
        if (f.name == name) found = &f;
      if (!found) bad_input("snell report: --families {}: unknown family '{}'; known: {}", *list, name, names);
      chosen.push_back(found);
    }
    if (chosen.empty()) bad_input("snell report: --families is empty; known: {}", names);
  } else {
    for (const auto& f : report::families()) chosen.push_back(&f);
  }

  vk::ContextOptions opts;
  opts.validate = args.has("validate");
  opts.device = args.get("device");
  vk::Context ctx(opts);
  std::filesystem::create_directories(out);
  const auto start = std::chrono::steady_clock::now();
  report::Context rc{ctx, args.has("quick"), [&](const std::string& line) {
                       const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                       fmt::print(stderr, "[{:6.1f} s] {}\n", s, line);
                     }};
  // A throwaway frame first: the driver's first pipelines and allocations
  // would otherwise land on whichever setting is measured first.
  rc.progress("warming up: two frames of the default scene");
  report::measure(ctx, report::bundled_scene("default", {"render.width=320", "render.height=180"}), 2);
  report::Report r;
  r.device = ctx.device_name();
  r.quick = rc.quick;
  r.families = chosen;
  for (const report::Family* f : chosen) {
    std::vector<report::Row> rows;
    try {
      rows = f->run(rc);
    } catch (const Error& e) {
      // A family whose inputs are missing (the shared assets) is skipped and said so; the others still run.
      if (e.kind() != ErrorKind::BadInput) throw;
      fmt::print(stderr, "warning: snell report: family {} skipped: {}\n", f->name, e.what());
      r.skipped.push_back({f->name, e.what()});
      continue;
    }
    report::mark_pareto(rows);
    rc.progress(fmt::format("{}: {} settings; plotting", f->name, rows.size()));
    report::plot_family(out, *f, rows);
    r.rows.insert(r.rows.end(), rows.begin(), rows.end());
  }
  image::write_text_atomically(out / "report.json", report::to_json(r).dump(2) + "\n");
  image::write_text_atomically(out / "report.md", report::to_markdown(r));
  fmt::print("snell report: {} families, {} rows on {} -> {}\n", chosen.size(), r.rows.size(), r.device, out.string());
  if (opts.validate && ctx.validation_message_count() > 0) {
    fmt::print(stderr, "snell report: {} validation message(s)\n", ctx.validation_message_count());
    return 3;
  }
  return 0;
}

} // namespace snell::app
