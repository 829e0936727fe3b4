// The projected-grid family's reference, water/surface_march, under
// refinement on the default scene's six sines (water/sines.hpp): the
// bisection's error halves with each step (order 1, rate 1/2) down to its
// tolerance, and marching in steps two, four and eight times finer finds the
// same first crossing to 1e-8 m for every ray that grazes no crest the
// coarse steps skipped, and where one does, the finer march finds a crossing
// nearer the eye (a crest the coarse step jumped), never a farther one.
// Against a flat surface the crossing is the plane's, within 1e-9 m.
#include "water/sines.hpp"
#include "water/surface_march.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace snell::water;

namespace {

std::vector<WaveComponent> default_sines() {  // scenes/default.json's waves (scene_waves' conversion)
  const double a[6] = {0.45, 0.28, 0.16, 0.08, 0.04, 0.02}, l[6] = {42, 23, 13, 6.5, 3.3, 1.7},
               dir[6] = {0, 27, -33, 58, -71, 12}, q[6] = {0.3, 0.35, 0.4, 0.45, 0.45, 0.5};
  std::vector<WaveComponent> w;
  for (int i = 0; i < 6; ++i) w.push_back(make_wave(a[i], l[i], 90.0 - dir[i], q[i]));
  return w;
}

// Rays from 2 m above the mean level, down at 2 to 40 degrees below the horizon.
std::vector<glm::dvec3> rays(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> az(0, 6.283185307179586), el(2, 40);
  std::vector<glm::dvec3> out;
  for (int i = 0; i < n; ++i) {
    const double a = az(rng), e = el(rng) * 3.141592653589793 / 180;
    out.push_back({std::cos(e) * std::cos(a), -std::sin(e), std::cos(e) * std::sin(a)});
  }
  return out;
}

} // namespace

TEST(SurfaceMarch, BisectionHalvesTheErrorEachStep) {
  const auto waves = default_sines();
  const auto h = [&](double x, double z) { return sines_height(waves, x, z, 1.5); };
  const glm::dvec3 eye(0.3, 2.0, -0.7);
  std::vector<double> orders;
  for (const glm::dvec3& d : rays(200)) {
    const auto exact = march_to_surface(h, eye, d, 500.0);
    ASSERT_TRUE(exact.has_value());
    SurfaceMarch m;
    double prev = 0;
    for (const int k : {4, 8, 12, 16}) {
      m.max_bisections = k;
      const double err = std::abs(*march_to_surface(h, eye, d, 500.0, m) - *exact);
      EXPECT_LE(err, std::max(0.02, 0.002 * *exact) * std::pow(0.5, k + 1) * 1.0000001) << "k = " << k;
      if (k > 4 && err > 0) orders.push_back(std::log2(prev / err) / 4.0);
      prev = err;
    }
  }
  std::sort(orders.begin(), orders.end());
  ASSERT_FALSE(orders.empty());
  EXPECT_NEAR(orders[orders.size() / 2], 1.0, 0.1) << "halvings of the error per bisection step (median)";
}

TEST(SurfaceMarch, FinerStepsFindTheSameFirstCrossing) {
  const auto waves = default_sines();
  const auto h = [&](double x, double z) { return sines_height(waves, x, z, 1.5); };
  const glm::dvec3 eye(0.3, 2.0, -0.7);
  size_t same = 0, nearer = 0, total = 0;
  for (const glm::dvec3& d : rays(400)) {
    const auto coarse = march_to_surface(h, eye, d, 500.0);
    ASSERT_TRUE(coarse.has_value());
    for (const double f : {2.0, 4.0, 8.0}) {
      SurfaceMarch m;
      m.step_fraction /= f, m.min_step_m /= f;
      const auto fine = march_to_surface(h, eye, d, 500.0, m);
      ASSERT_TRUE(fine.has_value());
      ++total;
      if (std::abs(*fine - *coarse) < 1e-8) ++same;
      else {
        EXPECT_LT(*fine, *coarse) << "a finer march may only find an earlier crossing";
        ++nearer;
      }
    }
  }
  EXPECT_GT(double(same) / total, 0.99) << nearer << " of " << total << " found a nearer crest";
}

TEST(SurfaceMarch, FlatSurfaceIsThePlane) {
  const auto flat = [](double, double) { return 0.3; };
  const glm::dvec3 eye(1, 2, 3);
  for (const glm::dvec3& d : rays(50)) {
    const auto s = march_to_surface(flat, eye, d, 1e4);
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(*s, (0.3 - eye.y) / d.y, 1e-9);
  }
  EXPECT_FALSE(march_to_surface(flat, {0, 0.1, 0}, {0, -1, 0}, 10).has_value()) << "the eye under the surface";
  EXPECT_FALSE(march_to_surface(flat, eye, {0, 1, 0}, 100).has_value()) << "looking up";
}
