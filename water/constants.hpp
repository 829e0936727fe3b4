#pragma once
// Physical and numeric constants shared by snell::water.

namespace snell::water {

// Gravitational acceleration used everywhere in snell::water [m/s^2].
inline constexpr double kGravity = 9.81;
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 6.28318530717958647692;

} // namespace snell::water
