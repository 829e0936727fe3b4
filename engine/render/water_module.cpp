#include "engine/render/water_module.hpp"
#include "engine/core/error.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/ocean_cascades.hpp"
#include "engine/render/scene_fresnel.hpp"
#include "passes/water_grid_pass.hpp"
#include "passes/water_surface_pass.hpp"
#include "passes/water_waves_pass.hpp"
#include "shaders/shared/waves.h"
#include "water/gerstner.hpp"
#include "water/grid_mesh.hpp"
#include "water/phase.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace snell::render {
namespace {

constexpr uint32_t kSurfaceResolution = 512;  // sines / Gerstner surface images

double snap(double v, double step) { return std::floor(v / step) * step; }

} // namespace

std::vector<water::WaveComponent> scene_waves(const scene::Water& w) {
  std::vector<water::WaveComponent> out;
  for (const auto& s : w.waves) {
    auto c = water::make_wave(s.amplitude_m, s.wavelength_m, 90.0 - s.direction_deg, s.steepness);
    if (s.speed_mps > 0) c.phase_rate = -s.speed_mps * c.wavenumber;  // travels along D (see make_wave)
    out.push_back(c);
  }
  return out;
}

WaterModule::WaterModule(const vk::Context& ctx, Executor& executor, const scene::Scene& scene_,
                         VkSampleCountFlagBits samples, std::vector<std::string>& warnings, bool reflection,
                         bool refraction, bool cube_faces, bool mirror_views)
    : ctx_(ctx), gerstner_(scene_.water.model == scene::Water::Model::Gerstner),
      grid_spacing_px_(scene_.water.grid_spacing_px) {
  const bool fft = scene_.water.model == scene::Water::Model::Fft;
  if (fft) setup_ocean(executor, scene_);
  else setup_waves(scene_, warnings);
  uint32_t cascades = fft ? uint32_t(oceans_.size()) : 1u;
  const uint32_t tile_mask = fft ? (1u << cascades) - 1u : 0u;  // the FFT patches tile; the ripples fade
  if (Ripples::needed(scene_)) {
    const auto& r = scene_.water.ripples;
    ripples_ = std::make_unique<Ripples>(ctx, ripple_params(scene_.water), r.time_step_s, r.warmup_s,
                                         water::kMinHeightBound_m);
    ++cascades;
    volume_.up_m += water::kMinHeightBound_m, volume_.down_m += water::kMinHeightBound_m;
  }
  grid_pass_ = std::make_unique<passes::WaterGridPass>(ctx, cascades, tile_mask);
  const passes::FresnelChoice fresnel = scene_fresnel(scene_.techniques);
  // Foam needs a surface that can fold: the FFT ocean with choppiness, or Gerstner waves.
  const bool foam = scene_.water.foam_enabled && ((fft && scene_.water.choppiness > 0) || gerstner_);
  surface_pass_ = std::make_unique<passes::WaterSurfacePass>(
      ctx, cascades, tile_mask, fresnel, uint32_t(scene_.environment.parameterization), samples,
      passes::WaterComposite{reflection, float(scene_.water.reflection_ripple), refraction,
                             float(scene_.water.refraction_ripple), foam, scene_.environment.fog_density > 0});
  passes::WaterComposite env_only;  // cube faces and mirrors' views reflect the environment only, without fog
  env_only.foam = foam;
  const auto param = uint32_t(scene_.environment.parameterization);
  if (cube_faces)
    face_surface_pass_ = std::make_unique<passes::WaterSurfacePass>(ctx, cascades, tile_mask, fresnel, param,
                                                                    VK_SAMPLE_COUNT_1_BIT, env_only);
  if (mirror_views)
    mirror_surface_pass_ = std::make_unique<passes::WaterSurfacePass>(ctx, cascades, tile_mask, fresnel, param,
                                                                      VK_SAMPLE_COUNT_1_BIT, env_only, true);
  grid_ = make_grid_mesh(uint32_t(scene_.render.width), uint32_t(scene_.render.height));
}

WaterModule::GridMesh WaterModule::make_grid_mesh(uint32_t width, uint32_t height) const {
  GridMesh m;
  m.dims = water::grid_dims_for_viewport(width, height, grid_spacing_px_);
  const auto indices = water::grid_triangle_indices(m.dims);
  m.index_count = uint32_t(indices.size());
  m.indices = vk::Buffer(ctx_, indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                         vk::MemoryUse::Upload, fmt::format("water_grid_indices {}x{}", m.dims.x, m.dims.y));
  std::memcpy(m.indices.mapped(), indices.data(), indices.size() * sizeof(uint32_t));
  return m;
}

