#pragma once
// Double-precision 2D transforms, row-major N x N (index = iz * N + ix), FFT
// order. Sign / normalisation convention of snell::water:
//   inverse: f(j) = sum_m F(m) e^{+2 pi i m.j / N}      (no 1/N^2)
//   forward: F(m) = 1/N^2 sum_j f(j) e^{-2 pi i m.j / N} (forward(inverse(F)) = F)
// so that mean_j |f(j)|^2 = sum_m |F(m)|^2 (Parseval).
#include "engine/core/error.hpp"

#include <complex>
#include <vector>

namespace snell::water {

using ComplexGrid = std::vector<std::complex<double>>;

// Naive O(N^4) inverse DFT, for N <= 64 (reference for the FFT). Twiddles are
// computed from the exact integer phase (m j mod N).
ComplexGrid idft2_naive(const ComplexGrid& spectrum, int n);
// Radix-2 iterative double FFT, any power-of-two N (throws snell::Error
// BadInput otherwise). Twiddles from std::cos/sin of exact angles.
ComplexGrid ifft2(const ComplexGrid& spectrum, int n);
ComplexGrid fft2(const ComplexGrid& field, int n);

// 1D in-place transform, sign = +1 (inverse, unnormalised) or -1 (forward,
// unnormalised).
void fft1d(std::complex<double>* data, int n, int sign);

} // namespace snell::water
