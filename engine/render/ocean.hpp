#pragma once
// Ocean: the Tessendorf FFT ocean on the GPU, built once per scene from
// scene::Water (model fft).
//
// Construction (CPU, double): the h0 / omega grid of water/amplitudes.hpp
// with omega loop-quantised to m * omega0, omega0 = 2 pi / loop_period_s(),
// uploaded once to a device-local RGBA32F image of 2 layers
// (h0(k), conj h0(-k) | m, kx, kz). Per frame, add(g, t):
//   ocean_spectrum  h~(k,t) for the 8 real fields, packed A + iB (2 layers)
//   fft             FftPass inverse 2D FFT (2 layers, 4 complex fields)
//   ocean_combine   SurfaceImages: displacement (dx, h, dz, 0), normal (n, J)
// The phase m omega0 t is reduced mod 2 pi in double on the CPU for every
// index m (a table of (cos, sin) in a host-visible ring buffer), so t = 1e7 s
// is as clean as t = 0 and the field repeats exactly with loop_period_s().
//
// Placement: texel (i, j) holds the surface at world (x, z) = (i, j) L / N
// (the CPU reference water::evaluate_ocean's sample points); the images tile
// with period L = patch_m. SurfaceImages.centre is (-L/2N, -L/2N) so a
// sampler mapping uv = (x - centre) / L + 1/2 with REPEAT lands texel centres
// exactly on those points.
//
// One frame in flight per 3 add() calls (phase-table ring). add() imports
// the ocean's own resources bound (graph_import.hpp): nothing to bind later.
#include "engine/render/executor.hpp"
#include "engine/scene/scene.hpp"
#include "engine/vk/memory.hpp"
#include "passes/water_waves_pass.hpp"
#include "water/amplitudes.hpp"

#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace snell::passes {
class FftPass;
class OceanSpectrumPass;
class OceanCombinePass;
}

namespace snell::render {

// scene::Water -> water::OceanParams (compass directions converted to the
// water library's "from +x toward +z"); loop_period_s left 0.
water::OceanParams ocean_params(const scene::Water& w);

// The loop period the Ocean uses for these parameters [s]: at least 200 s and
// long enough that the patch's fundamental holds >= 64 quanta omega0 (so
// quantisation shifts its frequency by < 1.6 %), at most 1e4 s.
double ocean_loop_period(const water::OceanParams& p);

// One cascade of a multi-cascade ocean: the wavenumber band [k_min, k_max)
// (rad/m) this patch carries (h0 is zero outside it, so cascades do not count
// energy twice) and the suffix that names its passes and images.
struct OceanBand {
  double k_min = 0;
  double k_max = std::numeric_limits<double>::infinity();
  std::string suffix;
};

class Ocean {
public:
  // origin names the scene in error messages. Throws snell::Error (BadInput)
  // naming the water.* field for impossible values and (Unsupported) when N
  // exceeds the device's limits.
  Ocean(const vk::Context& ctx, Executor& executor, const scene::Water& water, const std::string& origin);
  // Directly from OceanParams (tests); p.loop_period_s <= 0 picks ocean_loop_period(p).
  Ocean(const vk::Context& ctx, Executor& executor, const water::OceanParams& p, const std::string& origin,
        const OceanBand& band = {});
  ~Ocean();
  Ocean(const Ocean&) = delete;
  Ocean& operator=(const Ocean&) = delete;

  // Declares ocean_spectrum, fft and ocean_combine for time t [s].
  passes::SurfaceImages add(graph::Graph& g, double t) const;

  uint32_t resolution() const { return n_; }
  double patch_m() const { return params_.patch_m; }
  double loop_period_s() const { return params_.loop_period_s; }
  const water::OceanParams& params() const { return params_; }
  // What the GPU evaluates, in double: h0 rounded to float as uploaded, omega
  // exactly m omega0 (the CPU reference's input).
  const water::OceanSpectrumGridD& reference_grid() const { return reference_; }
  // Notes for the user (e.g. cascades > 1 reduced to 1).
  const std::vector<std::string>& warnings() const { return warnings_; }

private:
  void build(Executor& executor);

  const vk::Context& ctx_;
  std::string origin_;
  OceanBand band_;
  water::OceanParams params_;
  uint32_t n_ = 0;
  water::OceanSpectrumGridD reference_;
  std::vector<uint32_t> index_;  // per cell: m = omega / omega0
  uint32_t max_index_ = 0;
  vk::Image h0_;
  std::array<vk::Buffer, 3> phases_;
  std::unique_ptr<passes::OceanSpectrumPass> spectrum_pass_;
  std::unique_ptr<passes::FftPass> fft_;
  std::unique_ptr<passes::OceanCombinePass> combine_pass_;
  std::vector<std::string> warnings_;
  // this frame's imported handles
  mutable uint32_t frame_ = 0;
  mutable graph::ImageHandle h0_h_;
  mutable graph::BufferHandle phases_h_;
  mutable uint32_t phases_slot_ = 0;
};

// Host copy of the surface images, row-major (iz * N + ix).
struct OceanSurface {
  uint32_t n = 0;
  double patch_m = 0;
  std::vector<float> dx, height, dz, nx, ny, nz, jacobian;
};

// Renders the ocean passes alone at time t and reads the surface images back
// through a graph transfer pass into a Readback buffer (headless; waits).
OceanSurface read_ocean_surface(const vk::Context& ctx, Executor& executor, const Ocean& ocean, double t);

// Relative RMS of the GPU height at time t against the double-precision CPU
// transform of the same amplitudes (water/ocean_reference.hpp): +inf if the
// GPU field is not finite, the absolute RMS for a flat sea.
double height_rel_rms(const vk::Context& ctx, Executor& executor, const Ocean& ocean, double t);

// The same for any surface producer: adds the readback to g (whose passes
// produced `surface`, n x n, with its imports bound), submits and waits.
OceanSurface read_surface_images(const vk::Context& ctx, Executor& executor, graph::Graph& g,
                                 const passes::SurfaceImages& surface, uint32_t n);

} // namespace snell::render
