#include "water/ocean_params.hpp"

#include "engine/core/error.hpp"

#include <cmath>

namespace snell::water {

namespace {
void require(bool ok, const char* field, double value, const char* why) {
  if (!ok) bad_input("water: OceanParams.{} = {} is invalid: {}", field, value, why);
}
} // namespace

void validate(const OceanParams& p) {
  require(std::isfinite(p.wind_speed) && p.wind_speed >= 0.0, "wind_speed", p.wind_speed,
          "U10 must be finite and >= 0 m/s");
  require(std::isfinite(p.wind_direction_deg), "wind_direction_deg", p.wind_direction_deg,
          "must be finite");
  require(std::isfinite(p.fetch_km) && p.fetch_km > 0.0, "fetch_km", p.fetch_km,
          "must be > 0 km");
  require(std::isfinite(p.depth_m) && p.depth_m > 0.0, "depth_m", p.depth_m, "must be > 0 m");
  require(p.swell >= 0.0 && p.swell <= 1.0, "swell", p.swell, "must be in [0, 1]");
  require(std::isfinite(p.gamma) && p.gamma >= 1.0, "gamma", p.gamma, "must be >= 1");
  require(std::isfinite(p.patch_m) && p.patch_m > 0.0, "patch_m", p.patch_m, "must be > 0 m");
  const int n = p.resolution;
  if (n < 16 || n > 4096 || (n & (n - 1)) != 0)
    bad_input("water: OceanParams.resolution = {} is invalid: must be a power of two in [16, 4096]",
              n);
  require(std::isfinite(p.choppiness) && p.choppiness >= 0.0, "choppiness", p.choppiness,
          "must be >= 0");
  require(std::isfinite(p.phillips_a) && p.phillips_a > 0.0, "phillips_a", p.phillips_a,
          "must be > 0");
  require(std::isfinite(p.small_wave_m) && p.small_wave_m >= 0.0, "small_wave_m", p.small_wave_m,
          "must be >= 0 m");
  require(std::isfinite(p.loop_period_s) && p.loop_period_s >= 0.0, "loop_period_s",
          p.loop_period_s, "must be >= 0 s (0 = no looping)");
}

SpectrumParams spectrum_params(const OceanParams& p) {
  SpectrumParams s;
  s.kind = p.spectrum;
  s.wind_speed = p.wind_speed;
  s.fetch_m = p.fetch_km * 1000.0;
  s.depth_m = p.depth_m;
  s.gamma = p.gamma;
  s.phillips_a = p.phillips_a;
  s.small_wave_m = p.small_wave_m;
  return s;
}

SpreadingParams spreading_params(const OceanParams& p, const Spectrum& s) {
  SpreadingParams d;
  d.kind = p.spreading;
  d.omega_p = s.omega_p;
  d.wind_speed = p.wind_speed;
  d.swell = p.swell;
  return d;
}

} // namespace snell::water
