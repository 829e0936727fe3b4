// The Gerstner height query (water/gerstner_query): the height over a world
// point, by inverting the waves' horizontal displacement. Checked against
// the forward map gerstner_eval (water/gerstner.cpp, which shares no code
// with the query): for grid points p* chosen at random, the query at
// (x, z) = X(p*) must find p* and its height and normal, at every steepness
// S = sum Q w A up to the limit 1, where the fixed-point iteration stalls
// and the safeguarded Newton method does not.
#include "engine/core/error.hpp"
#include "water/gerstner.hpp"
#include "water/gerstner_query.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace snell::water;

namespace {

// Five waves in five directions, their Q scaled so that sum Q w A = s.
std::vector<WaveComponent> waves_at(double s) {
  std::vector<WaveComponent> w = {make_wave(0.8, 40.0, 0.0, 1), make_wave(0.5, 23.0, 35.0, 1),
                                  make_wave(0.3, 11.0, -70.0, 1), make_wave(0.2, 7.5, 150.0, 1),
                                  make_wave(0.1, 4.0, 95.0, 1)};
  double sum = 0;
  for (const auto& c : w) sum += c.wavenumber * c.amplitude_m;
  for (auto& c : w) c.steepness = s / sum;
  return w;
}

struct Worst {
  double height = 0, source = 0;
  int iterations = 0, unconverged = 0;
};

Worst round_trips(const std::vector<WaveComponent>& w, double t, const GerstnerQuery& q, double spread = 60.0,
                  glm::dvec2 offset = {0, 0}) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-spread, spread);
  Worst out;
  for (int i = 0; i < 2000; ++i) {
    const double x = offset.x + u(rng), z = offset.y + u(rng);
    const GerstnerPoint p = gerstner_eval(w, x, z, t);
    const GerstnerHeight h = gerstner_height_at(w, p.position.x, p.position.z, t, q);
    out.height = std::max(out.height, std::abs(h.height_m - p.position.y));
    out.source = std::max(out.source, glm::length(h.source - glm::dvec2(x, z)));
    out.iterations = std::max(out.iterations, h.iterations);
    out.unconverged += !h.converged;
  }
  return out;
}

} // namespace

// Below the limit the root is regular: Newton converges quadratically, and
// the height error is the tolerance times the slope (|grad h| < 1).
TEST(GerstnerQuery, NewtonFindsTheHeightAtEverySteepness) {
  for (const double s : {0.0, 0.3, 0.7, 0.9, 0.99, 0.999, 1.0}) {
    const Worst e = round_trips(waves_at(s), 3.7, {});
    std::printf("  S = %.3f: worst height error %.3g m, source %.3g m, %d iterations at most\n", s, e.height, e.source,
                e.iterations);
    EXPECT_EQ(e.unconverged, 0) << "S = " << s;
    // At S = 1 a random point can sit near a cusp, where the height moves
    // like the residual's 2/3 power: 1e-9 m of residual gives ~1e-6 m.
    EXPECT_LT(e.height, s < 0.999 ? 1e-8 : 1e-5) << "S = " << s;
    if (s <= 0.9) {
      EXPECT_LE(e.iterations, 8) << "S = " << s;  // quadratic convergence
    }
  }
}

namespace {

// One wave, its Q set so that Q w A = s: the steepest case, where every
// crest reaches the steepness at once (at s = 1, a cusp, where the Jacobian
// is 0 and X moves like the cube of the distance from it).
WaveComponent one_wave(double s) {
  WaveComponent w = make_wave(1.0, 20.0, 30.0, 1);
  w.steepness = s / (w.wavenumber * w.amplitude_m);
  return w;
}

// Grid points every 2 cm along the wave over one wavelength, and the worst over them.
Worst along_one_wave(double s, const GerstnerQuery& q) {
  const WaveComponent w = one_wave(s);
  Worst out;
  for (int i = 0; i < 1000; ++i) {
    const glm::dvec2 p = (0.02 * i) * w.direction + glm::dvec2(0.3, -0.2);
    const GerstnerPoint f = gerstner_eval({w}, p.x, p.y, 2.5);
    const GerstnerHeight h = gerstner_height_at({w}, f.position.x, f.position.z, 2.5, q);
    out.height = std::max(out.height, std::abs(h.height_m - f.position.y));
    out.source = std::max(out.source, glm::length(h.source - p));
    out.iterations = std::max(out.iterations, h.iterations);
    out.unconverged += !h.converged;
  }
  return out;
}

} // namespace

