// Double 2D transforms: naive O(N^4) inverse DFT vs radix-2 FFT, analytic
// single modes, round trip, Parseval.
#include "water/dft_reference.hpp"
#include "water/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace snell::water;

namespace {
ComplexGrid random_grid(int n, std::uint64_t seed) {
  ComplexGrid g(static_cast<size_t>(n) * n);
  for (size_t i = 0; i < g.size(); ++i) {
    const Gaussian2 x = gaussian_pair(seed, i);
    g[i] = {x.a, x.b};
  }
  return g;
}
double max_abs(const ComplexGrid& g) {
  double m = 0.0;
  for (auto v : g) m = std::max(m, std::abs(v));
  return m;
}
} // namespace

TEST(Dft, NaiveMatchesFft) {
  for (int n : {1, 2, 4, 16, 32}) {
    const ComplexGrid s = random_grid(n, 7 + n);
    const ComplexGrid a = idft2_naive(s, n), b = ifft2(s, n);
    double err = 0.0;
    for (size_t i = 0; i < a.size(); ++i) err = std::max(err, std::abs(a[i] - b[i]));
    EXPECT_LT(err, 1e-12 * max_abs(a)) << n;
  }
}

// A single mode F(mx, mz) = 1 gives f(j) = exp(+2 pi i (mx jx + mz jz)/N).
TEST(Dft, SingleModeSignConvention) {
  const int n = 16;
  ComplexGrid s(n * n, 0.0);
  const int mx = 3, mz = n - 2; // wave index -2 along z
  s[mz * n + mx] = 1.0;
  const ComplexGrid f = ifft2(s, n);
  for (int jz = 0; jz < n; ++jz)
    for (int jx = 0; jx < n; ++jx) {
      const double ph = 2.0 * M_PI * (3.0 * jx - 2.0 * jz) / n;
      EXPECT_NEAR(std::abs(f[jz * n + jx] - std::polar(1.0, ph)), 0.0, 1e-13);
    }
}

TEST(Dft, RoundTripAndParseval) {
  const int n = 128;
  const ComplexGrid s = random_grid(n, 3);
  const ComplexGrid f = ifft2(s, n);
  const ComplexGrid back = fft2(f, n);
  double err = 0.0;
  for (size_t i = 0; i < s.size(); ++i) err = std::max(err, std::abs(back[i] - s[i]));
  EXPECT_LT(err, 1e-12 * max_abs(s));
  double es = 0.0, ef = 0.0;
  for (auto v : s) es += std::norm(v);
  for (auto v : f) ef += std::norm(v);
  EXPECT_NEAR(ef / (double(n) * n) / es, 1.0, 1e-12);
}

TEST(Dft, RejectsBadSizes) {
  EXPECT_THROW(ifft2(ComplexGrid(9), 3), snell::Error);
  EXPECT_THROW(ifft2(ComplexGrid(10), 4), snell::Error);
  EXPECT_THROW(idft2_naive(ComplexGrid(128 * 128), 128), snell::Error);
}
