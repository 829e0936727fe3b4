// The optics-edges family (stiff): the shaders' exact Fresnel reflectance
// and refracted direction (common.glsl, evaluated in float on the device by
// engine/render/optics_probe) at the edges of their domain, against
// engine/optics in double at the exact inputs: grazing incidence from air
// into water (cos_i from 1 to 1e-7), the critical angle from inside the
// water (cos_i within 1e-2 .. 1e-6 of cos_c, either side) and an index of
// 1 + 1e-6 (cos_i 1, 0.1, 1e-3, either way through it). Plotted against
// the distance to the edge; `extra` splits off the evaluation error (at the
// float-rounded inputs) and gives the direction's error.
#include "apps/snell/report/report.hpp"
#include "engine/optics/fresnel.hpp"
#include "engine/optics/refraction.hpp"
#include "engine/render/optics_probe.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace snell::app::report {
namespace {

struct Case {
  std::string series, setting;
  double x;  // distance to the edge
  render::OpticsCase c;
};

// engine/optics: eta there is the far index over the near one.
double fresnel64(double cos_i, double eta) { return optics::fresnel_exact(cos_i, 1.0 / eta); }
glm::dvec2 refract64(double cos_i, double eta) {
  const double sin_i = std::sqrt(std::max(1.0 - cos_i * cos_i, 0.0));
  const auto t = optics::refract({sin_i, -cos_i, 0}, {0, 1, 0}, eta);
  return t ? glm::dvec2(t->x, t->y) : glm::dvec2(0.0);
}
double to_f(double x) { return double(float(x)); }

} // namespace

std::vector<Row> optics_edges_family(Context& c) {
  const double n = 1.333, f0 = std::pow((n - 1) / (n + 1), 2);
  std::vector<Case> cases{{"grazing, into water", "water, normal incidence", 1.0, {1.0, 1.0 / n, f0}}};
  const int last = c.quick ? 4 : 7;
  for (int k = 1; k <= last; k += c.quick ? 3 : 1)
    cases.push_back({"grazing, into water", fmt::format("grazing into water, cos_i = 1e-{}", k), std::pow(10.0, -k),
                     {std::pow(10.0, -k), 1.0 / n, f0}});
  const double cos_c = std::sqrt(1.0 - 1.0 / (n * n));
  for (int k = 2; k <= (c.quick ? 5 : 6); k += c.quick ? 3 : 1)
    for (const double s : {-1.0, 1.0})
      cases.push_back({s < 0 ? "critical, beyond it (TIR)" : "critical, inside the window",
                       fmt::format("critical, from the water, cos_i = cos_c {} 1e-{}", s < 0 ? "-" : "+", k),
                       std::pow(10.0, -k), {cos_c + s * std::pow(10.0, -k), n, f0}});
  for (const double cos_i : {1.0, 0.1, 1e-3})
    for (const double eta : {1.0 / (1.0 + 1e-6), 1.0 + 1e-6})
      cases.push_back({fmt::format("index 1 + 1e-6, cos_i = {}", cos_i),
                       fmt::format("index 1 + 1e-6 ({}), cos_i = {}", eta < 1 ? "into it" : "out of it", cos_i), 1e-6,
                       {cos_i, eta, 0.0}});
  c.progress(fmt::format("optics-edges: {} cases on the device", cases.size()));
  std::vector<render::OpticsCase> in;
  for (const Case& k : cases) in.push_back(k.c);
  const auto t0 = std::chrono::steady_clock::now();
  const auto got = render::probe_optics(c.device, in);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  std::vector<Row> rows;
  for (size_t i = 0; i < cases.size(); ++i) {
    const auto& [series, setting, x, k] = cases[i];
    const render::OpticsResult& r = got[i];
    Row row;
    row.family = "optics-edges";
    row.setting = setting;
    row.error = std::abs(r.fresnel - fresnel64(k.cos_i, k.eta));
    row.error_metric = "|F - F_exact| of the shader's exact Fresnel (float) at the exact inputs";
    row.reference = "the Fresnel equations and Snell's law in double (engine/optics)";
    row.ms = ms;
    row.timing = "wall clock of the one probe dispatch of every case";
    row.x = x;
    row.x_label = "distance to the edge: cos_i (grazing), |cos_i - cos_c| (critical), n - 1 (index)";
    row.is_default = i == 0;
    row.series = series;
    row.extra = {{"fresnel", r.fresnel},
                 {"fresnel_exact", fresnel64(k.cos_i, k.eta)},
                 {"evaluation_error", std::abs(r.fresnel - fresnel64(to_f(k.cos_i), to_f(k.eta)))},
                 {"direction_error", glm::length(r.refracted - refract64(k.cos_i, k.eta))},
                 {"direction_evaluation_error", glm::length(r.refracted - refract64(to_f(k.cos_i), to_f(k.eta)))},
                 {"finite", std::isfinite(r.fresnel) && std::isfinite(r.refracted.x) && std::isfinite(r.refracted.y)}};
    rows.push_back(row);
  }
  return rows;
}

} // namespace snell::app::report