// The fixed-point iteration contracts the residual by S per step: near the
// crests of one steep wave it needs ~ln(tol)/ln(S) steps, ever more as S
// goes to 1, and at the cusps of S = 1 it does not converge at all. Newton
// stays within a few steps, and converges at the cusps too (linearly: its
// full steps shrink a cubic residual by (2/3)^3).
TEST(GerstnerQuery, TheFixedPointGetsStiffAsTheSteepnessGoesToOneAndNewtonDoesNot) {
  GerstnerQuery fixed;
  fixed.method = GerstnerQuery::Method::FixedPoint;
  fixed.max_iterations = 100000;
  int previous = 0;
  for (const double s : {0.5, 0.9, 0.99}) {
    const Worst f = along_one_wave(s, fixed), n = along_one_wave(s, {});
    std::printf("  S = %.2f: fixed point %d steps at most, Newton %d; height error %.3g / %.3g m\n", s, f.iterations,
                n.iterations, f.height, n.height);
    EXPECT_EQ(f.unconverged + n.unconverged, 0) << s;
    EXPECT_LT(std::max(f.height, n.height), 1e-8) << s;
    // The bound from 1 m of first residual: ln(1e-9) / ln(S) steps.
    EXPECT_LE(f.iterations, int(std::ceil(std::log(1e-9) / std::log(s))) + 1) << s;
    EXPECT_GT(f.iterations, 2 * previous) << s;
    EXPECT_LE(n.iterations, 8) << s;
    previous = f.iterations;
  }
  fixed.max_iterations = 1000;
  const Worst f = along_one_wave(1.0, fixed), n = along_one_wave(1.0, {});
  std::printf("  S = 1 (cusps): fixed point unconverged at %d of 1000 points after 1000 steps; Newton %d steps at "
              "most, height error %.3g m\n", f.unconverged, n.iterations, n.height);
  EXPECT_GT(f.unconverged, 0);
  EXPECT_EQ(n.unconverged, 0);
  EXPECT_LE(n.iterations, 40);
  // Near a cusp the height moves like the residual's 2/3 power: 1e-9 m gives ~1e-6 m.
  EXPECT_LT(n.height, 1e-5);
}

// The normal is the forward map's, and far points at huge times keep their accuracy.
TEST(GerstnerQuery, NormalAndFarPointsAtHugeTimes) {
  const auto w = waves_at(0.8);
  for (const double t : {0.0, 1e3, 1e7, 1e9}) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-30, 30);
    double worst_h = 0, worst_n = 0;
    for (int i = 0; i < 200; ++i) {
      const double x = 1e5 + u(rng), z = -7e4 + u(rng);
      const GerstnerPoint p = gerstner_eval(w, x, z, t);
      const GerstnerHeight h = gerstner_height_at(w, p.position.x, p.position.z, t);
      ASSERT_TRUE(h.converged) << t;
      worst_h = std::max(worst_h, std::abs(h.height_m - p.position.y));
      worst_n = std::max(worst_n, glm::length(h.normal - p.normal));
    }
    std::printf("  t = %.0e s, 1e5 m out: height %.3g m, normal %.3g\n", t, worst_h, worst_n);
    EXPECT_LT(worst_h, 1e-8) << t;
    EXPECT_LT(worst_n, 1e-7) << t;
  }
}

TEST(GerstnerQuery, NoIterationsIsTheHeightWithoutInversion) {
  const auto w = waves_at(0.6);
  GerstnerQuery q;
  q.max_iterations = 0;
  const GerstnerHeight h = gerstner_height_at(w, 3.0, -2.0, 1.0, q);
  EXPECT_EQ(h.iterations, 0);
  EXPECT_EQ(h.source, glm::dvec2(3.0, -2.0));
  EXPECT_NEAR(h.height_m, sines_height(w, 3.0, -2.0, 1.0), 1e-12);
}

TEST(GerstnerQuery, RejectsWavesOverTheLimitAndBadOptions) {
  const auto expect_bad = [](const std::vector<WaveComponent>& w, const GerstnerQuery& q, const char* needle) {
    try {
      gerstner_height_at(w, 0, 0, 0, q);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const snell::Error& e) {
      EXPECT_EQ(e.kind(), snell::ErrorKind::BadInput);
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_bad(waves_at(1.01), {}, "1.01");
  GerstnerQuery q;
  q.max_iterations = -1;
  expect_bad(waves_at(0.5), q, "max_iterations = -1");
  q = {};
  q.tolerance_m = std::nan("");
  expect_bad(waves_at(0.5), q, "tolerance_m");
}
