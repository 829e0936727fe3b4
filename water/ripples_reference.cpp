#include "water/ripples_reference.hpp"
#include "water/constants.hpp"

#include <algorithm>
#include <cmath>

namespace snell::water {
namespace {

// The 5-point Laplacian times dx^2, h = 0 outside the grid.
double lap(const std::vector<double>& f, int n, int i, int j) {
  auto at = [&](int a, int b) { return a < 0 || b < 0 || a >= n || b >= n ? 0.0 : f[size_t(b) * n + a]; };
  return at(i - 1, j) + at(i + 1, j) + at(i, j - 1) + at(i, j + 1) - 4.0 * at(i, j);
}
double lap_x(const std::vector<double>& f, int n, int i, int j) {
  auto at = [&](int a) { return a < 0 || a >= n ? 0.0 : f[size_t(j) * n + a]; };
  return at(i - 1) + at(i + 1) - 2.0 * at(i);
}
double lap_y(const std::vector<double>& f, int n, int i, int j) {
  auto at = [&](int b) { return b < 0 || b >= n ? 0.0 : f[size_t(b) * n + i]; };
  return at(j - 1) + at(j + 1) - 2.0 * at(j);
}

// Solves -a x[k-1] + (1 + 2a) x[k] - a x[k+1] = d[k] along the n elements
// d[first + k stride] in place (Gaussian elimination without pivoting).
void solve_line(std::vector<double>& d, size_t first, size_t stride, int n, double a) {
  std::vector<double> c(static_cast<size_t>(n));
  const double diag = 1.0 + 2.0 * a;
  double prev_c = 0.0, prev_d = 0.0;
  for (int k = 0; k < n; ++k) {
    const double m = diag + a * prev_c;
    double& x = d[first + size_t(k) * stride];
    c[size_t(k)] = -a / m;
    x = (x + a * prev_d) / m;
    prev_c = c[size_t(k)], prev_d = x;
  }
  for (int k = n - 2; k >= 0; --k) d[first + size_t(k) * stride] -= c[size_t(k)] * d[first + size_t(k + 1) * stride];
}

double sponge(const RippleParams& p, int i, double dt) {
  const int w = p.sponge_cells, edge = std::min(i, p.n - 1 - i);
  if (w <= 0 || edge >= w) return 1.0;
  const double r = double(w - edge) / w;
  return std::exp(-6.0 * p.speed_mps / (w * p.dx()) * r * r * dt);
}

// x(t) of x'' + gamma x' + w0^2 x = 0 from x(0) = x0, x'(0) = v0.
double oscillator(double x0, double v0, double w0, double gamma, double t) {
  const double disc = w0 * w0 - 0.25 * gamma * gamma, decay = std::exp(-0.5 * gamma * t);
  const double b = v0 + 0.5 * gamma * x0;
  if (disc > 0) {
    const double wd = std::sqrt(disc);
    return decay * (x0 * std::cos(wd * t) + b * std::sin(wd * t) / wd);
  }
  const double mu = std::sqrt(-disc);
  const double sinh_over = mu * t < 1e-8 ? t : std::sinh(mu * t) / mu;
  return decay * (x0 * std::cosh(mu * t) + b * sinh_over);
}

// out[m][*] = sum_i S[m][i] in[i][*] along one axis of an n x n field (S the sine matrix).
std::vector<double> sine_transform(const std::vector<double>& f, int n, bool along_x) {
  std::vector<double> s(size_t(n) * n), out(size_t(n) * n, 0.0);
  for (int m = 0; m < n; ++m)
    for (int i = 0; i < n; ++i) s[size_t(m) * n + i] = std::sin(kPi * (m + 1) * (i + 1) / (n + 1));
  for (int j = 0; j < n; ++j)
    for (int m = 0; m < n; ++m) {
      double acc = 0;
      for (int i = 0; i < n; ++i)
        acc += s[size_t(m) * n + i] * (along_x ? f[size_t(j) * n + i] : f[size_t(i) * n + j]);
      (along_x ? out[size_t(j) * n + m] : out[size_t(m) * n + j]) = acc;
    }
  return out;
}

double mode_eigen(const RippleParams& p, int m) {  // A_m = 4 sin^2(pi m / (2 (n+1))) / dx^2
  const double s = std::sin(kPi * m / (2.0 * (p.n + 1)));
  return 4.0 * s * s / (p.dx() * p.dx());
}

} // namespace

double reference_dip(const std::vector<RippleSource>& sources, glm::dvec2 origin, double dx, int i, int j) {
  const glm::dvec2 x = origin + glm::dvec2((i + 0.5) * dx, (j + 0.5) * dx);
  double eta = 0;
  for (const auto& s : sources) {
    const glm::dvec2 d = x - s.centre;
    const double q = (d.x * d.x + d.y * d.y) / (s.radius_m * s.radius_m);
    if (q < kSourceCutoff * kSourceCutoff) eta -= s.depth_m * std::exp(-q);
  }
  return eta;
}

void reference_adi_step(const RippleParams& p, double dt, RippleField& f, const std::vector<RippleSource>& sources,
                        glm::dvec2 origin) {
  const int n = p.n;
  const double dx = p.dx(), courant2 = std::pow(p.speed_mps * dt / dx, 2);
  const double beta = 1.0 + 0.5 * p.damping * dt, a = courant2 / (4.0 * beta);
  std::vector<double> e(f.h);
  if (!sources.empty())
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) e[size_t(j) * n + i] -= reference_dip(sources, origin, dx, i, j);
  std::vector<double> d(size_t(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const size_t k = size_t(j) * n + i;
      d[k] = (courant2 * lap(e, n, i, j) - p.damping * dt * (f.h[k] - f.h_prev[k])) / beta;
    }
  for (int j = 0; j < n; ++j) solve_line(d, size_t(j) * n, 1, n, a);  // (I - a dx^2 Lx)
  for (int i = 0; i < n; ++i) solve_line(d, size_t(i), size_t(n), n, a);  // (I - a dx^2 Ly)
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const size_t k = size_t(j) * n + i;
      const double sigma = sponge(p, i, dt) * sponge(p, j, dt);
      const double next = d[k] + 2.0 * f.h[k] - f.h_prev[k];
      f.h_prev[k] = sigma * f.h[k];
      f.h[k] = sigma * next;
    }
}

