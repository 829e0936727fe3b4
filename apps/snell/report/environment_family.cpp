// The environment parameterization family at equal memory: the cube, the
// seed's sphere map, the dual paraboloid and the lat-long, each given the
// same bytes (environment.map_kib: 96, 384 and 1536 KiB, a 32^2, 64^2 and
// 128^2 cube), reflected by a mirror sphere in the Kerner lat-long map.
// Error: the sRGB RMSE over the sphere's pixels against the reference
// tracer, which looks the source EXR up bilinearly in double precision.
// Time: the objects' pass, where the lookup is.
#include "apps/snell/report/report.hpp"
#include "engine/image/image_error.hpp"
#include "engine/trace/reference_tracer.hpp"

#include <fmt/format.h>

namespace snell::app::report {

std::vector<Row> environment_family(Context& c) {
  const auto [w, h] = c.quick ? std::pair(160, 90) : std::pair(480, 270);
  const std::vector<int> budgets = c.quick ? std::vector<int>{96, 1536} : std::vector<int>{96, 384, 1536};
  auto scene = [&](std::vector<std::string> set) {
    set.push_back(fmt::format("render.width={}", w));
    set.push_back(fmt::format("render.height={}", h));
    set.push_back("camera.position=[0,1,-3.2]");
    set.push_back("camera.target=[0,1,0]");
    set.push_back(R"(objects=[{"name":"ball","shape":"sphere","radius":1,"position":[0,1,0],"material":{"type":"mirror"}}])");
    return bundled_scene("glass", set);
  };
  c.progress(fmt::format("environment: the reference tracer, a mirror ball in the Kerner map at {}x{}", w, h));
  const scene::Scene ref_scene = scene({"techniques.refraction=reference",
                                        fmt::format("techniques.reference.samples={}", c.quick ? 2 : 3)});
  const image::FloatImage reference = trace::render_reference(ref_scene);
  const trace::TraceScene traced(ref_scene);
  const std::vector<bool> mask = pixel_mask(ref_scene, [&](const glm::dvec3& eye, const glm::dvec3& d) {
    return traced.intersect(trace::Ray{eye, d}).has_value();
  });
  std::vector<Row> rows;
  for (const int kib : budgets)
    for (const char* param : {"cube", "sphere", "dual-paraboloid", "latlong"}) {
      c.progress(fmt::format("environment: {} in {} KiB", param, kib));
      const Measured m = measure(c.device,
                                 scene({fmt::format("environment.parameterization={}", param),
                                        fmt::format("environment.map_kib={}", kib)}),
                                 c.quick ? 2 : 4);
      const image::ImageError e = image::srgb_error(m.image, reference, 1.0f, mask);
      Row r;
      r.family = "environment";
      r.setting = fmt::format("{} {} KiB", param, kib);
      r.error = e.rmse;
      r.error_metric = "sRGB RMSE over the mirror ball's pixels";
      r.reference = "the reference tracer: the source EXR looked up bilinearly in double";
      r.ms = m.passes_ms("objects_opaque");
      r.timing = fmt::format("objects_opaque pass ({}, {}x{})", m.timing, w, h);
      r.is_default = std::string(param) == "cube" && kib == 1536;  // the Kerner cube's natural size is 128^2
      r.extra = {{"max_error", e.max}, {"fraction_over_0.05", e.over_005}};
      rows.push_back(r);
    }
  return rows;
}

} // namespace snell::app::report
