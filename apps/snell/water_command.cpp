// snell water SCENE.json --time T --out FILE.exr [...]: one FFT ocean patch at
// simulation resolution, read back and written as an EXR of float channels
// height, dx, dz (m) and jacobian, plus a JSON sidecar FILE.json with the
// patch, spectrum parameters and theoretical vs measured Hs. Models sines and
// gerstner go through the water_waves pass over the same patch.
#include "apps/snell/commands.hpp"
#include "engine/core/error.hpp"
#include "engine/image/atomic_write.hpp"
#include "engine/image/exr_write.hpp"
#include "engine/render/ocean.hpp"
#include "engine/render/scene_limits.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/scene/cli_args.hpp"
#include "passes/water_waves_pass.hpp"
#include "shaders/shared/waves.h"
#include "water/amplitudes.hpp"
#include "water/gerstner.hpp"
#include "water/hs.hpp"
#include "water/ocean_reference.hpp"
#include "water/phase.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>

namespace snell::app {
namespace {

// Sines / Gerstner: the water_waves pass over water.patch_m at water.resolution,
// centred on (0, 0). Returns the surface and the theoretical Hs = 4 sqrt(sum a^2 / 2).
render::OceanSurface waves_surface(const vk::Context& ctx, render::Executor& executor, const scene::Water& w, double t,
                                   double& hs_theory, std::vector<std::string>& warnings) {
  if (w.waves.size() > SNELL_MAX_WAVES)
    bad_input("water.waves has {} entries; at most {} are supported", w.waves.size(), SNELL_MAX_WAVES);
  std::vector<water::WaveComponent> waves;
  for (const auto& s : w.waves) {  // scene compass (0 = +Z, 90 = +X) -> from +X
    auto c = water::make_wave(s.amplitude_m, s.wavelength_m, 90.0 - s.direction_deg, s.steepness);
    if (s.speed_mps > 0) c.phase_rate = s.speed_mps * c.wavenumber;
    waves.push_back(c);
  }
  const bool gerstner = w.model == scene::Water::Model::Gerstner;
  if (gerstner) {
    auto lim = water::limit_steepness(std::move(waves));
    if (!lim.warning.empty()) warnings.push_back(lim.warning);
    waves = std::move(lim.waves);
  }
  gpu::WaveSet set{};
  set.count = glm::ivec4(int(waves.size()), gerstner ? 1 : 0, 0, 0);
  double var = 0;
  for (size_t i = 0; i < waves.size(); ++i) {
    const auto& c = waves[i];
    set.waves[i].dir_k = glm::vec4(float(c.direction.x), float(c.direction.y), float(c.wavenumber), float(c.amplitude_m));
    set.waves[i].phase = glm::vec4(water::phase_f32(c.phase_rate, t), float(c.steepness), 0, 0);
    var += 0.5 * c.amplitude_m * c.amplitude_m;
  }
  hs_theory = water::hs_from_m0(var);
  vk::Buffer buf(ctx, sizeof(set), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload, "waves");
  std::memcpy(buf.mapped(), &set, sizeof(set));
  passes::WaterWavesPass pass(ctx, uint32_t(waves.size()), gerstner);
  graph::Graph g;
  const graph::ExternalState host{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED};
  auto wh = render::import_owned(g, "waves", buf, host, {});
  const auto n = uint32_t(w.resolution);
  auto surface = pass.add(g, wh, n, w.patch_m, glm::dvec2(0.0));
  return render::read_surface_images(ctx, executor, g, surface, n);
}

} // namespace

int water_command(int argc, const char* const* argv) {
  cli::Parser p("snell water",
                "Simulate one water patch at time T at simulation resolution (model fft: the FFT ocean over water.patch_m at "
                "water.resolution; sines/gerstner: the wave sum over the same square, centred on 0) and write its "
                "height, dx, dz and Jacobian as float EXR channels, plus a JSON sidecar FILE.json with the patch, "
                "spectrum parameters and theoretical vs measured Hs.");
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
  const double t = args.value("time") ? cli::parse_double(*args.value("time"), "--time", 0.0, 1e12) : 0.0;

  auto scene = scene::load_scene(*scene_path, args.all("set"));
  if (!scene.water.enabled) bad_input("{}: water.enabled is false: nothing to simulate", scene_path->c_str());
  const bool fft = scene.water.model == scene::Water::Model::Fft;

  vk::ContextOptions opts;
  opts.validate = args.has("validate");
  opts.device = args.get("device");
  vk::Context ctx(opts);
  render::check_ocean_limits(ctx, scene);  // before the spectra are built
  render::Executor executor(ctx);
  nlohmann::json j;
  std::vector<std::string> warnings;
  render::OceanSurface surface;
  if (fft) {
    render::Ocean ocean(ctx, executor, scene.water, *scene_path);
    warnings = ocean.warnings();
    surface = render::read_ocean_surface(ctx, executor, ocean, t);
    const water::Spectrum spectrum(water::spectrum_params(ocean.params()));
    j["layout"] = "row-major, row = z index, column = x index; texel (i, j) at world (x, z) = (i, j) * patch_m / resolution";
    j["loop_period_s"] = ocean.loop_period_s();
    j["hs_full_spectrum_m"] = water::hs(spectrum);
    j["hs_band_m"] = water::band_hs(spectrum, ocean.patch_m(), int(surface.n));
    // What this grid's random amplitudes make of it: the expected Hs and one draw's spread.
    double m0 = 0;
    for (double v : water::cell_variance(ocean.params())) m0 += v;
    j["hs_grid_expected_m"] = 4.0 * std::sqrt(m0);
    j["hs_sampling_rel_std"] = water::hs_sampling_rel_sd(ocean.params());
    // This run's draws at time t, by Parseval in double (the height's mean square
    // is the sum of |h~(k, t)|^2): what the GPU field must measure, to float precision.
    double ms = 0;
    for (const auto& h : water::evolve_spectrum(ocean.reference_grid(), t)) ms += std::norm(h);
    j["hs_draws_m"] = 4.0 * std::sqrt(ms);
  } else {
    double hs_theory = 0;
    surface = waves_surface(ctx, executor, scene.water, t, hs_theory, warnings);
    j["layout"] = "row-major, row = z index, column = x index; texel (i, j) centre at world (x, z) = "
                  "((i, j) + 0.5) * patch_m / resolution - patch_m / 2";
    j["hs_waves_m"] = hs_theory;  // 4 sqrt(sum a^2 / 2)
  }
  for (auto& w : warnings) fmt::print(stderr, "warning: {}\n", w);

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
  j["scene"] = scene_path->c_str();
  j["device"] = ctx.device_name();
  j["time_s"] = t;
  j["patch_m"] = surface.patch_m;
  j["resolution"] = n;
  j["texel_m"] = surface.patch_m / n;
  j["water"] = scene::scene_to_json(scene)["water"];
  j["hs_measured_m"] = measured_hs;
  j["mean_height_m"] = mean;
  j["min_jacobian"] = jmin;
  auto sidecar = out;
  sidecar.replace_extension(".json");
  image::write_text_atomically(sidecar, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  fmt::print("{}: {} {}x{} patch {} m at t = {} s on {} -> {} (Hs measured {:.3f} m, theory {:.3f} m)\n",
             scene_path->c_str(), scene::to_string(scene.water.model), n, n, surface.patch_m, t, ctx.device_name(),
             out.string(), measured_hs, fft ? j["hs_band_m"].get<double>() : j["hs_waves_m"].get<double>());
  if (opts.validate && ctx.validation_message_count() > 0) {
    fmt::print(stderr, "snell water: {} validation message(s)\n", ctx.validation_message_count());
    return 3;
  }
  return 0;
}

} // namespace snell::app
