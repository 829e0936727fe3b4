// Stiff and extreme cases of the FFT ocean, each as the GPU height field's
// relative RMS against the double-precision CPU transform of the same
// amplitudes (water/ocean_reference), against the parameter pushed to its
// extreme: the time (phases reduced in double on the CPU, water/phase), the
// wind speed (a flat sea to a storm) and the depth (TMA and the finite-depth
// dispersion). Time: the wall clock of building and transforming the patch.
// Each row must stay finite and small (tests/cli/check_report.py).
#include "apps/snell/report/report.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

namespace snell::app::report {
namespace {

Row stiff_row(const std::string& family, const std::string& setting, double x, const std::string& x_label,
              double error, double ms, bool is_default) {
  Row r;
  r.family = family;
  r.setting = setting;
  r.error = error;
  r.error_metric = "relative RMS of the GPU height against the CPU transform";
  r.reference = "the same amplitudes transformed in double on the CPU (water/ocean_reference)";
  r.ms = ms;
  r.timing = "wall clock: the patch built, transformed and read back";
  r.x = x;
  r.x_label = x_label;
  r.is_default = is_default;
  return r;
}

// The error of the ocean with `p` at time t, and the milliseconds it took.
std::pair<double, double> timed(const vk::Context& ctx, const water::OceanParams& p, double t) {
  const auto t0 = std::chrono::steady_clock::now();
  const double e = ocean_height_rel_rms(ctx, p, t);
  return {e, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()};
}

water::OceanParams base_params(bool quick) {
  water::OceanParams p;
  p.resolution = quick ? 64 : 128;
  p.patch_m = 256;
  return p;
}

} // namespace

std::vector<Row> huge_time_family(Context& c) {
  std::vector<Row> rows;
  const auto p = base_params(c.quick);
  for (int k = 0; k <= 12; k += c.quick ? 4 : 2) {
    const double t = std::pow(10.0, k) + 0.37;
    c.progress(fmt::format("huge-time: t = 1e{} s", k));
    const auto [e, ms] = timed(c.device, p, t);
    rows.push_back(stiff_row("huge-time", fmt::format("t = 1e{} s", k), t, "t (s)", e, ms, k == 0));
  }
  return rows;
}

std::vector<Row> wind_family(Context& c) {
  std::vector<Row> rows;
  for (const double wind : {0.5, 2.0, 10.0, 25.0, 40.0}) {
    if (c.quick && wind != 0.5 && wind != 10.0 && wind != 40.0) continue;
    auto p = base_params(c.quick);
    p.wind_speed = wind;
    c.progress(fmt::format("wind: U10 = {} m/s", wind));
    const auto [e, ms] = timed(c.device, p, 12.25);
    rows.push_back(stiff_row("wind", fmt::format("U10 = {} m/s", wind), wind, "wind speed U10 (m/s)", e, ms,
                             wind == 10.0));
  }
  return rows;
}

std::vector<Row> depth_family(Context& c) {
  std::vector<Row> rows;
  for (const double depth : {0.1, 1.0, 10.0, 100.0, 1e4}) {
    if (c.quick && depth != 0.1 && depth != 1e4) continue;
    auto p = base_params(c.quick);
    p.depth_m = depth;
    p.spectrum = water::SpectrumKind::Tma;  // the finite-depth spectrum
    c.progress(fmt::format("depth: {} m (TMA)", depth));
    const auto [e, ms] = timed(c.device, p, 12.25);
    rows.push_back(stiff_row("depth", fmt::format("depth {} m", depth), depth, "depth (m)", e, ms, depth == 1e4));
  }
  return rows;
}

} // namespace snell::app::report
