#include "water/dft_reference.hpp"

#include "engine/core/error.hpp"
#include "water/constants.hpp"

#include <cmath>
#include <utility>

namespace snell::water {

namespace {

void check_size(const ComplexGrid& g, int n, const char* what) {
  if (n < 1 || (n & (n - 1)) != 0)
    bad_input("water: {}: N = {} is not a power of two", what, n);
  if (g.size() != static_cast<size_t>(n) * n)
    bad_input("water: {}: grid has {} values, expected N^2 = {}", what, g.size(),
              static_cast<size_t>(n) * n);
}

} // namespace

ComplexGrid idft2_naive(const ComplexGrid& spec, int n) {
  check_size(spec, n, "idft2_naive");
  if (n > 64) bad_input("water: idft2_naive: N = {} too large (max 64)", n);
  std::vector<std::complex<double>> tw(n);
  for (int i = 0; i < n; ++i) tw[i] = std::polar(1.0, kTwoPi * i / n);
  ComplexGrid out(spec.size());
  for (int jz = 0; jz < n; ++jz)
    for (int jx = 0; jx < n; ++jx) {
      std::complex<double> sum = 0.0;
      for (int mz = 0; mz < n; ++mz)
        for (int mx = 0; mx < n; ++mx) {
          const int ph = (mx * jx + mz * jz) % n;
          sum += spec[static_cast<size_t>(mz) * n + mx] * tw[ph];
        }
      out[static_cast<size_t>(jz) * n + jx] = sum;
    }
  return out;
}

void fft1d(std::complex<double>* a, int n, int sign) {
  for (int i = 1, j = 0; i < n; ++i) { // bit reversal
    int bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (int len = 2; len <= n; len <<= 1) {
    const int half = len / 2;
    for (int k = 0; k < half; ++k) {
      const std::complex<double> w = std::polar(1.0, sign * kTwoPi * k / len);
      for (int i = 0; i < n; i += len) {
        const std::complex<double> u = a[i + k];
        const std::complex<double> v = a[i + k + half] * w;
        a[i + k] = u + v;
        a[i + k + half] = u - v;
      }
    }
  }
}

namespace {
ComplexGrid transform2(ComplexGrid g, int n, int sign) {
  for (int r = 0; r < n; ++r) fft1d(g.data() + static_cast<size_t>(r) * n, n, sign);
  std::vector<std::complex<double>> col(n);
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < n; ++r) col[r] = g[static_cast<size_t>(r) * n + c];
    fft1d(col.data(), n, sign);
    for (int r = 0; r < n; ++r) g[static_cast<size_t>(r) * n + c] = col[r];
  }
  return g;
}
} // namespace

ComplexGrid ifft2(const ComplexGrid& spec, int n) {
  check_size(spec, n, "ifft2");
  return transform2(spec, n, +1);
}

ComplexGrid fft2(const ComplexGrid& field, int n) {
  check_size(field, n, "fft2");
  ComplexGrid g = transform2(field, n, -1);
  const double s = 1.0 / (static_cast<double>(n) * n);
  for (auto& v : g) v *= s;
  return g;
}

} // namespace snell::water
