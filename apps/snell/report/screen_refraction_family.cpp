// The screen-refraction family: glass looking through to what is drawn
// behind it (techniques.screen_refraction) at 1 to 8 fixed-point steps along
// each refracted ray, and the environment alone, against the reference ray
// tracer on scenes/looking-through.json (a gold ball behind a glass pane and
// beside a glass ball, double refraction). Error: the sRGB RMSE over the
// pixels whose camera ray first meets glass, against iterations as well as
// the GPU frame's milliseconds.
#include "apps/snell/report/report.hpp"
#include "engine/image/image_error.hpp"
#include "engine/trace/reference_tracer.hpp"

#include <fmt/format.h>

namespace snell::app::report {

std::vector<Row> screen_refraction_family(Context& c) {
  const auto [w, h] = c.quick ? std::pair(96, 54) : std::pair(320, 180);
  auto scene = [&](std::vector<std::string> set) {
    set.push_back(fmt::format("render.width={}", w));
    set.push_back(fmt::format("render.height={}", h));
    set.push_back(fmt::format("techniques.reference.samples={}", c.quick ? 2 : 3));
    return bundled_scene("looking-through", set);
  };
  c.progress(fmt::format("screen-refraction: the reference tracer on scenes/looking-through.json at {}x{}", w, h));
  const scene::Scene ref_scene = scene({"techniques.refraction=reference"});
  const image::FloatImage reference = trace::render_reference(ref_scene);
  const trace::TraceScene traced(ref_scene);
  const std::vector<bool> mask = pixel_mask(ref_scene, [&](const glm::dvec3& eye, const glm::dvec3& d) {
    const auto hit = traced.intersect(trace::Ray{eye, d});
    return hit && traced.surface(hit->object).kind == trace::Surface::Kind::Glass;
  });
  std::vector<int> steps = {0, 1, 2, 3, 5, 8};  // 0: the environment alone
  if (c.quick) steps = {0, 1, 3};
  std::vector<Row> rows;
  for (const int n : steps) {
    const std::string setting = n == 0 ? "environment only" : fmt::format("{} step{}", n, n == 1 ? "" : "s");
    c.progress("screen-refraction: " + setting);
    const Measured m = measure(c.device, scene({n == 0 ? "techniques.screen_refraction=false"
                                                       : fmt::format("techniques.screen_refraction_steps={}", n)}),
                               c.quick ? 2 : 4);
    const image::ImageError e = image::srgb_error(m.image, reference, 1.0f, mask);
    Row r;
    r.family = "screen-refraction";
    r.setting = setting;
    r.error = e.rmse;
    r.error_metric = "sRGB RMSE over the glass's pixels";
    r.reference = "the reference ray tracer (engine/trace, double precision)";
    r.ms = m.frame_ms;
    r.timing = fmt::format("GPU frame ({}, {}x{})", m.timing, w, h);
    r.is_default = n == 3;
    r.extra = {{"steps", n}, {"max_error", e.max}, {"fraction_over_0.05", e.over_005}, {"pixels", e.pixels}};
    rows.push_back(r);
  }
  return rows;
}

} // namespace snell::app::report
