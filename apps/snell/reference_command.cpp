// snell render with techniques.refraction = reference (see commands.hpp).
#include "apps/snell/commands.hpp"
#include "engine/image/atomic_write.hpp"
#include "engine/image/exr_write.hpp"
#include "engine/image/png_write.hpp"
#include "engine/image/tonemap.hpp"
#include "engine/trace/reference_tracer.hpp"

#include <chrono>
#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace snell::app {

int render_reference(const scene::Scene& scene, const std::filesystem::path& out_dir, int frames) {
  fmt::print(stderr, "snell render: tracing {}x{} at {}x{} samples per pixel on the CPU (reference)\n",
             scene.render.width, scene.render.height, scene.techniques.reference_samples,
             scene.techniques.reference_samples);
  const auto start = std::chrono::steady_clock::now();
  const image::FloatImage img = trace::render_reference(scene);  // checks the scene before any file is written
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::filesystem::create_directories(out_dir);
  for (int i = 0; i < frames; ++i) {
    const auto stem = out_dir / fmt::format("frame-{:04d}", i);
    image::write_exr_rgba(stem.string() + ".exr", img);
    image::write_png_srgb8(stem.string() + ".png", img.width, img.height,
                           image::tonemap_to_srgb8(img, float(scene.render.exposure)));
  }
  nlohmann::json pj;
  pj["device"] = "reference (CPU, double precision)";
  pj["frames"] = frames;
  pj["frame_ms"] = ms;
  pj["timing"] = "wall-clock";
  pj["passes"] = nlohmann::json::array({{{"name", "reference_trace"}, {"queue", "cpu"}, {"gpu_ms", nullptr},
                                         {"cpu_ms", ms}}});
  pj["culled"] = nlohmann::json::array();
  image::write_text_atomically(out_dir / "passes.json", pj.dump(2) + "\n");
  fmt::print("{}: {} frame(s) {}x{} traced on the CPU -> {} ({:.0f} ms)\n", scene.source.string(), frames,
             scene.render.width, scene.render.height, out_dir.string(), ms);
  return 0;
}

} // namespace snell::app
