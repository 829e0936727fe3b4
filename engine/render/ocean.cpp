#include "engine/render/ocean.hpp"

#include "engine/core/error.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/upload.hpp"
#include "passes/capture_pass.hpp"
#include "passes/fft_pass.hpp"
#include "passes/ocean_combine_pass.hpp"
#include "passes/ocean_spectrum_pass.hpp"
#include "water/constants.hpp"
#include "water/ocean_reference.hpp"
#include "water/dispersion.hpp"
#include "water/phase.hpp"

#include <algorithm>
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>

namespace snell::render {
namespace {




constexpr double kMinLoop = 200.0, kMaxLoop = 1e4, kQuantaPerFundamental = 64.0;

water::SpectrumKind spectrum_kind(scene::Water::Spectrum s) {
  switch (s) {
  case scene::Water::Spectrum::Phillips: return water::SpectrumKind::Phillips;
  case scene::Water::Spectrum::PiersonMoskowitz: return water::SpectrumKind::PiersonMoskowitz;
  case scene::Water::Spectrum::Jonswap: return water::SpectrumKind::Jonswap;
  case scene::Water::Spectrum::Tma: return water::SpectrumKind::Tma;
  }
  return water::SpectrumKind::Jonswap;
}

bool power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

// water::validate names OceanParams.<field>, which is water.<field> in the scene.
water::OceanParams checked(water::OceanParams p, const std::string& origin) {
  if (!power_of_two(p.resolution) || p.resolution < 16 || p.resolution > 4096)
    bad_input("{}: water.resolution = {} is invalid: the FFT grid must be a power of two in [16, 4096]", origin,
              p.resolution);
  try {
    water::validate(p);
  } catch (const Error& e) {
    throw Error(e.kind(), fmt::format("{}: {}", origin, e.what()));
  }
  if (!(p.loop_period_s > 0)) p.loop_period_s = ocean_loop_period(p);
  return p;
}

} // namespace

water::OceanParams ocean_params(const scene::Water& w) {
  water::OceanParams p;
  p.spectrum = spectrum_kind(w.spectrum);
  p.wind_speed = w.wind_speed;
  p.wind_direction_deg = 90.0 - w.wind_direction_deg;  // compass (0 = +Z, 90 = +X) -> from +x toward +z
  p.fetch_km = w.fetch_km;
  p.depth_m = w.depth_m;
  p.spreading = w.spreading == scene::Water::Spreading::DonelanBanner ? water::SpreadingKind::DonelanBanner
                                                                      : water::SpreadingKind::Cos2s;
  p.swell = w.swell;
  p.gamma = w.gamma;
  p.patch_m = w.patch_m;
  p.resolution = w.resolution;
  p.choppiness = w.choppiness;
  p.seed = w.seed;
  return p;
}

double ocean_loop_period(const water::OceanParams& p) {
  const double fundamental = water::dispersion_omega(water::kTwoPi / p.patch_m, p.depth_m);
  const double t = fundamental > 0 ? kQuantaPerFundamental * water::kTwoPi / fundamental : kMaxLoop;
  return std::clamp(t, kMinLoop, kMaxLoop);
}

Ocean::Ocean(const vk::Context& ctx, Executor& executor, const scene::Water& water, const std::string& origin)
    : ctx_(ctx), origin_(origin), params_(checked(ocean_params(water), origin)) {
  build(executor);
}

Ocean::Ocean(const vk::Context& ctx, Executor& executor, const water::OceanParams& p, const std::string& origin,
             const OceanBand& band)
    : ctx_(ctx), origin_(origin), band_(band), params_(checked(p, origin)) {
  build(executor);
}

Ocean::~Ocean() = default;

void Ocean::build(Executor& executor) {
  n_ = uint32_t(params_.resolution);
  const auto& limits = ctx_.properties().limits;
  if (n_ > limits.maxImageDimension2D)
    fail(ErrorKind::Unsupported, "{}: water.resolution = {} exceeds the device's maxImageDimension2D {}", origin_, n_,
         limits.maxImageDimension2D);

  auto grid = water::build_spectrum_grid_double(params_);
  const int n = grid.n;
  const double omega0 = water::kTwoPi / params_.loop_period_s;
  const double dk = water::kTwoPi / params_.patch_m;
  for (int iz = 0; iz < n; ++iz)  // keep only this cascade's band
    for (int ix = 0; ix < n; ++ix) {
      const double k = dk * std::hypot(double(water::wave_index(ix, n)), double(water::wave_index(iz, n)));
      if (k < band_.k_min || k >= band_.k_max) grid.h0[size_t(iz) * n + ix] = 0.0;
    }
  reference_ = water::to_double(water::to_float(grid));
  index_.assign(grid.omega.size(), 0);
  max_index_ = 0;
  for (size_t i = 0; i < grid.omega.size(); ++i) {
    const double m = std::round(grid.omega[i] / omega0);
    if (!(m >= 0 && m < double(1u << 24)))
      fail(ErrorKind::Unsupported, "{}: water: frequency index {} of the loop period {} s is too large", origin_, m,
           params_.loop_period_s);
    index_[i] = uint32_t(m);
    max_index_ = std::max(max_index_, index_[i]);
    reference_.omega[i] = m * omega0;
  }

  // Texels: layer 0 (h0(k), conj h0(-k)), layer 1 (m, kx, kz, 0).
  const size_t cells = size_t(n) * n;
  std::vector<float> texels(cells * 8);
  for (int iz = 0; iz < n; ++iz)
    for (int ix = 0; ix < n; ++ix) {
      const size_t i = size_t(iz) * n + ix;
      const size_t mi = size_t(water::mirror_index(iz, n)) * n + water::mirror_index(ix, n);
      const auto a = reference_.h0[i], b = std::conj(reference_.h0[mi]);
      float* t0 = &texels[i * 4];
      float* t1 = &texels[(cells + i) * 4];
      t0[0] = float(a.real()), t0[1] = float(a.imag()), t0[2] = float(b.real()), t0[3] = float(b.imag());
      t1[0] = float(index_[i]), t1[1] = float(dk * water::wave_index(ix, n));
      t1[2] = float(dk * water::wave_index(iz, n)), t1[3] = 0.0f;
    }
  vk::ImageSpec spec{VK_FORMAT_R32G32B32A32_SFLOAT, n_, n_, 2, 1, VK_SAMPLE_COUNT_1_BIT, false,
                     VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
  h0_ = vk::Image(ctx_, spec, "ocean_h0");
  upload_image(ctx_, executor, h0_, texels.data(), texels.size() * sizeof(float), kStorageReadInCompute);

  const VkDeviceSize table = VkDeviceSize(max_index_ + 1) * 2 * sizeof(float);
  if (table > limits.maxStorageBufferRange)
    fail(ErrorKind::Unsupported, "{}: water: phase table of {} bytes exceeds maxStorageBufferRange {}", origin_, table,
         limits.maxStorageBufferRange);
  for (size_t i = 0; i < phases_.size(); ++i)
    phases_[i] = vk::Buffer(ctx_, table, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload,
                            fmt::format("ocean_phases[{}]", i));
  spectrum_pass_ = std::make_unique<passes::OceanSpectrumPass>(ctx_);
  fft_ = std::make_unique<passes::FftPass>(ctx_, n_);
  combine_pass_ = std::make_unique<passes::OceanCombinePass>(ctx_);
}

passes::SurfaceImages Ocean::add(graph::Graph& g, double t) const {
  phases_slot_ = frame_++ % uint32_t(phases_.size());
  const vk::Buffer& table = phases_[phases_slot_];
  // Phase of index m: (m omega0) t mod 2 pi, in double; t wrapped to the loop first.
  const double period = params_.loop_period_s, omega0 = water::kTwoPi / period;
  const double tw = water::wrap_time(t, period);
  auto* cs = static_cast<float*>(table.mapped());
  for (uint32_t m = 0; m <= max_index_; ++m) {
    const double phi = water::reduce_phase(m * omega0, tw);
    cs[2 * m] = float(std::cos(phi));
    cs[2 * m + 1] = float(std::sin(phi));
  }
  const std::string& sfx = band_.suffix;
  h0_h_ = import_owned(g, "ocean_h0" + sfx, h0_, kStorageReadInCompute, kStorageReadInCompute);
  phases_h_ = import_owned(g, "ocean_phases" + sfx, table, kHostWritten, {});
  auto spectrum = spectrum_pass_->add(g, h0_h_, phases_h_, n_, float(params_.choppiness), sfx);
  auto fields = fft_->add(g, spectrum, 2, true, "ocean_fft" + sfx);
  const double half_texel = params_.patch_m / (2.0 * n_);
  auto surface = combine_pass_->add(g, fields, n_, params_.patch_m, glm::dvec2(-half_texel, -half_texel), sfx);
  surface.tiles = true;
  return surface;
}

OceanSurface read_ocean_surface(const vk::Context& ctx, Executor& executor, const Ocean& ocean, double t) {
  graph::Graph g;
  auto surface = ocean.add(g, t);
  return read_surface_images(ctx, executor, g, surface, ocean.resolution());
}

OceanSurface read_surface_images(const vk::Context& ctx, Executor& executor, graph::Graph& g,
                                 const passes::SurfaceImages& surface, uint32_t n) {
  const VkDeviceSize bytes = VkDeviceSize(n) * n * 4 * sizeof(float);
  vk::Buffer disp(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "ocean_displacement_readback");
  vk::Buffer nrm(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "ocean_normal_readback");
  auto disp_h = import_owned(g, "ocean_displacement_readback", disp, {}, kHostRead, true);
  auto nrm_h = import_owned(g, "ocean_normal_readback", nrm, {}, kHostRead, true);
  passes::add_capture_pass(g, surface.displacement, disp_h, n, n);
  passes::add_capture_pass(g, surface.normal, nrm_h, n, n);
  run_once(ctx, executor, g);
  disp.invalidate();
  nrm.invalidate();

  OceanSurface out;
  out.n = n;
  out.patch_m = surface.size_m;
  const size_t cells = size_t(n) * n;
  for (auto* v : {&out.dx, &out.height, &out.dz, &out.nx, &out.ny, &out.nz, &out.jacobian}) v->resize(cells);
  const auto* d = static_cast<const float*>(disp.mapped());
  const auto* q = static_cast<const float*>(nrm.mapped());
  for (size_t i = 0; i < cells; ++i) {
    out.dx[i] = d[4 * i], out.height[i] = d[4 * i + 1], out.dz[i] = d[4 * i + 2];
    out.nx[i] = q[4 * i], out.ny[i] = q[4 * i + 1], out.nz[i] = q[4 * i + 2], out.jacobian[i] = q[4 * i + 3];
  }
  return out;
}

double height_rel_rms(const vk::Context& ctx, Executor& executor, const Ocean& ocean, double t) {
  const auto gpu = read_ocean_surface(ctx, executor, ocean, t);
  const auto ref = water::evaluate_ocean(ocean.reference_grid(), t, ocean.params().choppiness);
  double num = 0, den = 0;
  for (size_t i = 0; i < gpu.height.size(); ++i) {
    if (!std::isfinite(gpu.height[i])) return std::numeric_limits<double>::infinity();
    num += (gpu.height[i] - ref.height[i]) * (gpu.height[i] - ref.height[i]);
    den += ref.height[i] * ref.height[i];
  }
  return den > 0 ? std::sqrt(num / den) : std::sqrt(num / double(std::max<size_t>(gpu.height.size(), 1)));
}

} // namespace snell::render
