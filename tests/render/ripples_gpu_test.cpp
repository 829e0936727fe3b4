// The ripple solver on the device (engine/render/ripples, shaders/
// ripples_*.comp) against the double-precision CPU references of
// water/ripples_reference (which share no code with them):
// - steps at 10x the explicit limit, with damping, the sponge and a source,
//   match the double ADI step to float rounding;
// - a Dirichlet mode evolves as the discretisation's analytic dispersion
//   relation says, at 10x the explicit limit;
// - the discrete energy does not grow there over 128 steps;
// - when the camera moves, the first step reads the field shifted by the
//   cells it moved;
// - frames of changing length (a warm-up, then 1/60 s, then three steps)
//   follow the reference, which keeps the velocity across the change;
// - a scene schedules the ripple passes only with water.ripples.enabled,
//   a moving object's ripples reach the rendered frame, and a frame only
//   built, never run, does not advance them.
#include "engine/render/renderer.hpp"
#include "engine/render/ripples.hpp"
#include "engine/render/upload.hpp"
#include "tests/support/vulkan_fixture.hpp"
#include "tests/water/ripple_grid.hpp"
#include "water/ripples_reference.hpp"

#include <algorithm>
#include <cmath>

namespace snell::test {
namespace {

water::RippleParams grid(int n, double damping, int sponge) { return ripple_grid(n, damping, sponge); }

std::vector<double> drop(const water::RippleParams& p, double cx, double cz, double r) {
  std::vector<double> h(size_t(p.n) * p.n);
  for (int j = 0; j < p.n; ++j)
    for (int i = 0; i < p.n; ++i) {
      const double x = (i + 0.5) * p.dx() - cx, z = (j + 0.5) * p.dx() - cz;
      h[size_t(j) * p.n + i] = 0.1 * std::exp(-(x * x + z * z) / (r * r));
    }
  return h;
}

std::vector<float> to_f(const std::vector<double>& v) { return {v.begin(), v.end()}; }
std::vector<double> to_d(const std::vector<float>& v) { return {v.begin(), v.end()}; }

// The largest difference; infinite where either is not a number.
double max_diff(const std::vector<float>& a, const std::vector<double>& b) {
  double m = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    const double d = std::abs(double(a[k]) - b[k]);
    m = std::isnan(d) ? INFINITY : std::max(m, d);
  }
  return m;
}

class RipplesGpuTest : public VulkanTest {
protected:
  // Steps on the device from (h, h_prev), `graphs` graphs of `steps` steps each.
  std::pair<std::vector<float>, std::vector<float>> run(render::Ripples& r, const water::RippleField& f, double dt,
                                                        int graphs, int steps,
                                                        const std::vector<water::RippleSource>& src = {}) {
    render::Executor executor(ctx());
    r.set_state(executor, to_f(f.h), to_f(f.h_prev));
    for (int k = 0; k < graphs; ++k) {
      graph::Graph g;
      r.add_steps(g, dt, steps, src);
      render::run_once(ctx(), executor, g);
    }
    return r.read_state(executor);
  }
};

TEST_F(RipplesGpuTest, StepsMatchTheDoubleReferenceAtTenTimesTheExplicitLimit) {
  const water::RippleParams p = grid(64, 0.3, 6);
  const double dt = 10 * water::explicit_limit_s(p);
  // The grid's corner is the world origin here (the Ripples' centre is (0, 0): corner -size/2).
  const glm::dvec2 corner{-0.5 * p.size_m, -0.5 * p.size_m};
  const std::vector<water::RippleSource> src{{{-2.0, 1.5}, 0.8, 0.12}};
  water::RippleField f{drop(p, 5.0, 9.0, 1.0), drop(p, 5.0, 9.0, 1.0)};
  render::Ripples r(ctx(), p, dt, 0.0, 10.0);
  const auto [h, h_prev] = run(r, f, dt, 1, 16, src);
  for (int k = 0; k < 16; ++k) water::reference_adi_step(p, dt, f, src, corner);
  EXPECT_LT(max_diff(h, f.h), 2e-6);
  EXPECT_LT(max_diff(h_prev, f.h_prev), 2e-6);
  double peak = 0;
  for (double v : f.h) peak = std::max(peak, std::abs(v));
  EXPECT_GT(peak, 0.01) << "the field should not have died out";
}

TEST_F(RipplesGpuTest, ModeFollowsTheAnalyticDispersionRelation) {
  const water::RippleParams p = grid(64, 0.0, 0);
  const double dt = 10 * water::explicit_limit_s(p);
  for (const auto& [m, l] : {std::pair{2, 3}, std::pair{11, 7}}) {
    const double w = water::adi_omega(p, dt, m, l);
    const auto mode = water::reference_mode(p.n, m, l);
    water::RippleField f{mode, mode};
    for (auto& v : f.h_prev) v *= std::cos(w * dt);
    render::Ripples r(ctx(), p, dt, 0.0, 10.0);
    const int steps = 64;
    const auto [h, h_prev] = run(r, f, dt, 4, 16);
    std::vector<double> want(mode);
    for (auto& v : want) v *= std::cos(steps * w * dt);
    EXPECT_LT(max_diff(h, want), 2e-5) << "mode " << m << "," << l;
    // The continuum's c|k| would put it elsewhere: the check can tell.
    std::vector<double> continuum(mode);
    for (auto& v : continuum) v *= std::cos(steps * water::continuum_omega(p, m, l) * dt);
    EXPECT_GT(max_diff(h, continuum), 1e-2) << "mode " << m << "," << l;
  }
}

TEST_F(RipplesGpuTest, EnergyDoesNotGrowAtTenTimesTheExplicitLimit) {
  const water::RippleParams p = grid(64, 0.0, 0);
  const double dt = 10 * water::explicit_limit_s(p);
  water::RippleField f{drop(p, 6.0, 8.0, 0.7), drop(p, 6.0, 8.0, 0.7)};
  water::reference_adi_step(p, dt, f);
  const double e0 = water::reference_adi_energy(p, dt, f);
  render::Ripples r(ctx(), p, dt, 0.0, 10.0);
  render::Executor executor(ctx());
  r.set_state(executor, to_f(f.h), to_f(f.h_prev));
  double worst = 0;
  for (int k = 0; k < 8; ++k) {
    graph::Graph g;
    r.add_steps(g, dt, 16);
    render::run_once(ctx(), executor, g);
    const auto [h, h_prev] = r.read_state(executor);
    const double e = water::reference_adi_energy(p, dt, {to_d(h), to_d(h_prev)});
    worst = std::isfinite(e) ? std::max(worst, e / e0 - 1) : INFINITY;
  }
  EXPECT_LT(worst, 1e-4) << "128 steps at 10x the explicit limit";
}

TEST_F(RipplesGpuTest, MovingCameraShiftsTheField) {
  const water::RippleParams p = grid(64, 0.2, 6);
  const double step = 0.05;
  render::Ripples r(ctx(), p, step, 0.0, 10.0);
  render::Executor executor(ctx());
  {
    graph::Graph g;  // the first frame: still water, no steps (warm-up 0)
    r.add(g, 1.0, {0.0, 0.0}, {});
    render::run_once(ctx(), executor, g);
    r.commit();
  }
  water::RippleField f{drop(p, 6.0, 7.0, 1.0), drop(p, 6.0, 7.0, 1.0)};
  r.set_state(executor, to_f(f.h), to_f(f.h_prev));
  {
    graph::Graph g;  // one step; the camera moved 3 cells along +x and 2 along -z
    r.add(g, 1.0 + step, {3 * p.dx(), -2 * p.dx()}, {});
    render::run_once(ctx(), executor, g);
    r.commit();
  }
  EXPECT_EQ(r.steps_last_frame(), 1);
  EXPECT_NEAR(r.centre().x, 3 * p.dx(), 1e-12);
  water::RippleField shifted{std::vector<double>(f.h.size(), 0.0), std::vector<double>(f.h.size(), 0.0)};
  for (int j = 0; j < p.n; ++j)
    for (int i = 0; i < p.n; ++i) {
      const int si = i + 3, sj = j - 2;
      if (si < 0 || sj < 0 || si >= p.n || sj >= p.n) continue;
      shifted.h[size_t(j) * p.n + i] = f.h[size_t(sj) * p.n + si];
      shifted.h_prev[size_t(j) * p.n + i] = f.h_prev[size_t(sj) * p.n + si];
    }
  water::reference_adi_step(p, step, shifted);
  EXPECT_LT(max_diff(r.read_state(executor).first, shifted.h), 2e-6);
}

TEST_F(RipplesGpuTest, FramesOfChangingLengthFollowTheReference) {
  const water::RippleParams p = grid(64, 0.2, 6);
  const double step = 0.05, warmup = 0.4;
  render::Ripples r(ctx(), p, step, warmup, 10.0);
  render::Executor executor(ctx());
  // A source running along x at 3 m/s (the grid's corner at -size/2: the camera stays at 0).
  const auto sources = [](double t) { return std::vector<water::RippleSource>{{{-4.0 + 3.0 * t, 1.0}, 0.5, 0.1}}; };
  const glm::dvec2 corner{-0.5 * p.size_m, -0.5 * p.size_m};
  // The reference: at rest under the sources at 1 - warmup, 8 steps of 0.05, then one of 1/60, then 3 of 0.05.
  water::RippleField f{std::vector<double>(size_t(p.n) * p.n), std::vector<double>(size_t(p.n) * p.n)};
  for (int j = 0; j < p.n; ++j)
    for (int i = 0; i < p.n; ++i)
      f.h[size_t(j) * p.n + i] = f.h_prev[size_t(j) * p.n + i] =
          water::reference_dip(sources(1.0 - warmup), corner, p.dx(), i, j);
  double t = 1.0 - warmup;
  auto steps = [&](int count, double dt, double dt_before) {
    if (dt_before > 0) water::reference_change_step(f, dt_before, dt);
    for (int k = 0; k < count; ++k, t += dt) water::reference_adi_step(p, dt, f, sources(t), corner);
  };
  const double times[3] = {1.0, 1.0 + 1.0 / 60, 1.0 + 1.0 / 60 + 0.15};
  for (int frame = 0; frame < 3; ++frame) {
    graph::Graph g;
    r.add(g, times[frame], {0.0, 0.0}, sources);
    render::run_once(ctx(), executor, g);
    r.commit();
    if (frame == 0) steps(8, step, 0);
    if (frame == 1) steps(1, 1.0 / 60, step);
    if (frame == 2) steps(3, step, 1.0 / 60);
    EXPECT_LT(max_diff(r.read_state(executor).first, f.h), 2e-6) << "frame " << frame;
  }
  EXPECT_EQ(r.steps_last_frame(), 3);
}

scene::Scene wake_scene(bool ripples) {
  scene::Scene s;
  s.render.width = 160, s.render.height = 96;
  s.camera.position = {0, 4, -6};
  s.camera.target = {0, 0, 4};
  s.water.waves = {};
  s.water.ripples.enabled = ripples;
  s.water.ripples.resolution = 64;
  s.water.ripples.size_m = 24;
  s.water.ripples.strength = 0.5;
  scene::Object ball;
  ball.radius = 0.5;
  ball.position = {-3, 0.1, 4};
  ball.motion.velocity = {3.5, 0, 0};
  s.objects.push_back(ball);
  return s;
}

TEST_F(RipplesGpuTest, OnlyAScenesWithRipplesScheduleThemAndTheyReachTheFrame) {
  std::vector<image::FloatImage> frames;
  for (const bool on : {false, true}) {
    render::Renderer r(ctx(), wake_scene(on));
    const auto frame = r.build_frame(1.0, true, std::nullopt);
    bool any = false;
    for (uint32_t i = 0; i < frame.graph.pass_count(); ++i)
      any = any || frame.graph.pass_name(i).find("ripples") != std::string::npos;
    EXPECT_EQ(any, on);
    frames.push_back(r.capture(1.0).radiance);
  }
  // A frame only built (its graph inspected above, never run) leaves the
  // ripples as they were: the frame after it is a fresh renderer's.
  const auto fresh = render::Renderer(ctx(), wake_scene(true)).capture(1.0).radiance;
  EXPECT_EQ(fresh.data, frames[1].data);
  // The ball has run from x = -3 to 0.5 over the warm-up; behind it the water moves.
  size_t changed = 0;
  for (size_t k = 0; k < frames[0].data.size(); ++k)
    changed += std::abs(frames[0].data[k] - frames[1].data[k]) > 0.01f * (1.0f + std::abs(frames[0].data[k]));
  EXPECT_GT(changed, 1000u) << "channels that the ripples changed, of " << frames[0].data.size();
  std::printf("ripples changed %zu of %zu channels\n", changed, frames[0].data.size());
}

} // namespace
} // namespace snell::test
