#pragma once
// Double-precision CPU references for the ripple solver (water/ripples.hpp),
// written apart from it (they share no code with the host tables or the
// shaders):
// - the semi-discrete solution exact in time: the 5-point Laplacian's
//   Dirichlet modes (a 2D discrete sine transform), each a damped
//   oscillator solved in closed form; the "converged run" that time steps
//   are measured against;
// - the ADI Newmark step itself, in double (what the GPU computes in float);
// - the explicit 5-point leapfrog, which needs c dt / dx <= 1/sqrt(2);
// - the discrete energy the undamped ADI step conserves;
// - the dispersion relations: the ADI step's, the semi-discrete one's and
//   the continuum's c |k|.
// Fields are n x n, row-major (index j n + i, i along x, j along z), cell
// (i, j) centred at origin + ((i + 1/2) dx, (j + 1/2) dx); h = 0 outside.
#include "water/ripples.hpp"

#include <glm/vec2.hpp>

#include <vector>

namespace snell::water {

// Two time levels: h at step n and at step n - 1.
struct RippleField {
  std::vector<double> h, h_prev;
};

// eta0 of the sources at cell (i, j) (the same Gaussian as RippleSource says).
double reference_dip(const std::vector<RippleSource>& sources, glm::dvec2 origin, double dx, int i, int j);

// One ADI Newmark step of length dt (sponge included when p.sponge_cells > 0).
void reference_adi_step(const RippleParams& p, double dt, RippleField& f,
                        const std::vector<RippleSource>& sources = {}, glm::dvec2 origin = {0, 0});
// Before a step of dt_new after ones of dt_old: moves h_prev to
// h - (dt_new / dt_old)(h - h_prev), so that the velocity the two levels
// stand for is kept.
void reference_change_step(RippleField& f, double dt_old, double dt_new);
// One explicit leapfrog step (h^{n+1} = 2h - h_prev + s L h, undamped, no sponge).
void reference_leapfrog_step(const RippleParams& p, double dt, RippleField& f);

// The energy the undamped ADI step conserves, and the damped one lowers
// every step, between levels h_prev (n) and h (n + 1), in m^4/s^2 (per cell
// area dx^2), beta = 1 + gamma dt / 2:
//   (|u|^2 + s^2/(16 beta) <Lx Ly u, u>) / dt^2 + c^2/4 <-L (h + h_prev), h + h_prev>.
double reference_adi_energy(const RippleParams& p, double dt, const RippleField& f);
// The leapfrog's conserved energy (|u|^2 / dt^2 + c^2 <-L h, h_prev>), which is
// positive only within the explicit limit.
double reference_leapfrog_energy(const RippleParams& p, double dt, const RippleField& f);

// The semi-discrete solution (5-point Laplacian, exact in time, damping
// gamma, no sponge) at time t from h(0) = h0 and h_t(0) = v0.
std::vector<double> reference_exact(const RippleParams& p, const std::vector<double>& h0,
                                    const std::vector<double>& v0, double t);

// Dirichlet mode (m, l), 1 <= m, l <= n: sin(pi m (i+1)/(n+1)) sin(pi l (j+1)/(n+1)).
std::vector<double> reference_mode(int n, int m, int l);
// Its angular frequency under the undamped ADI step of length dt (the
// analytic dispersion relation of the discretisation), the semi-discrete
// c sqrt(A + B), and the continuum's c |k|, k = pi (m, l) / ((n + 1) dx).
double adi_omega(const RippleParams& p, double dt, int m, int l);
double semi_discrete_omega(const RippleParams& p, int m, int l);
double continuum_omega(const RippleParams& p, int m, int l);

} // namespace snell::water
