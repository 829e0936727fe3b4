// The dynamic cube map family: the mirror ball of scenes/cube-maps.json (the
// gold ball's cube off) at cube resolutions and update policies, over
// frames of moving water with the red box moving at 4 m/s (objects.N.motion:
// a scene where an object moves), and the environment alone. Error: the sRGB RMSE
// over the ball's pixels of the last frame against the ball with the
// largest cube updated every frame (the definition). Time: the
// cube's own passes a frame (0 for once after its first frame, and for the
// environment), the whole frame in `extra`, which on a CPU driver moves
// more from run to run than the cube costs.
#include "apps/snell/report/report.hpp"
#include "engine/image/image_error.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <cmath>

namespace snell::app::report {
std::vector<Row> cube_map_family(Context& c) {
  const auto [w, h] = c.quick ? std::pair(320, 180) : std::pair(1280, 720);
  const int frames = c.quick ? 4 : 8;
  const int full = c.quick ? 128 : 256;
  const std::vector<int> sizes = c.quick ? std::vector<int>{32, 64} : std::vector<int>{32, 64, 128};
  auto ball = [&](const std::string& update, int res) {
    return bundled_scene("cube-maps", {fmt::format("render.width={}", w), fmt::format("render.height={}", h),
                                       fmt::format("objects.0.cube_map.update=\"{}\"", update),
                                       fmt::format("objects.0.cube_map.resolution={}", res),
                                       "objects.1.cube_map.update=\"none\"",
                                       "objects.2.motion.velocity=[0, 0, -4]"});  // the red box moves
  };
  c.progress(fmt::format("cube-maps: the reference, {}^2 every frame, {} frames at {}x{}", full, frames, w, h));
  const scene::Scene ref_scene = ball("every-frame", full);
  const Measured ref = measure(c.device, ref_scene, frames);
  // The pixels whose camera ray meets the ball in front of the camera.
  const glm::dvec3 centre = ref_scene.objects[0].position;
  const double radius = ref_scene.objects[0].radius;
  const std::vector<bool> mask = pixel_mask(ref_scene, [&](const glm::dvec3& eye, const glm::dvec3& d) {
    const glm::dvec3 oc = eye - centre;
    const double b = glm::dot(oc, d), disc = b * b - (glm::dot(oc, oc) - radius * radius);
    return disc > 0 && -b - std::sqrt(disc) > 0;
  });
  const std::string cube = "cube_" + ref_scene.objects[0].name + "/";
  std::vector<Row> rows;
  auto add = [&](const std::string& setting, const Measured& m, bool is_default) {
    const image::ImageError e = image::srgb_error(m.image, ref.image, 1.0f, mask);
    Row r;
    r.family = "cube-maps";
    r.setting = setting;
    r.error = e.rmse;
    r.error_metric = "sRGB RMSE over the mirror ball's pixels, last frame";
    r.reference = fmt::format("the ball's cube at {}^2 updated every frame", full);
    r.ms = m.passes_ms(cube);
    r.timing = fmt::format("the cube's passes a frame ({}, {}x{}), median of frames 2..{}", m.timing, w, h, frames);
    r.is_default = is_default;
    r.extra = {{"frame_ms", m.frame_ms}, {"max_error", e.max}};
    rows.push_back(r);
  };
  for (const int res : sizes)
    for (const char* update : {"every-frame", "faces-per-frame:2", "once"}) {
      c.progress(fmt::format("cube-maps: {}^2 {}", res, update));
      add(fmt::format("{} {}", res, update), measure(c.device, ball(update, res), frames), false);
    }
  c.progress("cube-maps: none (the environment)");
  add("none (the environment)", measure(c.device, ball("none", full), frames), true);  // cube_map.update's default
  add(fmt::format("{} every-frame (the reference)", full), ref, false);
  return rows;
}

} // namespace snell::app::report
