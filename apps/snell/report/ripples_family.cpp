// The ripples family (stiff): the ripple solver's error against its time
// step, from a quarter of the explicit 5-point leapfrog's limit
// dx / (c sqrt 2) to 20 times it. A Gaussian drop (0.1 m, 1 m radius) on an
// n x n grid of 0.25 m cells (the scenes' default spacing), c = 2 m/s,
// undamped (the explicit step then solves the same equation) between walls
// (no sponge: the reference has none), run for 4 s.
// Error: the relative RMS of the field at 4 s against the converged run,
// the semi-discrete solution exact in time (water/ripples_reference: a
// discrete sine transform, a damped oscillator per mode, in double). Two
// series: the ADI step on the device (float), which stays bounded at every
// step, and the explicit leapfrog on the CPU (double), which blows up just
// past its limit (at 1.05, 1.5 and 2 x it). Time: the device's wall clock per step (ADI, graphs of 16
// steps, submit to fence) and the CPU's per step (leapfrog). The default:
// the scenes' water.ripples.time_step_s.
#include "apps/snell/report/report.hpp"
#include "engine/render/ripples.hpp"
#include "engine/render/upload.hpp"
#include "water/ripples_reference.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

namespace snell::app::report {
namespace {

double rel_rms(const std::vector<double>& a, const std::vector<double>& ref) {
  double num = 0, den = 0;
  for (size_t k = 0; k < a.size(); ++k) num += (a[k] - ref[k]) * (a[k] - ref[k]), den += ref[k] * ref[k];
  return std::sqrt(num / den);
}

} // namespace

std::vector<Row> ripples_family(Context& c) {
  water::RippleParams p;
  p.n = c.quick ? 64 : 128;
  p.size_m = 0.25 * p.n;
  p.speed_mps = 2.0;
  p.damping = 0.0;
  p.sponge_cells = 0;
  const double limit = water::explicit_limit_s(p), T = 4.0;
  const double default_step = scene::Ripples{}.time_step_s;
  std::vector<double> h0(size_t(p.n) * p.n);
  for (int j = 0; j < p.n; ++j)
    for (int i = 0; i < p.n; ++i) {
      const double x = (i + 0.5 - 0.5 * p.n) * p.dx(), z = (j + 0.5 - 0.5 * p.n) * p.dx();
      h0[size_t(j) * p.n + i] = 0.1 * std::exp(-(x * x + z * z));
    }
  const std::vector<double> v0(h0.size(), 0.0);
  c.progress(fmt::format("ripples: the converged run, {}^2 modes exact in time", p.n));
  const std::vector<double> exact = water::reference_exact(p, h0, v0, T);
  std::vector<double> factors = c.quick ? std::vector<double>{0.5, 2, 10} : std::vector<double>{0.25, 0.5, 1, 2, 5, 10, 20};
  factors.push_back(default_step / limit);
  std::sort(factors.begin(), factors.end());
  render::Executor executor(c.device);
  std::vector<Row> rows;
  auto row = [&](const std::string& method, double factor, double dt, int steps, double error, double ms,
                 const std::string& timing, double energy_ratio = NAN) {
    Row r;
    r.family = "ripples";
    r.setting = fmt::format("{} dt={:.3g}x", method, factor);
    r.error = error;
    r.error_metric = fmt::format("relative RMS of the field at {} s ({} x {} cells of {} m, c = {} m/s)", T, p.n, p.n,
                                 p.dx(), p.speed_mps);
    r.reference = "the semi-discrete solution exact in time (discrete sine transform, double)";
    r.ms = ms;
    r.timing = timing;
    r.x = factor;
    r.x_label = "time step / explicit limit dx/(c sqrt 2)";
    r.series = method;
    r.is_default = method == "ADI" && std::abs(dt - default_step) < 1e-12;
    r.extra = {{"dt_s", dt}, {"steps", steps}};
    if (std::isfinite(energy_ratio)) r.extra["energy_end_over_start"] = energy_ratio;
    rows.push_back(r);
  };
  for (const double factor : factors) {
    const double dt = std::abs(factor - default_step / limit) < 1e-12 ? default_step : factor * limit;
    const int steps = std::max(1, int(std::lround(T / dt)));
    const double t_end = steps * dt;
    const std::vector<double> want = std::abs(t_end - T) < 1e-9 ? exact : water::reference_exact(p, h0, v0, t_end);
    c.progress(fmt::format("ripples: ADI, dt = {:.3g} x the explicit limit ({} steps)", factor, steps));
    render::Ripples solver(c.device, p, dt, 0.0, 1e3);
    const std::vector<double> before = water::reference_exact(p, h0, v0, -dt);
    solver.set_state(executor, std::vector<float>(h0.begin(), h0.end()), std::vector<float>(before.begin(), before.end()));
    for (int done = 0; done < steps;) {
      const int k = std::min(16, steps - done);
      graph::Graph g;
      solver.add_steps(g, dt, k);
      render::run_once(c.device, executor, g);
      done += k;
    }
    const auto [field, field_prev] = solver.read_state(executor);
    // The energy the ADI step conserves (undamped), at the end against the start.
    const double e0 = water::reference_adi_energy(p, dt, {h0, before});
    const double e1 = water::reference_adi_energy(
        p, dt, {std::vector<double>(field.begin(), field.end()), std::vector<double>(field_prev.begin(), field_prev.end())});
    std::vector<double> per_step;  // then three graphs of 16 more steps, timed
    for (int k = 0; k < 3; ++k) {
      graph::Graph g;
      solver.add_steps(g, dt, 16);
      const auto t0 = std::chrono::steady_clock::now();
      render::run_once(c.device, executor, g);
      per_step.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / 16);
    }
    std::sort(per_step.begin(), per_step.end());
    row("ADI", factor, dt, steps, rel_rms(std::vector<double>(field.begin(), field.end()), want),
        per_step[per_step.size() / 2], "device wall clock per step (graphs of 16 steps, submit to fence), median",
        e1 / e0);
    if (factor <= 1.05) {
      water::RippleField f{h0, before};
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < steps; ++k) water::reference_leapfrog_step(p, dt, f);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / steps;
      row("explicit leapfrog", factor, dt, steps, rel_rms(f.h, want), ms, "CPU wall clock per step (double)");
    }
  }
  // Past the limit the explicit step blows up; the ADI step is bounded at every step above.
  for (const double factor : {1.05, 1.5, 2.0}) {
    const double dt = factor * limit;
    const int steps = int(std::lround(T / dt));
    water::RippleField f{h0, water::reference_exact(p, h0, v0, -dt)};
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) water::reference_leapfrog_step(p, dt, f);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / steps;
    const double err = rel_rms(f.h, water::reference_exact(p, h0, v0, steps * dt));
    row("explicit leapfrog", factor, dt, steps, std::isfinite(err) ? std::min(err, 1e300) : 1e300, ms,
        "CPU wall clock per step (double)");
  }
  return rows;
}

} // namespace snell::app::report
