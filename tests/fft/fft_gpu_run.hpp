#pragma once
// Test helper: puts data into a host-visible storage buffer, runs a chain of
// FftPass transforms on it in one render graph and reads it back (the barriers
// to and from the host come from the graph's imported states).
#include "engine/vk/context.hpp"
#include "passes/fft_pass.hpp"

#include <complex>
#include <vector>

namespace snell::test {

// data: layers * n * n elements of 2 * fields_per_element floats, layer-major,
// row-major (element index (l*n + y)*n + x).
std::vector<float> run_fft(const vk::Context& ctx, const passes::FftPass& fft, const std::vector<float>& data,
                           uint32_t layers, const std::vector<bool>& inverse_chain);

// Complex field f (0..fields-1) of data with `per` fields per element, row-major n x n.
std::vector<std::complex<double>> field(const std::vector<float>& data, uint32_t n, uint32_t f, uint32_t per = 2);
void set_field(std::vector<float>& data, uint32_t n, uint32_t f, const std::vector<std::complex<double>>& v,
               uint32_t per = 2);

// sqrt(sum |a-b|^2 / sum |b|^2)
double relative_rms(const std::vector<std::complex<double>>& a, const std::vector<std::complex<double>>& b);

} // namespace snell::test
