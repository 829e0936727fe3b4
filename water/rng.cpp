#include "water/rng.hpp"

#include "water/constants.hpp"

#include <cmath>

namespace snell::water {

std::uint64_t splitmix64_mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t counter_hash(std::uint64_t seed, std::uint64_t counter) {
  return splitmix64_mix(splitmix64_mix(seed) ^ (counter * 0xD1B54A32D192ED03ull));
}

double uniform_open0(std::uint64_t bits) {
  return static_cast<double>((bits >> 11) + 1) * 0x1.0p-53;
}

Gaussian2 gaussian_pair(std::uint64_t seed, std::uint64_t counter) {
  const double u1 = uniform_open0(counter_hash(seed, 2 * counter));
  const double u2 = uniform_open0(counter_hash(seed, 2 * counter + 1));
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double t = kTwoPi * u2;
  return {r * std::cos(t), r * std::sin(t)};
}

} // namespace snell::water
