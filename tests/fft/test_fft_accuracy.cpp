// GPU FFT (passes/fft_pass) vs water/'s double-precision radix-2 FFT.
// Tolerance: relative RMS error <= 1e-5 (float32 arithmetic with exact
// twiddles gives ~1e-7 * sqrt(log2 n); 1e-5 leaves room but catches any
// wrong twiddle, index or sign, which give errors of order 1).
#include "tests/fft/fft_gpu_run.hpp"
#include "tests/support/vulkan_fixture.hpp"
#include "water/dft_reference.hpp"

#include <cmath>
#include <random>

namespace snell::test {
namespace {

using Grid = std::vector<std::complex<double>>;
constexpr double kTol = 1e-5;

std::vector<float> random_texels(uint32_t n, uint32_t layers, uint32_t seed, uint32_t per = 2) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> t(size_t(layers) * n * n * 2 * per);
  for (auto& x : t) x = u(rng);
  return t;
}

// H[k] = (A[k] + conj(A[-k])) / 2: Hermitian, so its inverse transform is real.
Grid hermitian(const Grid& a, uint32_t n) {
  Grid h(a.size());
  for (uint32_t y = 0; y < n; ++y)
    for (uint32_t x = 0; x < n; ++x)
      h[y * n + x] = 0.5 * (a[y * n + x] + std::conj(a[((n - y) % n) * n + (n - x) % n]));
  return h;
}

// water::fft2 includes 1/n^2; FftPass's forward does not.
Grid forward_unscaled(const Grid& f, uint32_t n) {
  Grid r = water::fft2(f, int(n));
  for (auto& x : r) x *= double(n) * double(n);
  return r;
}

class FftAccuracy : public VulkanTest, public ::testing::WithParamInterface<uint32_t> {};

TEST_P(FftAccuracy, InverseForwardAndRoundTripMatchDoubleReference) {
  const uint32_t n = GetParam();
  passes::FftPass fft(ctx(), n);
  ASSERT_EQ(fft.n(), n);
  auto texels = random_texels(n, 1, 1234 + n);
  // Field 1: Hermitian (a real field's spectrum).
  const Grid herm = hermitian(field(texels, n, 1), n);
  set_field(texels, n, 1, herm);
  const Grid in0 = field(texels, n, 0), in1 = field(texels, n, 1);  // float-rounded inputs

  auto inv = run_fft(ctx(), fft, texels, 1, {true});
  const double e_inv0 = relative_rms(field(inv, n, 0), water::ifft2(in0, int(n)));
  const Grid ref1 = water::ifft2(in1, int(n));
  const Grid out1 = field(inv, n, 1);
  const double e_inv1 = relative_rms(out1, ref1);
  double im2 = 0, re2 = 0;
  for (auto& z : out1) { im2 += z.imag() * z.imag(); re2 += z.real() * z.real(); }
  const double imag_ratio = std::sqrt(im2 / re2);

  auto fwd = run_fft(ctx(), fft, texels, 1, {false});
  const double e_fwd0 = relative_rms(field(fwd, n, 0), forward_unscaled(in0, n));
  const double e_fwd1 = relative_rms(field(fwd, n, 1), forward_unscaled(in1, n));

  auto rt = run_fft(ctx(), fft, texels, 1, {false, true});
  Grid scaled0 = in0, scaled1 = in1;
  for (auto& z : scaled0) z *= double(n) * n;
  for (auto& z : scaled1) z *= double(n) * n;
  const double e_rt0 = relative_rms(field(rt, n, 0), scaled0);
  const double e_rt1 = relative_rms(field(rt, n, 1), scaled1);

  std::printf("n=%4u rel RMS: inverse %.2e %.2e, forward %.2e %.2e, fwd+inv %.2e %.2e; real field |im|/|re| %.2e\n",
              n, e_inv0, e_inv1, e_fwd0, e_fwd1, e_rt0, e_rt1, imag_ratio);
  EXPECT_LE(e_inv0, kTol);
  EXPECT_LE(e_inv1, kTol);
  EXPECT_LE(e_fwd0, kTol);
  EXPECT_LE(e_fwd1, kTol);
  EXPECT_LE(e_rt0, kTol);
  EXPECT_LE(e_rt1, kTol);
  EXPECT_LE(imag_ratio, kTol);
}

INSTANTIATE_TEST_SUITE_P(Sizes, FftAccuracy, ::testing::Values(64u, 128u, 256u, 512u, 1024u));

// Several layers (dispatch z = layer): every one of the 2L fields is
// transformed independently.
class FftLayers : public VulkanTest {};
TEST_F(FftLayers, EveryFieldOfEveryLayerIsTransformed) {
  const uint32_t n = 64, layers = 3;
  passes::FftPass fft(ctx(), n);
  auto texels = random_texels(n, layers, 99);
  auto out = run_fft(ctx(), fft, texels, layers, {true});
  for (uint32_t f = 0; f < 2 * layers; ++f) {
    const double e = relative_rms(field(out, n, f), water::ifft2(field(texels, n, f), int(n)));
    EXPECT_LE(e, kTol) << "field " << f;
  }
}

// The other sizes the API accepts (16: one radix-16 stage; 32: one radix-32
// stage; 2048: 16 x 16 x 8, 32 KiB of shared memory) where the device allows.
TEST_F(FftLayers, OtherSizes) {
  for (uint32_t n : {16u, 32u, 2048u}) {
    if (n * 16 > ctx().properties().limits.maxComputeSharedMemorySize) continue;
    passes::FftPass fft(ctx(), n);
    auto texels = random_texels(n, 1, 7 + n);
    auto out = run_fft(ctx(), fft, texels, 1, {true});
    EXPECT_LE(relative_rms(field(out, n, 0), water::ifft2(field(texels, n, 0), int(n))), kTol) << n;
    EXPECT_LE(relative_rms(field(out, n, 1), water::ifft2(field(texels, n, 1), int(n))), kTol) << n;
  }
}

// One complex number per element (vec2, the single-field pipelines): inverse,
// forward and several layers against the double reference.
class FftOneField : public VulkanTest, public ::testing::WithParamInterface<uint32_t> {};
TEST_P(FftOneField, MatchesDoubleReference) {
  const uint32_t n = GetParam(), layers = 2;
  passes::FftPass fft(ctx(), n, 1);
  ASSERT_EQ(fft.fields_per_element(), 1u);
  auto data = random_texels(n, layers, 4321 + n, 1);
  auto inv = run_fft(ctx(), fft, data, layers, {true});
  auto fwd = run_fft(ctx(), fft, data, layers, {false});
  for (uint32_t f = 0; f < layers; ++f) {
    const Grid in = field(data, n, f, 1);
    const double e_inv = relative_rms(field(inv, n, f, 1), water::ifft2(in, int(n)));
    const double e_fwd = relative_rms(field(fwd, n, f, 1), forward_unscaled(in, n));
    std::printf("n=%4u field %u (1 per element) rel RMS: inverse %.2e forward %.2e\n", n, f, e_inv, e_fwd);
    EXPECT_LE(e_inv, kTol) << "field " << f;
    EXPECT_LE(e_fwd, kTol) << "field " << f;
  }
}
INSTANTIATE_TEST_SUITE_P(Sizes, FftOneField, ::testing::Values(16u, 64u, 256u, 512u, 1024u, 2048u));

} // namespace
} // namespace snell::test