WaterModule::~WaterModule() = default;

void WaterModule::setup_waves(const scene::Scene& scene_, std::vector<std::string>& warnings_) {
  if (scene_.water.waves.size() > SNELL_MAX_WAVES)
    bad_input("{}: water.waves has {} entries; at most {} are supported", scene_.source.string(),
              scene_.water.waves.size(), SNELL_MAX_WAVES);
  waves_ = vk::Buffer(ctx_, sizeof(gpu::WaveSet), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload, "waves");
  const bool gerstner = scene_.water.model == scene::Water::Model::Gerstner;
  waves_pass_ = std::make_unique<passes::WaterWavesPass>(ctx_, uint32_t(scene_.water.waves.size()), gerstner);
  waves_cpu_ = scene_waves(scene_.water);
  if (gerstner) {
    auto lim = water::limit_steepness(waves_cpu_);
    if (!lim.warning.empty()) warnings_.push_back(lim.warning);
    waves_cpu_ = lim.waves;
  }
  // Displacement bounds of the wave set, for the projected grid's range.
  double amp = 0, horizontal = 0;
  for (auto& w : waves_cpu_) {
    amp += std::abs(w.amplitude_m);
    if (gerstner) horizontal += std::abs(w.steepness * w.amplitude_m);
  }
  volume_ = {scene_.water.height_m, amp, amp, horizontal};
  double lambda_min = 1e9;
  for (auto& w : scene_.water.waves) lambda_min = std::min(lambda_min, w.wavelength_m);
  if (scene_.water.waves.empty()) lambda_min = 1.0;
  // At least 4 texels per shortest wavelength, at most 2 km across.
  surface_size_m_ = std::clamp(kSurfaceResolution * lambda_min / 4.0, 16.0, 2000.0);
}

void WaterModule::setup_ocean(Executor& executor_, const scene::Scene& scene_) {
  const std::string origin = scene_.source.string();
  // The first Ocean validates the scene's water fields and names them in errors.
  auto base = ocean_params(scene_.water);
  double variance = 0;
  for (const auto& c : plan_cascades(base, scene_.water.cascades)) {
    oceans_.push_back(std::make_unique<Ocean>(ctx_, executor_, c.params, origin, c.band));
    for (const auto& h : oceans_.back()->reference_grid().h0) variance += 2.0 * std::norm(h);
  }
  // Bounds for the projected grid: 4.5 standard deviations of the summed
  // height (a Gaussian field over ~1e5 samples stays inside), times the
  // choppiness horizontally.
  const double bound = 4.5 * std::sqrt(variance);
  volume_ = {scene_.water.height_m, bound, bound, bound * std::abs(scene_.water.choppiness)};
}

void WaterModule::update_waves(double t) {
  gpu::WaveSet set{};
  const auto& waves = waves_cpu_;
  set.count = glm::ivec4(int(waves.size()), gerstner_ ? 1 : 0, 0, 0);
  for (size_t i = 0; i < waves.size(); ++i) {
    const auto& w = waves[i];
    set.waves[i].dir_k = glm::vec4(float(w.direction.x), float(w.direction.y), float(w.wavenumber), float(w.amplitude_m));
    set.waves[i].phase = glm::vec4(water::phase_f32(w.phase_rate, t), float(w.steepness), 0, 0);
  }
  std::memcpy(waves_.mapped(), &set, sizeof(set));
}


std::vector<passes::SurfaceImages> WaterModule::add_surfaces(graph::Graph& g, const scene::Camera& camera, double t,
                                                             FrameLayout& layout) {
  std::vector<passes::SurfaceImages> surfaces;
  if (!oceans_.empty()) {
    for (const auto& o : oceans_) surfaces.push_back(o->add(g, t));
  } else {
    const glm::dvec2 cam_xz(camera.position.x, camera.position.z);
    const double texel = surface_size_m_ / kSurfaceResolution;
    const glm::dvec2 centre{snap(cam_xz.x, texel), snap(cam_xz.y, texel)};
    update_waves(t);
    const auto waves = import_owned(g, "waves", waves_, kHostWritten, {});
    surfaces.push_back(waves_pass_->add(g, waves, kSurfaceResolution, surface_size_m_, centre));
  }
  if (ripples_)
    surfaces.push_back(ripples_->add(g, t, {camera.position.x, camera.position.z}, ripple_sources_));
  for (const auto& s : surfaces) layout.cascades.push_back({s.size_m, s.centre, s.tiles});
  return surfaces;
}

