#include "engine/render/sky_model.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace snell::render {
namespace {

struct Perez { double a, b, c, d, e; };

// Perez et al. distribution F(theta, gamma) (Preetham 1999, eq. 3).
double perez(const Perez& k, double cos_theta, double gamma) {
  cos_theta = std::max(cos_theta, 1e-3);
  double cg = std::cos(gamma);
  return (1 + k.a * std::exp(k.b / cos_theta)) * (1 + k.c * std::exp(k.d * gamma) + k.e * cg * cg);
}

// Coefficients of the Perez function, linear in turbidity (Preetham 1999, appendix A.2).
Perez coeff_Y(double t) { return {0.1787 * t - 1.4630, -0.3554 * t + 0.4275, -0.0227 * t + 5.3251, 0.1206 * t - 2.5771, -0.0670 * t + 0.3703}; }
Perez coeff_x(double t) { return {-0.0193 * t - 0.2592, -0.0665 * t + 0.0008, -0.0004 * t + 0.2125, -0.0641 * t - 0.8989, -0.0033 * t + 0.0452}; }
Perez coeff_y(double t) { return {-0.0167 * t - 0.2608, -0.0950 * t + 0.0092, -0.0079 * t + 0.2102, -0.0441 * t - 1.6537, -0.0109 * t + 0.0529}; }

glm::dvec3 xyY_to_srgb(double x, double y, double Y) {
  if (y <= 1e-9) return glm::dvec3(0);
  double X = x / y * Y, Z = (1 - x - y) / y * Y;
  return glm::dvec3(3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z,
                    -0.9692660 * X + 1.8760108 * Y + 0.0415560 * Z,
                    0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z);
}

} // namespace

glm::dvec3 sky_radiance(const SkyParams& p, const glm::dvec3& dir_in) {
  const double t = std::clamp(p.turbidity, 1.0, 10.0);
  glm::dvec3 sun = glm::normalize(p.sun_direction);
  glm::dvec3 dir = glm::normalize(dir_in);
  const double below = dir.y < 0 ? std::min(-dir.y * 8.0, 1.0) : 0.0;
  dir.y = std::max(dir.y, 0.0);
  dir = glm::normalize(dir + glm::dvec3(0, 1e-9, 0));
  // The model is defined for the sun above the horizon; hold it at the horizon below.
  const double theta_s = std::acos(std::clamp(sun.y, 0.0, 1.0));
  const double gamma = std::acos(std::clamp(glm::dot(dir, sun), -1.0, 1.0));
  const double cos_theta = dir.y;

  // Zenith values (Preetham 1999, appendix A.2).
  const double chi = (4.0 / 9.0 - t / 120.0) * (M_PI - 2 * theta_s);
  const double Yz = std::max((4.0453 * t - 4.9710) * std::tan(chi) - 0.2155 * t + 2.4192, 0.0);
  const double s3 = theta_s * theta_s * theta_s, s2 = theta_s * theta_s;
  const double xz = t * t * (0.00166 * s3 - 0.00375 * s2 + 0.00209 * theta_s) +
                    t * (-0.02903 * s3 + 0.06377 * s2 - 0.03202 * theta_s + 0.00394) +
                    (0.11693 * s3 - 0.21196 * s2 + 0.06052 * theta_s + 0.25886);
  const double yz = t * t * (0.00275 * s3 - 0.00610 * s2 + 0.00317 * theta_s) +
                    t * (-0.04214 * s3 + 0.08970 * s2 - 0.04153 * theta_s + 0.00516) +
                    (0.15346 * s3 - 0.26756 * s2 + 0.06670 * theta_s + 0.26688);

  auto value = [&](const Perez& k, double zenith) {
    return zenith * perez(k, cos_theta, gamma) / perez(k, 1.0, theta_s);
  };
  const double Y = value(coeff_Y(t), Yz) * kSkyScale;
  const double x = value(coeff_x(t), xz);
  const double y = value(coeff_y(t), yz);
  glm::dvec3 rgb = glm::max(xyY_to_srgb(x, y, Y), glm::dvec3(0));
  const glm::dvec3 ground = rgb * 0.3;  // horizon light over a dark ground
  return rgb * (1 - below) + ground * below;
}

glm::dvec3 sun_radiance(const SkyParams& p) {
  const double t = std::clamp(p.turbidity, 1.0, 10.0);
  const double elev = std::asin(std::clamp(glm::normalize(p.sun_direction).y, -1.0, 1.0));
  if (elev < -0.01) return glm::dvec3(0);
  // Kasten & Young (1989) relative air mass.
  const double zenith_deg = 90.0 - std::max(elev, 0.0) * 180.0 / M_PI;
  const double air_mass = 1.0 / (std::cos(zenith_deg * M_PI / 180.0) + 0.50572 * std::pow(96.07995 - zenith_deg, -1.6364));
  // Rayleigh + turbidity-scaled aerosol optical depths at ~ 680, 550, 440 nm.
  const glm::dvec3 tau = glm::dvec3(0.045, 0.097, 0.236) + (t - 1.0) * glm::dvec3(0.025, 0.030, 0.037);
  const glm::dvec3 transmittance = glm::exp(-tau * air_mass);
  return kSunRadianceTop * transmittance;
}

} // namespace snell::render