void reference_change_step(RippleField& f, double dt_old, double dt_new) {
  const double r = dt_new / dt_old;
  for (size_t k = 0; k < f.h.size(); ++k) f.h_prev[k] = f.h[k] - r * (f.h[k] - f.h_prev[k]);
}

void reference_leapfrog_step(const RippleParams& p, double dt, RippleField& f) {
  const int n = p.n;
  const double courant2 = std::pow(p.speed_mps * dt / p.dx(), 2);
  std::vector<double> next(f.h.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const size_t k = size_t(j) * n + i;
      next[k] = 2.0 * f.h[k] - f.h_prev[k] + courant2 * lap(f.h, n, i, j);
    }
  f.h_prev = std::move(f.h);
  f.h = std::move(next);
}

double reference_adi_energy(const RippleParams& p, double dt, const RippleField& f) {
  const int n = p.n;
  const double courant2 = std::pow(p.speed_mps * dt / p.dx(), 2);
  std::vector<double> u(f.h.size()), w(f.h.size());
  for (size_t k = 0; k < u.size(); ++k) u[k] = f.h[k] - f.h_prev[k], w[k] = f.h[k] + f.h_prev[k];
  double kinetic = 0, cross = 0, potential = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const size_t k = size_t(j) * n + i;
      kinetic += u[k] * u[k];
      cross += lap_x(u, n, i, j) * lap_y(u, n, i, j);  // <Lx u, Ly u> = <Lx Ly u, u>
      potential -= w[k] * lap(w, n, i, j);
    }
  const double area = p.dx() * p.dx(), beta = 1.0 + 0.5 * p.damping * dt;
  return area * (kinetic + courant2 * courant2 / (16.0 * beta) * cross + courant2 / 4.0 * potential) / (dt * dt);
}

double reference_leapfrog_energy(const RippleParams& p, double dt, const RippleField& f) {
  const int n = p.n;
  const double courant2 = std::pow(p.speed_mps * dt / p.dx(), 2);
  double kinetic = 0, potential = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const size_t k = size_t(j) * n + i;
      const double u = f.h[k] - f.h_prev[k];
      kinetic += u * u;
      potential -= f.h[k] * lap(f.h_prev, n, i, j);
    }
  return p.dx() * p.dx() * (kinetic + courant2 * potential) / (dt * dt);
}

std::vector<double> reference_exact(const RippleParams& p, const std::vector<double>& h0,
                                    const std::vector<double>& v0, double t) {
  const int n = p.n;
  const double norm = std::pow(2.0 / (n + 1), 2);  // sum_i sin^2 = (n + 1) / 2 per axis
  const std::vector<double> hh = sine_transform(sine_transform(h0, n, true), n, false);
  const std::vector<double> vv = sine_transform(sine_transform(v0, n, true), n, false);
  std::vector<double> at(size_t(n) * n);
  for (int l = 0; l < n; ++l)
    for (int m = 0; m < n; ++m) {
      const size_t k = size_t(l) * n + m;
      const double w0 = p.speed_mps * std::sqrt(mode_eigen(p, m + 1) + mode_eigen(p, l + 1));
      at[k] = norm * oscillator(hh[k], vv[k], w0, p.damping, t);
    }
  return sine_transform(sine_transform(at, n, true), n, false);  // the sine matrix is its own inverse up to norm
}

std::vector<double> reference_mode(int n, int m, int l) {
  std::vector<double> f(size_t(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      f[size_t(j) * n + i] = std::sin(kPi * m * (i + 1) / (n + 1)) * std::sin(kPi * l * (j + 1) / (n + 1));
  return f;
}

double adi_omega(const RippleParams& p, double dt, int m, int l) {
  const double s = std::pow(p.speed_mps * dt, 2), A = mode_eigen(p, m), B = mode_eigen(p, l);
  const double c = 1.0 - s * (A + B) / (2.0 * (1.0 + s * A / 4.0) * (1.0 + s * B / 4.0));
  return std::acos(std::clamp(c, -1.0, 1.0)) / dt;
}

double semi_discrete_omega(const RippleParams& p, int m, int l) {
  return p.speed_mps * std::sqrt(mode_eigen(p, m) + mode_eigen(p, l));
}

double continuum_omega(const RippleParams& p, int m, int l) {
  const double len = (p.n + 1) * p.dx();
  return p.speed_mps * kPi * std::sqrt(double(m) * m + double(l) * l) / len;
}

} // namespace snell::water
