// The projected-grid density family: water.grid_spacing_px (about the pixels
// between grid vertices on screen) on the default scene's sum of sines.
// Error: the RMS relative distance error of the rasterized surface, read back
// from the depth buffer, against the exact displaced surface (the waves in
// double, water/sines.hpp), found by a CPU ray march through the pixel's
// centre, on every fourth pixel in each direction whose point lies within
// 60 m of the camera (inside the wave images' unfaded region, so that only
// the grid's and the images' sampling are measured). Time: the grid's
// passes (water_grid and water_surface).
#include "apps/snell/report/report.hpp"
#include "engine/core/error.hpp"
#include "engine/core/median.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/renderer.hpp"
#include "engine/render/water_module.hpp"
#include "water/sines.hpp"
#include "water/surface_march.hpp"

#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace snell::app::report {

std::vector<Row> grid_family(Context& c) {
  const auto [w, h] = c.quick ? std::pair(320, 180) : std::pair(1280, 720);
  const std::vector<int> spacings = c.quick ? std::vector<int>{4, 8, 16} : std::vector<int>{2, 4, 8, 16, 32};
  const double t = 0.0;
  std::vector<Row> rows;
  for (const int spacing : spacings) {
    c.progress(fmt::format("grid: water.grid_spacing_px = {} at {}x{}", spacing, w, h));
    const scene::Scene s = bundled_scene("default", {fmt::format("render.width={}", w), fmt::format("render.height={}", h),
                                                     fmt::format("water.grid_spacing_px={}", spacing)});
    if (s.water.model != scene::Water::Model::Sines)
      bad_input("snell report: grid: scenes/default.json's water is not the sum of sines this family integrates");
    const auto waves = render::scene_waves(s.water);
    render::Renderer r(c.device, s);
    r.set_capture_depth(true);
    const auto timing = render::profiling_mode_for(c.device);
    std::vector<double> ms;
    render::FrameCapture f;
    for (int i = 0; i < (c.quick ? 2 : 4); ++i) {
      f = r.capture(t, timing);  // the same time each frame: the last frame's depth is measured
      double sum = 0;
      for (const auto& p : f.passes)
        if (p.name == "water_grid" || p.name == "water_surface") sum += p.gpu_ms;
      if (i > 0) ms.push_back(sum);
    }
    if (f.depth.empty()) bad_input("snell report: grid: the default scene drew no depth");
    const auto cam = render::camera_matrices(s.camera, double(w) / h);
    const glm::dmat4 inv = glm::inverse(cam.view_proj);
    double se = 0, worst = 0;
    size_t n = 0;
    for (int y = 2; y < h; y += 4)
      for (int x = 2; x < w; x += 4) {
        const float z = f.depth[size_t(y) * w + x];
        if (z <= 0.0f) continue;  // the sky
        const glm::dvec2 ndc(2.0 * (x + 0.5) / w - 1.0, 2.0 * (y + 0.5) / h - 1.0);
        const glm::dvec4 q = inv * glm::dvec4(ndc, double(z), 1.0);
        const double gpu = glm::length(glm::dvec3(q) / q.w - cam.position);
        const glm::dvec4 far = inv * glm::dvec4(ndc, 0.5, 1.0);
        const glm::dvec3 d = glm::normalize(glm::dvec3(far) / far.w - cam.position);
        const auto exact = water::march_to_surface(
            [&](double px, double pz) { return water::sines_height(waves, px, pz, t); }, cam.position, d,
            2.0 * gpu + 10.0);
        if (!exact) continue;
        const glm::dvec3 p = cam.position + *exact * d;
        if (std::hypot(p.x - cam.position.x, p.z - cam.position.z) > 60.0) continue;
        const double e = (gpu - *exact) / *exact;
        se += e * e;
        worst = std::max(worst, std::abs(e));
        ++n;
      }
    if (n < 50) bad_input("snell report: grid: only {} pixels of water within 60 m to measure", n);
    Row row;
    row.family = "grid";
    row.setting = fmt::format("spacing {} px", spacing);
    row.error = std::sqrt(se / double(n));
    row.error_metric = "RMS relative distance error of the rasterized water";
    row.reference = "the exact sum of sines in double, ray-marched per pixel";
    row.ms = median(ms);
    row.timing = fmt::format("water_grid + water_surface ({}, {}x{})", render::to_string(timing), w, h);
    row.is_default = spacing == 8;
    row.extra = {{"max_relative_error", worst}, {"pixels", n}};
    rows.push_back(row);
  }
  return rows;
}

} // namespace snell::app::report
