// snell water SCENE.json --time T --out FILE.exr [...]: one FFT ocean patch at
// simulation resolution, read back and written as an EXR of float channels
// height, dx, dz (m) and jacobian, plus a JSON sidecar FILE.json with the
// patch, spectrum parameters and theoretical vs measured Hs.
#include "apps/snell/commands.hpp"
#include "engine/core/error.hpp"
#include "engine/image/exr_write.hpp"
#include "engine/render/ocean.hpp"
#include "engine/scene/cli_args.hpp"
#include "water/hs.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

namespace snell::app {
namespace {

double parse_time(const std::string& s) {
  double t = 0;
  try { size_t used; t = std::stod(s, &used); if (used != s.size()) throw 1; } catch (...) {
    bad_input("--time: '{}' is not a number", s);
  }
  if (!std::isfinite(t) || t < 0) bad_input("--time: {} must be finite and >= 0", s);
  return t;
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  auto tmp = file;
  tmp += ".tmp";
  {
    std::ofstream o(tmp, std::ios::binary);
    o << text;
    if (!o) bad_input("cannot write {}", file.string());
  }
  std::filesystem::rename(tmp, file);
}

} // namespace

int water_command(int argc, const char* const* argv) {
  cli::Parser p("snell water",
                "Simulate one FFT ocean patch (water.model fft) at time T and write its height, dx, dz and Jacobian "
                "as float EXR channels, plus a JSON sidecar with theoretical and measured Hs.");
  p.positional("scene", "scene file (JSON)")
      .flag("out", "FILE.exr", "output EXR (the sidecar is FILE.json)")
      .flag("time", "SECONDS", "simulation time (default 0)")
      .flag("set", "key.path=value", "override a scene field (JSON value or bare string)", true)
      .flag("device", "NAME|INDEX", "Vulkan device to use (default: best GPU, else lavapipe)")
      .flag("validate", "", "enable the Khronos validation layer with synchronization validation; exit 3 on any message");
  auto args = p.parse_or_exit(argc, argv);
  auto scene_path = args.positional("scene");
  if (!scene_path) bad_input("snell water: missing SCENE.json (see --help)");
  if (!args.value("out")) bad_input("snell water: --out FILE.exr is required (see --help)");
  const std::filesystem::path out = *args.value("out");
  if (out.extension() != ".exr") bad_input("--out: '{}' must end in .exr", out.string());
  const double t = args.value("time") ? parse_time(*args.value("time")) : 0.0;

  auto scene = scene::load_scene(*scene_path, args.all("set"));
  if (!scene.water.enabled) bad_input("{}: water.enabled is false: nothing to simulate", scene_path->c_str());
  if (scene.water.model != scene::Water::Model::Fft)
    bad_input("{}: water.model is '{}': snell water simulates model 'fft' only", scene_path->c_str(),
              scene::to_string(scene.water.model));

  vk::ContextOptions opts;
  opts.validate = args.has("validate");
  opts.device = args.get("device");
  vk::Context ctx(opts);
  render::Executor executor(ctx);
  render::Ocean ocean(ctx, executor, scene.water, *scene_path);
  for (auto& w : ocean.warnings()) fmt::print(stderr, "warning: {}\n", w);
  auto surface = render::read_ocean_surface(ctx, executor, ocean, t);

  const uint32_t n = surface.n;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  image::write_exr_channels(out, n, n,
                            {{"height", surface.height.data()}, {"dx", surface.dx.data()},
                             {"dz", surface.dz.data()}, {"jacobian", surface.jacobian.data()}});

  double mean = 0, sq = 0, jmin = 1e30;
  for (size_t i = 0; i < surface.height.size(); ++i) {
    mean += surface.height[i];
    jmin = std::min(jmin, double(surface.jacobian[i]));
  }
  mean /= double(surface.height.size());
  for (float h : surface.height) sq += (h - mean) * (h - mean);
  const double measured_hs = 4.0 * std::sqrt(sq / double(surface.height.size()));
  const water::Spectrum spectrum(water::spectrum_params(ocean.params()));

  nlohmann::json j;
  j["scene"] = scene_path->c_str();
  j["device"] = ctx.device_name();
  j["time_s"] = t;
  j["patch_m"] = ocean.patch_m();
  j["resolution"] = n;
  j["texel_m"] = ocean.patch_m() / n;
  j["layout"] = "row-major, row = z index, column = x index; texel (i, j) at world (x, z) = (i, j) * patch_m / resolution";
  j["loop_period_s"] = ocean.loop_period_s();
  j["water"] = scene::scene_to_json(scene)["water"];
  j["hs_full_spectrum_m"] = water::hs(spectrum);
  j["hs_band_m"] = water::band_hs(spectrum, ocean.patch_m(), int(n));
  j["hs_measured_m"] = measured_hs;
  j["mean_height_m"] = mean;
  j["min_jacobian"] = jmin;
  auto sidecar = out;
  sidecar.replace_extension(".json");
  write_text(sidecar, j.dump(2) + "\n");
  fmt::print("{}: {}x{} patch {} m at t = {} s on {} -> {} (Hs measured {:.3f} m, band {:.3f} m, full {:.3f} m)\n",
             scene_path->c_str(), n, n, ocean.patch_m(), t, ctx.device_name(), out.string(), measured_hs,
             j["hs_band_m"].get<double>(), j["hs_full_spectrum_m"].get<double>());
  if (opts.validate && ctx.validation_message_count() > 0) {
    fmt::print(stderr, "snell water: {} validation message(s)\n", ctx.validation_message_count());
    return 3;
  }
  return 0;
}

} // namespace snell::app
