// The refraction family: techniques.refraction single and double on the GPU
// against the reference ray tracer (engine/trace, double precision, every
// interface's reflection and refraction) on scenes/glass.json: the glass
// sphere and the slab. Error: the sRGB RMSE over the pixels whose camera ray
// meets glass, with the largest error and the fraction over 0.05. Time: the
// GPU frame, and the tracer's wall clock for the reference itself.
#include "apps/snell/report/report.hpp"
#include "engine/core/error.hpp"
#include "engine/image/image_error.hpp"
#include "engine/trace/reference_tracer.hpp"

#include <chrono>
#include <thread>

#include <fmt/format.h>

namespace snell::app::report {
std::vector<Row> refraction_family(Context& c) {
  const auto [w, h] = c.quick ? std::pair(96, 54) : std::pair(320, 180);
  const std::vector<std::string> dims = {fmt::format("render.width={}", w), fmt::format("render.height={}", h)};
  auto glass = [&](const std::string& mode) {
    auto set = dims;
    set.push_back("techniques.refraction=" + mode);
    set.push_back(fmt::format("techniques.reference.samples={}", c.quick ? 2 : 3));
    return bundled_scene("glass", set);
  };
  c.progress(fmt::format("refraction: the reference tracer on scenes/glass.json at {}x{}", w, h));
  const scene::Scene ref_scene = glass("reference");
  const auto t0 = std::chrono::steady_clock::now();
  const image::FloatImage reference = trace::render_reference(ref_scene);
  const double ref_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const trace::TraceScene traced(ref_scene);  // the pixels whose camera ray meets glass
  const std::vector<bool> mask = pixel_mask(ref_scene, [&](const glm::dvec3& eye, const glm::dvec3& d) {
    return traced.intersect(trace::Ray{eye, d}).has_value();
  });
  const std::string metric = "sRGB RMSE over the glass's pixels";
  const std::string reference_name = "the reference ray tracer (engine/trace, double precision)";
  std::vector<Row> rows;
  for (const char* mode : {"single", "double"}) {
    c.progress(fmt::format("refraction: {} on the GPU", mode));
    const Measured m = measure(c.device, glass(mode), c.quick ? 2 : 4);
    const image::ImageError e = image::srgb_error(m.image, reference, 1.0f, mask);
    Row r;
    r.family = "refraction";
    r.setting = mode;
    r.error = e.rmse;
    r.error_metric = metric;
    r.reference = reference_name;
    r.ms = m.frame_ms;
    r.timing = fmt::format("GPU frame ({}, {}x{})", m.timing, w, h);
    r.is_default = std::string(mode) == "single";
    r.extra = {{"max_error", e.max}, {"fraction_over_0.05", e.over_005}, {"pixels", e.pixels},
               {"image_rmse", image::srgb_error(m.image, reference).rmse}};
    rows.push_back(r);
  }
  Row r;
  r.family = "refraction";
  r.setting = "reference";
  r.error = 0;
  r.error_metric = metric;
  r.reference = reference_name;
  r.ms = ref_ms;
  r.timing = fmt::format("CPU wall clock, {} threads", std::max(1u, std::thread::hardware_concurrency()));
  r.extra = {{"samples_per_pixel", ref_scene.techniques.reference_samples * ref_scene.techniques.reference_samples}};
  rows.push_back(r);
  return rows;
}

} // namespace snell::app::report
