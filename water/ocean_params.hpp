#pragma once
// OceanParams: everything that defines an FFT ocean patch.
// Axes: x and z horizontal (right-handed, +Y up). The wind blows TOWARD the
// direction (cos phi, sin phi) in (x, z), phi = wind_direction_deg measured
// from +x toward +z.
#include "water/spectrum.hpp"
#include "water/spreading.hpp"

#include <cstdint>

namespace snell::water {

struct OceanParams {
  SpectrumKind spectrum = SpectrumKind::Jonswap;
  double wind_speed = 10.0;          // U10 [m/s], >= 0 (0 gives a flat sea)
  double wind_direction_deg = 0.0;   // [deg], see above
  double fetch_km = 100.0;           // JONSWAP/TMA fetch [km], > 0
  double depth_m = 1e4;              // water depth [m], > 0 (dispersion + TMA)
  SpreadingKind spreading = SpreadingKind::Cos2s;
  double swell = 0.0;                // 0..1, blend toward a narrow swell lobe
  double gamma = 3.3;                // JONSWAP/TMA peak enhancement, >= 1
  double patch_m = 1000.0;           // patch side L [m], > 0
  int resolution = 256;              // N, power of two in [16, 4096]
  double choppiness = 1.0;           // lambda, >= 0, dimensionless
  std::uint64_t seed = 1;
  double phillips_a = kPhillipsDefaultA; // Phillips A, dimensionless, > 0
  double small_wave_m = 0.0;         // Phillips suppression length l [m], >= 0
  double loop_period_s = 0.0;        // > 0: quantise omega so the field repeats [s]
};

// Throws snell::Error (BadInput) naming the field and value for impossible
// values: negative/NaN wind, N not a power of two or outside [16, 4096],
// depth <= 0, patch <= 0, fetch <= 0, swell outside [0,1], gamma < 1, ...
void validate(const OceanParams& p);

SpectrumParams spectrum_params(const OceanParams& p);
// Spreading parameters for a resolved spectrum (uses its peak frequency).
SpreadingParams spreading_params(const OceanParams& p, const Spectrum& s);

} // namespace snell::water
