#include "water/ocean_reference.hpp"

#include "water/constants.hpp"
#include "water/phase.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace snell::water {

ComplexGrid evolve_spectrum(const OceanSpectrumGridD& g, double t) {
  const int n = g.n;
  ComplexGrid out(static_cast<size_t>(n) * n);
  for (int iz = 0; iz < n; ++iz)
    for (int ix = 0; ix < n; ++ix) {
      const size_t i = static_cast<size_t>(iz) * n + ix;
      const size_t j = static_cast<size_t>(mirror_index(iz, n)) * n + mirror_index(ix, n);
      const double ph = reduce_phase(g.omega[i], t);
      const std::complex<double> e(std::cos(ph), std::sin(ph));
      out[i] = g.h0[i] * e + std::conj(g.h0[j]) * std::conj(e);
    }
  return out;
}

namespace {

struct RealField {
  std::vector<double> v;
  double max_re = 0.0, max_im = 0.0;
};

RealField to_real(const ComplexGrid& c) {
  RealField r;
  r.v.resize(c.size());
  for (size_t i = 0; i < c.size(); ++i) {
    r.v[i] = c[i].real();
    r.max_re = std::max(r.max_re, std::abs(c[i].real()));
    r.max_im = std::max(r.max_im, std::abs(c[i].imag()));
  }
  return r;
}

} // namespace

OceanFields evaluate_ocean(const OceanSpectrumGridD& g, double t, double lambda) {
  const int n = g.n;
  const double dk = kTwoPi / g.patch_m;
  const ComplexGrid ht = evolve_spectrum(g, t);
  const size_t count = ht.size();
  enum { H, DX, DZ, SX, SZ, DXX, DZZ, DXZ, COUNT };
  std::vector<ComplexGrid> spec(COUNT, ComplexGrid(count));
  const std::complex<double> I(0.0, 1.0);
  for (int iz = 0; iz < n; ++iz)
    for (int ix = 0; ix < n; ++ix) {
      const size_t i = static_cast<size_t>(iz) * n + ix;
      const double kx = dk * wave_index(ix, n), kz = dk * wave_index(iz, n);
      const double k = std::hypot(kx, kz);
      const std::complex<double> h = ht[i];
      spec[H][i] = h;
      spec[SX][i] = I * kx * h;
      spec[SZ][i] = I * kz * h;
      if (k > 0.0) {
        spec[DX][i] = I * (kx / k) * h;
        spec[DZ][i] = I * (kz / k) * h;
        spec[DXX][i] = -(kx * kx / k) * h;
        spec[DZZ][i] = -(kz * kz / k) * h;
        spec[DXZ][i] = -(kx * kz / k) * h;
      }
    }
  OceanFields f;
  f.n = n;
  f.patch_m = g.patch_m;
  f.choppiness = lambda;
  std::vector<std::vector<double>> out(COUNT);
  double max_ratio = 0.0;
  for (int c = 0; c < COUNT; ++c) {
    RealField r = to_real(ifft2(spec[c], n));
    if (r.max_re > 0.0) max_ratio = std::max(max_ratio, r.max_im / r.max_re);
    out[c] = std::move(r.v);
  }
  f.max_imag_ratio = max_ratio;
  for (auto* v : {&out[DX], &out[DZ]})
    for (double& x : *v) x *= lambda;
  f.height = std::move(out[H]);
  f.dx = std::move(out[DX]);
  f.dz = std::move(out[DZ]);
  f.slope_x = std::move(out[SX]);
  f.slope_z = std::move(out[SZ]);
  f.ddx_dx = std::move(out[DXX]);
  f.ddz_dz = std::move(out[DZZ]);
  f.ddx_dz = std::move(out[DXZ]);
  f.jacobian.resize(count);
  f.normal.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const double a = 1.0 + lambda * f.ddx_dx[i];
    const double b = 1.0 + lambda * f.ddz_dz[i];
    const double c = lambda * f.ddx_dz[i];
    f.jacobian[i] = a * b - c * c;
    const glm::dvec3 tx(a, f.slope_x[i], c);
    const glm::dvec3 tz(c, f.slope_z[i], b);
    f.normal[i] = glm::normalize(glm::cross(tz, tx));
  }
  return f;
}

} // namespace snell::water
