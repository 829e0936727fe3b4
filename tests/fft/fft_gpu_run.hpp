#pragma once
// Test helper: uploads texels to an RGBA32F n x n image, runs a chain of
// FftPass transforms in one render graph and reads the result back through a
// graph transfer pass into a readback buffer (no hand-written barriers).
#include "engine/vk/context.hpp"
#include "passes/fft_pass.hpp"

#include <complex>
#include <vector>

namespace snell::test {

// texels: layers * n * n * 4 floats, layer-major, row-major (index ((l*n + y)*n + x)*4).
std::vector<float> run_fft(const vk::Context& ctx, const passes::FftPass& fft, const std::vector<float>& texels,
                           uint32_t layers, const std::vector<bool>& inverse_chain);

// Complex field f (0..2*layers-1) of texel data, row-major n x n.
std::vector<std::complex<double>> field(const std::vector<float>& texels, uint32_t n, uint32_t f);
void set_field(std::vector<float>& texels, uint32_t n, uint32_t f, const std::vector<std::complex<double>>& v);

// sqrt(sum |a-b|^2 / sum |b|^2)
double relative_rms(const std::vector<std::complex<double>>& a, const std::vector<std::complex<double>>& b);

} // namespace snell::test
