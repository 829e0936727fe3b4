#pragma once
// Interactive ripples: the damped, forced height-field wave equation
//   h_tt + gamma h_t = c^2 lap(h - eta0)
// on an n x n grid of cells of side dx = size_m / n around the camera, with
// h = 0 on the ghost cells outside it (Dirichlet), an absorbing sponge along
// its edge (the open boundary), and eta0 the hydrostatic dip under each
// moving object's waterline (RippleSource: the surface a resting pressure
// holds down; the linear shallow-water equations with surface pressure give
// exactly this form, c^2 = g d).
//
// The time step is the factored (ADI) Newmark scheme with theta = 1/4 for
// d = h^{n+1} - 2 h^n + h^{n-1} and L = Lx + Ly the 5-point Laplacian:
//   (I - a dx^2 Lx)(I - a dx^2 Ly) d = (s L (h^n - eta0) - gamma dt (h^n - h^{n-1})) / beta,
//   s = (c dt)^2, beta = 1 + gamma dt / 2, a = s / (4 beta dx^2),
// one tridiagonal solve per row, then per column. Without damping it
// conserves, for any dt, the discrete energy
//   E = |u|^2 + s^2/16 <Lx Ly u, u> + s/4 <-L (h^{n+1} + h^n), h^{n+1} + h^n>,  u = h^{n+1} - h^n,
// a sum of non-negative terms, so it is unconditionally stable, where the
// explicit 5-point leapfrog needs c dt / dx <= 1/sqrt(2) (explicit_limit_s).
// Each Dirichlet mode sin(pi m (i+1)/(n+1)) sin(pi l (j+1)/(n+1)) evolves
// as cos(w n dt) with (discrete_omega)
//   cos(w dt) = 1 - s (A + B) / (2 (1 + s A / 4)(1 + s B / 4)),
//   A = 4 sin^2(pi m / (2 (n+1))) / dx^2, B likewise for l.
// This file holds what the host computes for a step (the GPU does the
// rest: passes/ripples_pass.hpp); water/ripples_reference.hpp holds the
// double-precision references, which share no code with it.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <vector>

namespace snell::water {

struct RippleParams {
  int n = 256;               // cells a side
  double size_m = 64;        // side of the square grid
  double speed_mps = 2.0;    // wave speed c
  double damping = 0.2;      // gamma [1/s]: amplitude decays as exp(-gamma t / 2)
  int sponge_cells = 16;     // width of the absorbing edge (0: a reflecting wall)
  double dx() const { return size_m / n; }
};

// The largest stable step of the explicit 5-point leapfrog: dx / (c sqrt 2) [s].
double explicit_limit_s(const RippleParams& p);

// The constants of one step of length dt.
struct RippleStep {
  double dt = 0;
  double courant2 = 0;  // s / dx^2 = (c dt / dx)^2
  double a = 0;         // the tridiagonal's off-diagonal is -a, its diagonal 1 + 2a
  double gamma_dt = 0;  // gamma dt
  double inv_beta = 1;  // 1 / (1 + gamma dt / 2)
};
RippleStep ripple_step(const RippleParams& p, double dt);

// Per cell index i (rows and columns alike), for a step of length dt:
// x: c'_i and y: 1 / m_i of the Thomas algorithm for the n x n tridiagonal
// [-a, 1 + 2a, -a] (diagonally dominant: |c'| < 1, no pivoting), z: the
// sponge's factor sigma_i in (0, 1] (both time levels of cell (i, j) are
// multiplied by sigma_i sigma_j after each step), w: 0.
std::vector<glm::vec4> ripple_line_table(const RippleParams& p, const RippleStep& s);

// The sponge: cells within sponge_cells of an edge damp at
// gamma_s (1 - d / w)^2, d the cells to the edge, gamma_s = kSpongeStrength c / (w dx).
inline constexpr double kSpongeStrength = 6.0;
double sponge_factor(const RippleParams& p, int i, double dt);

// What a moving object presses into the water: a Gaussian dip
// eta0(x) = -depth_m exp(-|x - centre|^2 / radius_m^2), cut off beyond 3 radii.
struct RippleSource {
  glm::dvec2 centre{0};  // world (x, z) [m]
  double radius_m = 0.5;
  double depth_m = 0.1;
};
inline constexpr double kSourceCutoff = 3.0;  // radii
inline constexpr int kMaxRippleSources = 8;

// The dip a body bounded by the sphere (centre, radius) holds down where it
// crosses the water level (y = level): a Gaussian of 0.7 times its
// waterline's radius a, strength x min(draft, a) deep; none when the sphere
// does not reach the level.
std::optional<RippleSource> waterline_dip(const glm::dvec3& centre, double radius, double level, double strength);

// The ripple field is clamped to +-kHeightBoundFactor x the deepest source's
// depth (at least kMinHeightBound_m), so the projected grid's water volume
// bounds it.
inline constexpr double kHeightBoundFactor = 2.0;
inline constexpr double kMinHeightBound_m = 0.05;
// That bound for bodies whose largest bounding radius is `largest_radius`.
double ripple_height_bound(double largest_radius, double strength);

} // namespace snell::water
