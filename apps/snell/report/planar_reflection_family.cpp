// The planar-reflection family: water.reflection.resolution 1/4, 1/2 (the
// default) and full on scenes/shallows.json. Error: the sRGB RMSE of the
// frame against the frame with the full-resolution reflection (the issue's
// definition: the technique against itself at full size). Time: the
// water_reflection pass.
#include "apps/snell/report/report.hpp"
#include "engine/image/image_error.hpp"

#include <fmt/format.h>

namespace snell::app::report {

std::vector<Row> planar_reflection_family(Context& c) {
  const auto [w, h] = c.quick ? std::pair(320, 180) : std::pair(1280, 720);
  const int frames = c.quick ? 2 : 4;
  std::map<double, Measured> by;
  for (const double res : {1.0, 0.5, 0.25}) {
    c.progress(fmt::format("planar-reflection: scenes/shallows.json, water.reflection.resolution = {} at {}x{}", res, w, h));
    by[res] = measure(c.device,
                      bundled_scene("shallows", {fmt::format("render.width={}", w), fmt::format("render.height={}", h),
                                                 fmt::format("water.reflection.resolution={}", res)}),
                      frames);
  }
  std::vector<Row> rows;
  for (const double res : {0.25, 0.5, 1.0}) {
    const image::ImageError e = image::srgb_error(by[res].image, by[1.0].image);
    Row r;
    r.family = "planar-reflection";
    r.setting = res == 1.0 ? "full" : res == 0.5 ? "1/2" : "1/4";
    r.error = e.rmse;
    r.error_metric = "sRGB RMSE of the frame";
    r.reference = "the same frame with the reflection at full resolution";
    r.ms = by[res].passes_ms("water_reflection");
    r.timing = fmt::format("water_reflection pass ({}, {}x{})", by[res].timing, w, h);
    r.is_default = res == 0.5;
    r.extra = {{"max_error", e.max}, {"fraction_over_0.05", e.over_005}, {"frame_ms", by[res].frame_ms}};
    rows.push_back(r);
  }
  return rows;
}

} // namespace snell::app::report
