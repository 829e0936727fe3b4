// The Fresnel family: Schlick, the Cg tutorial's bias/scale/power and the
// exact equations, for the water (n = 1.333), glass (1.5) and diamond (2.42),
// and Schlick from the seed's R0 against the exact conductor Fresnel for the
// five metals. Error: the largest and mean |F - F_exact| over the angle of
// incidence (0..90 degrees, 901 angles, in double), and for the water and the
// metals the image RMSE of the scene shaded each way against it shaded
// exactly. Time: the shading pass per megapixel.
#include "apps/snell/report/report.hpp"
#include "engine/core/median.hpp"
#include "engine/image/image_error.hpp"
#include "engine/objects/material_params.hpp"
#include "engine/optics/fresnel.hpp"

#include <cmath>
#include <complex>

#include <fmt/format.h>

namespace snell::app::report {
namespace {

constexpr int kAngles = 901;

struct Curve {
  double max = 0, mean = 0;
};
// |approx - exact| over the angle of incidence.
Curve curve_error(const std::function<double(double)>& approx, const std::function<double(double)>& exact) {
  Curve c;
  for (int i = 0; i < kAngles; ++i) {
    const double cos_i = std::cos(0.5 * M_PI * i / (kAngles - 1));
    const double e = std::abs(approx(cos_i) - exact(cos_i));
    c.max = std::max(c.max, e);
    c.mean += e / kAngles;
  }
  return c;
}

// The Cg form's bias, scale and power nearest the exact curve (least squares
// over the angles; bias and scale in closed form for each power on a grid).
optics::CgFresnel fit_cg(double ior) {
  optics::CgFresnel best;
  double best_se = 1e300;
  for (double p = 1.0; p <= 8.0 + 1e-9; p += 0.05) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i < kAngles; ++i) {
      const double cos_i = std::cos(0.5 * M_PI * i / (kAngles - 1));
      const double x = std::pow(1.0 - cos_i, p), y = optics::fresnel_exact(cos_i, ior);
      sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double n = kAngles, scale = (n * sxy - sx * sy) / (n * sxx - sx * sx), bias = (sy - scale * sx) / n;
    const optics::CgFresnel cg{bias, scale, p};
    double se = 0;
    for (int i = 0; i < kAngles; ++i) {
      const double cos_i = std::cos(0.5 * M_PI * i / (kAngles - 1));
      const double d = optics::fresnel_cg(cos_i, cg) - optics::fresnel_exact(cos_i, ior);
      se += d * d;
    }
    if (se < best_se) best_se = se, best = cg;
  }
  return best;
}

} // namespace

