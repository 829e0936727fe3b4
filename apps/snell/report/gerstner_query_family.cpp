// The gerstner-query family (stiff): the height of a Gerstner surface over
// a world point (water/gerstner_query), by the fixed-point iteration and by
// the safeguarded Newton method, after 1 to 64 steps, as the steepness
// S = Q w A of one wave goes to 1 (the worst case: every crest reaches the
// limit at once, and at S = 1 each is a cusp). Error: the largest height
// error over grid points every 2 cm along one wavelength, against their
// height from the forward map in double (water/gerstner.cpp, gerstner_eval:
// the query at X(p) must give p's height). Time: the wall clock of the
// queries, per thousand. Plotted against the steps.
#include "apps/snell/report/report.hpp"
#include "water/gerstner.hpp"
#include "water/gerstner_query.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

namespace snell::app::report {

std::vector<Row> gerstner_query_family(Context& c) {
  using water::GerstnerQuery;
  const int points = c.quick ? 250 : 1000;
  const std::vector<double> steepness = c.quick ? std::vector<double>{0.9, 1.0} : std::vector<double>{0.5, 0.9, 0.99, 1.0};
  const std::vector<int> steps = c.quick ? std::vector<int>{1, 4, 16, 64} : std::vector<int>{1, 2, 4, 8, 16, 32, 64};
  const double t = 2.5;
  std::vector<Row> rows;
  for (const double s : steepness) {
    water::WaveComponent w = water::make_wave(1.0, 20.0, 30.0, 1);
    w.steepness = s / (w.wavenumber * w.amplitude_m);
    // The targets X(p) of grid points p along the wave, and their heights.
    std::vector<glm::dvec3> truth;
    for (int i = 0; i < points; ++i) {
      const glm::dvec2 p = (20.0 * i / points) * w.direction + glm::dvec2(0.3, -0.2);
      truth.push_back(water::gerstner_eval({w}, p.x, p.y, t).position);
    }
    c.progress(fmt::format("gerstner-query: S = {}", s));
    for (const auto method : {GerstnerQuery::Method::FixedPoint, GerstnerQuery::Method::Newton})
      for (const int k : steps) {
        GerstnerQuery q;
        q.method = method;
        q.max_iterations = k;
        double worst = 0;
        int unconverged = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (const glm::dvec3& x : truth) {
          const water::GerstnerHeight h = water::gerstner_height_at({w}, x.x, x.z, t, q);
          worst = std::max(worst, std::abs(h.height_m - x.y));
          unconverged += !h.converged;
        }
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        const bool newton = method == GerstnerQuery::Method::Newton;
        Row r;
        r.family = "gerstner-query";
        r.setting = fmt::format("{} S={} k={}", newton ? "newton" : "fixed-point", s, k);
        r.error = worst;
        r.error_metric = "max |height error| (m) over one wavelength of a wave A = 1 m, 20 m long";
        r.reference = "the heights of the grid points from the forward map in double (gerstner_eval)";
        r.ms = ms * 1000.0 / points;
        r.timing = "wall clock per thousand queries";
        r.x = k;
        r.x_label = "steps at most";
        r.is_default = newton && k == GerstnerQuery{}.max_iterations;  // the library's defaults
        r.series = fmt::format("{} S={}", newton ? "newton" : "fixed point", s);
        r.extra = {{"steepness", s}, {"unconverged_fraction", double(unconverged) / points}};
        rows.push_back(r);
      }
  }
  return rows;
}

} // namespace snell::app::report