void WaterModule::set_ripple_sources(Ripples::Sources sources, double height_bound_m) {
  if (!ripples_) fail(ErrorKind::Internal, "water: set_ripple_sources on a module without ripples");
  const double grow = height_bound_m - ripples_->height_bound();
  volume_.up_m += grow, volume_.down_m += grow;
  ripples_->set_height_bound(height_bound_m);
  ripple_sources_ = std::move(sources);
}

WaterModule::Output WaterModule::draw(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& vin,
                                      View& view, const std::vector<passes::SurfaceImages>& surfaces,
                                      const GridMesh& mesh, const passes::WaterSurfacePass& pass,
                                      const std::function<std::pair<graph::ImageHandle, graph::ImageHandle>()>& targets,
                                      const std::function<passes::WaterViews()>& views,
                                      const std::optional<glm::dmat4>& grid_view_proj) {
  Output out;
  const auto& cam = view.camera;
  const glm::dmat4 vp = grid_view_proj.value_or(cam.view_proj);
  const auto grid = water::build_projected_grid(vp, cam.position, volume_);
  view.grid = water::to_gpu(grid, volume_, cam.position, mesh.dims);
  out.drawn = grid.visible;
  out.grid_on_screen = grid.visible ? water::on_screen_fraction(grid, vp, volume_.height_m, 64) : 0.0;
  if (!grid.visible) return out;  // nothing is declared when the frustum misses the water volume
  const auto indices = import_owned(g, "water_grid_indices", mesh.indices, kHostWritten, {});
  const passes::WaterSurfacePass::Grid drawn{grid_pass_->add(g, in, vin, surfaces, mesh.dims), indices,
                                             mesh.index_count};
  const passes::WaterViews seen = views ? views() : passes::WaterViews{};
  const auto [target, depth] = targets();
  const auto water = pass.add(g, in, vin, surfaces, drawn, target, depth, seen);
  out.hdr = water.hdr, out.depth = water.depth;
  return out;
}

WaterModule::Output WaterModule::add(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& vin,
                                     View& view, const std::vector<passes::SurfaceImages>& surfaces,
                                     const std::function<std::pair<graph::ImageHandle, graph::ImageHandle>()>& targets,
                                     const std::function<passes::WaterViews()>& views) {
  return draw(g, in, vin, view, surfaces, grid_, *surface_pass_, targets, views);
}

WaterModule::Output WaterModule::add_face(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& vin,
                                          View& view, const std::vector<passes::SurfaceImages>& surfaces,
                                          graph::ImageHandle target, graph::ImageHandle depth) {
  if (!face_surface_pass_) fail(ErrorKind::Internal, "water: add_face on a module built without cube faces");
  auto it = std::find_if(face_grids_.begin(), face_grids_.end(), [&](const GridMesh& m) {
    return m.dims == water::grid_dims_for_viewport(vin.width, vin.height, grid_spacing_px_);
  });
  if (it == face_grids_.end()) {
    face_grids_.push_back(make_grid_mesh(vin.width, vin.height));
    it = std::prev(face_grids_.end());
  }
  return draw(g, in, vin, view, surfaces, *it, *face_surface_pass_, [&] { return std::pair(target, depth); }, {});
}

WaterModule::Output WaterModule::add_mirror(graph::Graph& g, const passes::SceneInputs& in,
                                            const passes::ViewInputs& vin, View& view, const glm::dmat4& unclipped_proj,
                                            const std::vector<passes::SurfaceImages>& surfaces,
                                            graph::ImageHandle target, graph::ImageHandle mask) {
  if (!mirror_surface_pass_) fail(ErrorKind::Internal, "water: add_mirror on a module built without mirror views");
  return draw(g, in, vin, view, surfaces, grid_, *mirror_surface_pass_, [&] { return std::pair(target, mask); }, {},
              unclipped_proj * view.camera.view);
}

} // namespace snell::render