std::vector<Row> fresnel_family(Context& c) {
  const std::string size = c.quick ? "160x90" : "640x360";
  const auto [w, h] = c.quick ? std::pair(160, 90) : std::pair(640, 360);
  const double mpix = w * h / 1e6;
  const int frames = c.quick ? 2 : 4;
  const std::vector<std::string> dims = {fmt::format("render.width={}", w), fmt::format("render.height={}", h)};
  auto with = [&](std::vector<std::string> set) {
    set.insert(set.end(), dims.begin(), dims.end());
    return set;
  };
  // The shading passes under each model: the water (default scene) and the
  // metals, measured in turn `reps` times so that the host's drift lands on
  // every model alike; the median of the repetitions.
  const int reps = c.quick ? 1 : 3;
  std::map<std::string, Measured> water, metals;
  std::map<std::string, std::vector<double>> water_ms, metal_ms_by;
  for (int rep = 0; rep < reps; ++rep)
    for (const char* model : {"schlick", "cg", "exact"}) {
      c.progress(fmt::format("fresnel: the default scene's water with techniques.fresnel = {} at {} ({}/{})", model,
                             size, rep + 1, reps));
      water[model] = measure(c.device, bundled_scene("default", with({fmt::format("techniques.fresnel={}", model)})), frames);
      water_ms[model].push_back(water[model].passes_ms("water_surface") / mpix);
      if (std::string(model) == "cg") continue;  // metals take Schlick's form under cg
      c.progress(fmt::format("fresnel: the metals with techniques.fresnel = {} at {} ({}/{})", model, size, rep + 1, reps));
      metals[model] = measure(c.device, bundled_scene("metals", with({fmt::format("techniques.fresnel={}", model)})), frames);
      metal_ms_by[model].push_back(metals[model].passes_ms("objects_opaque") / mpix);
    }
  const std::string timing = fmt::format("shading pass per megapixel ({}, {}, median of {})", water["exact"].timing,
                                         size, reps);
  const std::string metric = "max |F - F_exact| over the angle of incidence";
  std::vector<Row> rows;
  auto row = [&](std::string setting, const Curve& e, double ms, bool is_default, std::string reference) {
    Row r;
    r.family = "fresnel";
    r.setting = std::move(setting);
    r.error = e.max;
    r.error_metric = metric;
    r.reference = std::move(reference);
    r.ms = ms;
    r.timing = timing;
    r.is_default = is_default;
    r.extra["mean_error"] = e.mean;
    rows.push_back(r);
    return &rows.back();
  };
  const std::string dielectric_ref = "the exact unpolarised Fresnel equations in double (engine/optics)";
  for (const double ior : {1.333, 1.5, 2.42}) {
    auto exact = [ior](double cos_i) { return optics::fresnel_exact(cos_i, ior); };
    const double f0 = optics::reflectance_f0(ior);
    const bool water_ior = ior == 1.333;
    auto ms = [&](const char* model) { return median(water_ms[model]); };
    auto image = [&](const char* model) {
      return image::srgb_error(water[model].image, water["exact"].image).rmse;
    };
    Row* r = row(fmt::format("schlick n={}", ior), curve_error([f0](double x) { return optics::fresnel_schlick(x, f0); }, exact),
                 ms("schlick"), true, dielectric_ref);
    if (water_ior) r->extra["image_rmse_water"] = image("schlick");
    // The scene's cg defaults are Schlick's curve for F0 = 0.02; the fit is the best this form can do.
    const optics::CgFresnel fit = fit_cg(ior);
    r = row(fmt::format("cg n={} fitted (bias {:.4f}, scale {:.3f}, power {:.2f})", ior, fit.bias, fit.scale, fit.power),
            curve_error([fit](double x) { return optics::fresnel_cg(x, fit); }, exact), ms("cg"), false, dielectric_ref);
    if (water_ior) r->extra["image_rmse_water_scene_cg"] = image("cg");
    row(fmt::format("exact n={}", ior), Curve{}, ms("exact"), false, dielectric_ref);
  }
  const std::string metal_ref = "the exact conductor Fresnel of the published n + ik, per channel, in double";
  using M = scene::Material::Metal;
  const std::pair<M, const char*> kMetals[] = {
      {M::Gold, "gold"}, {M::Silver, "silver"}, {M::Copper, "copper"}, {M::Iron, "iron"}, {M::Aluminum, "aluminum"}};
  const double metal_ms = median(metal_ms_by["schlick"]), exact_ms = median(metal_ms_by["exact"]);
  for (const auto& [metal, name] : kMetals) {
    scene::Material m;
    m.type = scene::Material::Type::Metal;
    m.metal = metal;
    const glm::dvec3 r0 = objects::metal_r0(m);
    const auto nk = objects::metal_ior(m);
    Curve worst;
    for (int ch = 0; ch < 3; ++ch) {
      const std::complex<double> eta(nk[ch].x, nk[ch].y);
      const Curve e = curve_error([&](double x) { return optics::fresnel_schlick(x, r0[ch]); },
                                  [&](double x) { return optics::fresnel_exact(x, eta); });
      worst.max = std::max(worst.max, e.max);
      worst.mean = std::max(worst.mean, e.mean);
    }
    Row* r = row(fmt::format("schlick {} (the seed's R0)", name), worst, metal_ms, true, metal_ref);
    r->extra["image_rmse_metals_scene"] = image::srgb_error(metals["schlick"].image, metals["exact"].image).rmse;
  }
  row("exact conductor (metals)", Curve{}, exact_ms, false, metal_ref);
  return rows;
}

} // namespace snell::app::report
