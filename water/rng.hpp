#pragma once
// Counter-based random numbers: identical on every platform. The integer
// stream is splitmix64 (Steele, Lea & Flood 2014) keyed by (seed, counter);
// Gaussians come from Box-Muller in double (std::log/cos/sin, correctly
// rounded to within an ulp on every common libm; results are stored as float).
#include <cstdint>

namespace snell::water {

std::uint64_t splitmix64_mix(std::uint64_t z);
// A 64-bit value that depends only on (seed, counter).
std::uint64_t counter_hash(std::uint64_t seed, std::uint64_t counter);
// Uniform in (0, 1], 53 bits.
double uniform_open0(std::uint64_t bits);

struct Gaussian2 {
  double a, b; // two independent N(0, 1) samples
};
// Two independent standard normals for (seed, counter).
Gaussian2 gaussian_pair(std::uint64_t seed, std::uint64_t counter);

} // namespace snell::water
