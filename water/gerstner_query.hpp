#pragma once
// The Gerstner surface's height above a world point (x, z): what a game asks
// for buoyancy. A Gerstner wave moves each grid point p horizontally
// (water/gerstner.hpp):
//   X(p) = p + G(p),  G(p) = sum Q_i A_i D_i cos th_i(p),  th_i = w_i D_i.p + phi_i t,
// so the height over (x, z) is the height of the grid point p with
// X(p) = (x, z), found by inverting X.
//
// X is the gradient of the convex function
//   Psi(p) = |p|^2 / 2 + sum (Q_i A_i / w_i) sin th_i(p) - (x, z).p,
// whose Hessian, X's Jacobian I - sum Q_i w_i A_i D_i D_i^T sin th_i, has
// its eigenvalues in [1 - S, 1 + S] with S = sum |Q_i| w_i A_i <= 1 (the
// steepness limit). So the root is unique, lies within sum |Q_i| A_i of
// (x, z) (the bracket), and:
// - FixedPoint, p <- (x, z) - G(p), is a gradient step on Psi; it contracts
//   the residual by S each step, so it gets stiff as S goes to 1 and stalls
//   at a cusp (S = 1);
// - Newton, p <- p - J^-1 (X(p) - (x, z)), converges quadratically where J
//   is regular. Safeguarded: a full step that does not shrink the residual
//   or leaves the bracket is cut back by a line search along it to where
//   Psi's slope has fallen a hundredfold (the strong Wolfe condition; the
//   slope grows monotonically along the line, so its zero is bracketed),
//   and a singular J (a cusp) takes the steepest descent of Psi instead.
//   A full step shrinks the residual and a cut-back one lowers Psi; it
//   converges at every S <= 1 the tests try (tests/water/
//   test_gerstner_query.cpp), also where the root is a cusp and the fixed
//   point stalls.
// Everything is in double; phi_i t is reduced mod 2 pi first (water/phase),
// so huge times and far points stay accurate.
#include "water/sines.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace snell::water {

struct GerstnerQuery {
  enum class Method { Newton, FixedPoint };
  Method method = Method::Newton;
  int max_iterations = 64;     // steps at most (0: the height at p = (x, z), no inversion)
  double tolerance_m = 1e-9;   // stop when |X(p) - (x, z)| <= this
};

struct GerstnerHeight {
  double height_m = 0;         // the surface's height over (x, z), above the mean plane [m]
  glm::dvec2 source{0.0};      // the grid point p found, X(p) ~ (x, z)
  glm::dvec3 normal{0, 1, 0};  // the surface's unit normal there
  double residual_m = 0;       // |X(p) - (x, z)| at p [m]
  int iterations = 0;          // steps taken
  int line_searches = 0;       // Newton steps that needed the line search
  bool converged = false;      // residual_m <= tolerance_m
};

// `waves` within the steepness limit (limit_steepness; S > 1 + 1e-9 throws
// BadInput naming S, a negative tolerance or iteration count too).
GerstnerHeight gerstner_height_at(const std::vector<WaveComponent>& waves, double x, double z, double t,
                                  const GerstnerQuery& query = {});

} // namespace snell::water
