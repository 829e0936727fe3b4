// The phase-time family (stiff): scenes/fft-ocean.json's whole frame at
// t = 1e3, 1e5, 1e7 and 1e9 s (plus 0.37 s) against the same frame at
// t mod T, T the ocean's loop period (its frequencies are quantised to T and
// its phases reduced mod 2 pi in double, water/phase), so the two must be
// the same picture. Error: the sRGB RMSE between them; a frame whose time
// were narrowed to float before the phases would differ from t = 1e4 s on.
// Time: the frame at t, one submission.
#include "apps/snell/report/report.hpp"
#include "engine/core/error.hpp"
#include "engine/image/image_error.hpp"
#include "engine/render/ocean.hpp"
#include "engine/render/renderer.hpp"

#include <cmath>

#include <fmt/format.h>

namespace snell::app::report {

std::vector<Row> phase_time_family(Context& c) {
  const auto [w, h] = c.quick ? std::pair(160, 90) : std::pair(640, 360);
  const auto s = bundled_scene("fft-ocean", {fmt::format("render.width={}", w), fmt::format("render.height={}", h)});
  if (s.water.cascades != 1)
    fail(ErrorKind::Internal, "phase-time: scenes/fft-ocean.json has {} cascades; each loops on its own period",
         s.water.cascades);
  const double period = render::ocean_loop_period(render::ocean_params(s.water));
  render::Renderer r(c.device, s);
  std::vector<Row> rows;
  for (int k = 3; k <= 9; k += c.quick ? 6 : 2) {
    const double t = std::pow(10.0, k) + 0.37, wrapped = std::fmod(t, period);
    c.progress(fmt::format("phase-time: scenes/fft-ocean.json at t = 1e{} s and t mod T = {:.3f} s ({}x{})", k,
                           wrapped, w, h));
    const auto at = r.capture(t), at_wrapped = r.capture(wrapped);
    const image::ImageError e = image::srgb_error(at.radiance, at_wrapped.radiance);
    Row row;
    row.family = "phase-time";
    row.setting = fmt::format("t = 1e{} s", k);
    row.error = e.rmse;
    row.error_metric = "sRGB RMSE of the frame at t against the frame at t mod T";
    row.reference = fmt::format("the same frame at t mod T, T = {:.3f} s the ocean's loop period", period);
    row.ms = at.frame_ms;
    row.timing = fmt::format("the frame at t, one submission ({}x{})", w, h);
    row.x = t;
    row.x_label = "t (s)";
    row.is_default = k == 3;
    row.extra = {{"max_error", e.max}, {"loop_period_s", period}, {"t_mod_T", wrapped}};
    rows.push_back(row);
  }
  return rows;
}

} // namespace snell::app::report
