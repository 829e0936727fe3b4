// The renders a family measures, and the bundled scenes they use.
#include "apps/snell/report/report.hpp"
#include "engine/core/error.hpp"
#include "engine/core/median.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/renderer.hpp"
#include "engine/scene/scene.hpp"

#include <filesystem>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace snell::app::report {

scene::Scene bundled_scene(const std::string& name, const std::vector<std::string>& overrides) {
  const std::filesystem::path file = std::filesystem::path(SNELL_SOURCE_DIR) / "scenes" / (name + ".json");
  if (!std::filesystem::exists(file))
    bad_input("snell report: the bundled scene {} is missing (this program reads the scenes of the source tree "
              "it was built from)", file.string());
  return scene::load_scene(file, overrides);
}

std::vector<bool> pixel_mask(const scene::Scene& s,
                             const std::function<bool(const glm::dvec3& eye, const glm::dvec3& dir)>& hit) {
  const int w = s.render.width, h = s.render.height;
  const auto cam = render::camera_matrices(s.camera, double(w) / h);
  const glm::dmat4 inv = glm::inverse(cam.view_proj);
  std::vector<bool> mask(size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::dvec4 p = inv * glm::dvec4(2.0 * (x + 0.5) / w - 1.0, 2.0 * (y + 0.5) / h - 1.0, 0.5, 1.0);
      mask[size_t(y) * w + x] = hit(cam.position, glm::normalize(glm::dvec3(p) / p.w - cam.position));
    }
  return mask;
}

double Measured::passes_ms(const std::string& prefix) const {
  std::vector<double> per_frame;
  for (const auto& frame : passes) {
    double sum = 0;
    for (const auto& [name, ms] : frame)
      if (name.compare(0, prefix.size(), prefix) == 0) sum += ms;
    per_frame.push_back(sum);
  }
  return median(per_frame);
}

Measured measure(const vk::Context& device, const scene::Scene& s, int frames) {
  render::Renderer r(device, s);
  const auto timing = render::profiling_mode_for(device);
  Measured m;
  m.timing = render::to_string(timing);
  std::vector<double> frame_ms;
  for (int i = 0; i < frames; ++i) {
    auto f = r.capture(i / 30.0, timing);
    if (i > 0 || frames == 1) {
      frame_ms.push_back(f.frame_ms);
      std::map<std::string, double> by_name;
      for (const auto& p : f.passes) by_name[p.name] += p.gpu_ms;
      m.passes.push_back(std::move(by_name));
    }
    if (i + 1 == frames) m.image = std::move(f.radiance);
  }
  // The frame's time from whole frames, one submission each (per-pass
  // submissions add a wake-up of the driver's threads per pass on CPU drivers).
  if (timing == render::PassTimingMode::PerPassSubmit) {
    frame_ms.clear();
    for (int i = 0; i < std::max(frames - 1, 1); ++i)
      frame_ms.push_back(r.capture((frames + i) / 30.0, render::whole_frame_mode_for(device)).frame_ms);
  }
  m.frame_ms = median(frame_ms);
  return m;
}

} // namespace snell::app::report
