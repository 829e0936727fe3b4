#pragma once
// Analytic daylight sky: Preetham, Shirley & Smits, "A Practical Analytic
// Model for Daylight" (SIGGRAPH 1999), evaluated in double on the CPU and
// baked into the environment cube. Radiance is in snell's relative units:
// luminance in kcd/m^2 scaled by kSkyScale, converted to linear sRGB (Rec.709).
#include <glm/vec3.hpp>

namespace snell::render {

constexpr double kSkyScale = 0.05;             // kcd/m^2 -> snell radiance units
constexpr double kSunAngularRadius = 0.004654; // rad (0.2667 degrees)
constexpr double kSunRadianceTop = 8.0e4;      // the disk's radiance before the atmosphere (snell units)

struct SkyParams {
  glm::dvec3 sun_direction{0, 1, 0};  // unit, toward the sun
  double turbidity = 3;               // 1..10 (the model is fitted for 2..10)
};

// Sky radiance (linear sRGB) along a unit direction. Below the horizon it
// returns the horizon radiance darkened toward a ground albedo.
glm::dvec3 sky_radiance(const SkyParams& p, const glm::dvec3& dir);

// Radiance of the sun's disk (linear sRGB), reddened by a simple turbid-air
// transmittance that depends on the air mass at the sun's elevation.
glm::dvec3 sun_radiance(const SkyParams& p);

} // namespace snell::render
