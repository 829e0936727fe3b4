// The FFT ocean family: N from 64 to 1024 x cascades 1 to 4 on
// scenes/fft-ocean.json's sea. Error: the share of the spectrum's energy the
// patches do not resolve, 1 - (sum over cascades of the band variance each
// keeps) / (the full spectrum's variance), integrated in double (water/hs);
// in `extra`, the GPU height field's relative RMS against the double-
// precision CPU transform of the same amplitudes (water/ocean_reference),
// for one cascade. Time: the ocean's passes a frame.
#include "apps/snell/report/report.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/ocean.hpp"
#include "engine/render/ocean_cascades.hpp"
#include "water/dispersion.hpp"
#include "water/hs.hpp"
#include "water/ocean_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace snell::app::report {
namespace {

// The variance the cascades resolve together: each keeps |k| in its band,
// within what its patch resolves (the fundamental 2 pi / L to the Nyquist pi N / L).
double resolved_m0(const water::Spectrum& s, const std::vector<render::CascadePlan>& plan) {
  double m0 = 0;
  for (const auto& c : plan) {
    const double lo = std::max(2.0 * M_PI / c.params.patch_m, c.band.k_min);
    const double hi = std::min(M_PI * c.params.resolution / c.params.patch_m, c.band.k_max);
    if (hi > lo)
      m0 += water::m0_between(s, water::dispersion_omega(lo, s.params.depth_m),
                              water::dispersion_omega(hi, s.params.depth_m));
  }
  return m0;
}

} // namespace

double ocean_height_rel_rms(const vk::Context& ctx, const water::OceanParams& p, double t) {
  render::Executor executor(ctx);
  const render::Ocean ocean(ctx, executor, p, "snell report");
  return render::height_rel_rms(ctx, executor, ocean, t);
}

std::vector<Row> fft_family(Context& c) {
  const std::vector<int> sizes = c.quick ? std::vector<int>{64, 256} : std::vector<int>{64, 128, 256, 512, 1024};
  const std::vector<int> counts = c.quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 3, 4};
  const scene::Scene base = bundled_scene("fft-ocean", {});
  const water::OceanParams params = render::ocean_params(base.water);
  const water::Spectrum spectrum(water::spectrum_params(params));
  const double full = water::m0(spectrum);
  std::vector<Row> rows;
  for (const int n : sizes) {
    water::OceanParams p = params;
    p.resolution = n;
    c.progress(fmt::format("fft: N = {}, the GPU field against the double transform", n));
    const double rel_rms = ocean_height_rel_rms(c.device, p, 12.25);
    for (const int k : counts) {
      c.progress(fmt::format("fft: N = {}, {} cascade(s)", n, k));
      const Measured m = measure(c.device,
                                 bundled_scene("fft-ocean", {"render.width=160", "render.height=90",
                                                             fmt::format("water.resolution={}", n),
                                                             fmt::format("water.cascades={}", k)}),
                                 c.quick ? 2 : 4);
      Row r;
      r.family = "fft";
      r.setting = fmt::format("N={} x {}", n, k);
      r.error = 1.0 - resolved_m0(spectrum, render::plan_cascades(p, k)) / full;
      r.error_metric = "share of the spectrum's energy not resolved (1 - band variance / full variance)";
      r.reference = "the spectrum integrated in double over (0, inf) (water/hs)";
      r.ms = m.passes_ms("ocean_");
      r.timing = fmt::format("the ocean's passes a frame ({})", m.timing);
      r.is_default = n == base.water.resolution && k == base.water.cascades;
      r.extra = {{"height_rel_rms_one_cascade", rel_rms}, {"patch_m", p.patch_m}};
      rows.push_back(r);
    }
  }
  return rows;
}

} // namespace snell::app::report
