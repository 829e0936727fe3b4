#include "water/gerstner_query.hpp"
#include "engine/core/error.hpp"
#include "water/phase.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace snell::water {
namespace {

// One wave with its time phase reduced once for the whole query.
struct Term {
  double k, a, qa, qka;  // w, A, Q A, Q w A
  glm::dvec2 d;
  double phase0;         // phi t mod 2 pi
};

// The horizontal map at p: the residual X(p) - target and the Jacobian.
struct Local {
  glm::dvec2 r;          // X(p) - (x, z)
  double jxx, jxz, jzz;  // dX/dp, symmetric
};

Local local_at(const std::vector<Term>& terms, glm::dvec2 p, glm::dvec2 target) {
  Local l{p - target, 1.0, 0.0, 1.0};
  for (const Term& w : terms) {
    const double th = w.k * glm::dot(w.d, p) + w.phase0;
    const double c = std::cos(th), s = std::sin(th);
    l.r += w.qa * c * w.d;
    const double m = w.qka * s;
    l.jxx -= m * w.d.x * w.d.x;
    l.jxz -= m * w.d.x * w.d.y;
    l.jzz -= m * w.d.y * w.d.y;
  }
  return l;
}

glm::dvec2 residual_at(const std::vector<Term>& terms, glm::dvec2 p, glm::dvec2 target) {
  glm::dvec2 r = p - target;
  for (const Term& w : terms) r += w.qa * std::cos(w.k * glm::dot(w.d, p) + w.phase0) * w.d;
  return r;
}

// The longest step a <= 1 along d from p that stays in the bracket, the
// disc of radius `reach` about the target (p inside it).
double step_in_bracket(glm::dvec2 p, glm::dvec2 d, glm::dvec2 target, double reach) {
  const glm::dvec2 u = p - target;
  const double dd = glm::dot(d, d), ud = glm::dot(u, d), c = glm::dot(u, u) - reach * reach;
  if (dd == 0 || c > 0) return 0;
  const double far = (-ud + std::sqrt(std::max(ud * ud - dd * c, 0.0))) / dd;  // where p + a d leaves the disc
  return std::min(1.0, far);
}

// A step along the descent direction d (r.d < 0) meeting the strong Wolfe
// condition |r(p + a d).d| <= 0.01 |r(p).d|. Psi is convex, so its slope
// along the line, r(p + a d).d, grows with a: bracket its zero in
// [0, a_hi] and close in by regula falsi (Illinois), bisecting when that
// stalls. Returns a (a_hi when the slope is still negative there).
double line_search(const std::vector<Term>& terms, glm::dvec2 p, glm::dvec2 d, glm::dvec2 target, double a_hi,
                   double slope0) {
  const auto slope = [&](double a) { return glm::dot(residual_at(terms, p + a * d, target), d); };
  double lo = 0, f_lo = slope0, hi = a_hi, f_hi = slope(a_hi);
  if (f_hi <= 0) return a_hi;
  int side = 0;
  for (int i = 0; i < 60; ++i) {
    double a = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(a > lo && a < hi) || i % 8 == 7) a = 0.5 * (lo + hi);
    const double f = slope(a);
    if (std::abs(f) <= 0.01 * std::abs(slope0)) return a;
    if (f < 0) {
      lo = a, f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = a, f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  return lo;
}

} // namespace

GerstnerHeight gerstner_height_at(const std::vector<WaveComponent>& waves, double x, double z, double t,
                                  const GerstnerQuery& query) {
  if (query.max_iterations < 0) bad_input("gerstner_height_at: max_iterations = {} is negative", query.max_iterations);
  if (!(query.tolerance_m >= 0)) bad_input("gerstner_height_at: tolerance_m = {} is not >= 0", query.tolerance_m);
  std::vector<Term> terms;
  double steepness = 0, reach = 0;
  for (const auto& w : waves) {
    terms.push_back({w.wavenumber, w.amplitude_m, w.steepness * w.amplitude_m,
                     w.steepness * w.wavenumber * w.amplitude_m, w.direction, reduce_phase(w.phase_rate, t)});
    steepness += std::abs(terms.back().qka);
    reach += std::abs(terms.back().qa);
  }
  if (!(steepness <= 1.0 + 1e-9))
    bad_input("gerstner_height_at: the waves' steepness sum(|Q| w A) = {:.9g} is over 1 (the surface loops and has "
              "no single height; limit_steepness scales it)", steepness);

  const glm::dvec2 target(x, z);
  GerstnerHeight out;
  glm::dvec2 p = target;  // the first guess: no displacement
  Local l = local_at(terms, p, target);
  double res = glm::length(l.r);
  const bool newton = query.method == GerstnerQuery::Method::Newton;
  while (res > query.tolerance_m && out.iterations < query.max_iterations) {
    ++out.iterations;
    if (!newton) {
      p -= l.r;  // the fixed-point step p <- target - G(p) = p - r
    } else {
      // The Newton direction, or the steepest descent of Psi where J is singular (a cusp).
      const double det = l.jxx * l.jzz - l.jxz * l.jxz;  // >= 0 within the limit
      const glm::dvec2 d = det > 1e-14 ? -glm::dvec2(l.jzz * l.r.x - l.jxz * l.r.y, l.jxx * l.r.y - l.jxz * l.r.x) / det
                                       : -l.r;
      const double a_hi = step_in_bracket(p, d, target, reach);
      if (a_hi == 1.0 && glm::length(residual_at(terms, p + d, target)) < res) {
        p += d;  // the full step, quadratic near a regular root
      } else {
        ++out.line_searches;
        p += line_search(terms, p, d, target, a_hi, glm::dot(l.r, d)) * d;
      }
    }
    l = local_at(terms, p, target);
    res = glm::length(l.r);
  }

  // The height and the normal at p (the cross product of X's tangents, as gerstner_eval).
  glm::dvec3 tx(l.jxx, 0.0, l.jxz), tz(l.jxz, 0.0, l.jzz);
  for (const Term& w : terms) {
    const double th = w.k * glm::dot(w.d, p) + w.phase0;
    out.height_m += w.a * std::sin(th);
    const double ka_c = w.k * w.a * std::cos(th);
    tx.y += ka_c * w.d.x;
    tz.y += ka_c * w.d.y;
  }
  out.source = p;
  const glm::dvec3 n = glm::cross(tz, tx);
  out.normal = glm::length(n) > 1e-300 ? glm::normalize(n) : glm::dvec3(0, 1, 0);  // undefined at a cusp's tip
  out.residual_m = res;
  out.converged = res <= query.tolerance_m;
  return out;
}

}  // namespace snell::water
