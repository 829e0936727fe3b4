#include "water/spectrum.hpp"

#include "water/dispersion.hpp"

#include <cmath>

namespace snell::water {

std::string_view to_string(SpectrumKind kind) {
  switch (kind) {
  case SpectrumKind::Phillips: return "phillips";
  case SpectrumKind::PiersonMoskowitz: return "pierson_moskowitz";
  case SpectrumKind::Jonswap: return "jonswap";
  case SpectrumKind::Tma: return "tma";
  }
  return "unknown";
}

Spectrum::Spectrum(const SpectrumParams& p) : params(p) {
  if (zero()) return;
  const double u = p.wind_speed;
  switch (p.kind) {
  case SpectrumKind::Phillips: {
    const double L = u * u / kGravity;
    omega_p = dispersion_omega(std::sqrt(2.0 / 3.0) / L, p.depth_m);
    break;
  }
  case SpectrumKind::PiersonMoskowitz:
    alpha = kPmAlpha;
    omega_p = pierson_moskowitz_peak(u19_5_from_u10(u));
    fully_developed = true;
    break;
  case SpectrumKind::Jonswap:
  case SpectrumKind::Tma: {
    const JonswapFetch f = jonswap_from_fetch(u, p.fetch_m);
    alpha = f.alpha;
    omega_p = f.omega_p;
    fully_developed = f.fully_developed;
    break;
  }
  }
}

double Spectrum::omega_density(double omega) const {
  if (zero() || !(omega > 0.0)) return 0.0;
  switch (params.kind) {
  case SpectrumKind::Phillips: {
    const double k = dispersion_k(omega, params.depth_m);
    const double cg = group_speed(k, params.depth_m);
    if (!(cg > 0.0)) return 0.0;
    return phillips_k(k, params.phillips_a, params.wind_speed, params.small_wave_m) / cg;
  }
  case SpectrumKind::PiersonMoskowitz:
    return pierson_moskowitz(omega, u19_5_from_u10(params.wind_speed));
  case SpectrumKind::Jonswap: return jonswap(omega, alpha, omega_p, params.gamma);
  case SpectrumKind::Tma: return tma(omega, alpha, omega_p, params.gamma, params.depth_m);
  }
  return 0.0;
}

double Spectrum::k_density(double k) const {
  if (zero() || !(k > 0.0)) return 0.0;
  if (params.kind == SpectrumKind::Phillips)
    return phillips_k(k, params.phillips_a, params.wind_speed, params.small_wave_m);
  const double w = dispersion_omega(k, params.depth_m);
  return omega_density(w) * group_speed(k, params.depth_m);
}

} // namespace snell::water
