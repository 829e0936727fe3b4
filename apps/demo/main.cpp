// snell-demo: the water/glass scene live in a window (GLFW + Vulkan swapchain).
// Exit codes as `snell`: 0 ok, 1 internal error, 2 bad input or unsupported
// device/display, 3 validation messages under --validate.
#include "apps/demo/demo_app.hpp"
#include "engine/core/error.hpp"
#include "engine/core/guarded_main.hpp"
#include "engine/scene/cli_args.hpp"

#include <exception>
#include <fmt/format.h>
#include <string>

#ifndef SNELL_SOURCE_DIR
#error "SNELL_SOURCE_DIR must be defined (the repository root, for scenes/default.json)"
#endif

namespace {

constexpr const char* kControls = R"(controls:
  mouse drag (left or right button)  look around (rotates about the camera position)
  W / S, A / D                       fly forward / back, left / right
  Q / E                              fly up / down
  Shift                              5x speed
  1 / 2 / 3                          water.model sines / gerstner / fft
  F                                  techniques.fresnel: schlick -> exact -> cg
  M                                  render.msaa: 1 <-> 4
  P                                  environment.parameterization: cube -> sphere -> dual-paraboloid -> latlong
  G                                  techniques.refraction (glass): single <-> double
  C                                  the cube maps' update (objects.N.cube_map.update of each object
                                     that has one): every-frame, faces-per-frame:2, once, none
  Esc                                quit
The frame rate and, on a GPU, per-pass GPU milliseconds are shown in the window title and printed once a second.
exit codes: 0 ok, 1 internal error, 2 bad input / unsupported device or display, 3 validation messages (--validate)
)";

int run(int argc, char** argv) {
  using namespace snell;
  cli::Parser p("snell-demo", "Show a snell scene live in a window (Vulkan swapchain, one frame in flight).");
  p.positional("scene", "scene file (JSON); default " SNELL_SOURCE_DIR "/scenes/default.json", false)
      .flag("set", "key.path=value", "override a scene field (JSON value or bare string)", true)
      .flag("device", "NAME|INDEX", "Vulkan device to use (default: best GPU, else lavapipe)")
      .flag("validate", "", "enable the Khronos validation layer with synchronization validation; exit 3 on any message")
      .flag("frames", "N", "present N frames, then exit (for tests); default: run until the window closes")
      .flag("size", "WxH", "window size (default: the scene's render.width x render.height)")
      .flag("frame-log", "FILE", "write one JSON line per presented frame: frame, rss_kib, vulkan_objects (soak run)")
      .flag("press", "KEYS", "press these keys one per presented frame, e.g. FMP3 (for tests; keys as below)")
      .epilog(kControls);
  auto args = p.parse_or_exit(argc, argv);
  demo::DemoOptions o;
  o.scene = args.positional("scene").value_or(SNELL_SOURCE_DIR "/scenes/default.json");
  o.overrides = args.all("set");
  o.device = args.get("device");
  o.validate = args.has("validate");
  if (auto f = args.value("frames")) o.frames = cli::parse_int(*f, "--frames", 1, 1000000);
  if (auto s = args.value("size")) {
    auto size = cli::parse_size(*s);
    o.width = size.width;
    o.height = size.height;
  }
  if (auto f = args.value("frame-log")) o.frame_log = *f;
  if (auto k = args.value("press")) o.press = demo::parse_press(*k);
  demo::DemoApp app(o);
  return app.run();
}

} // namespace

int main(int argc, char** argv) {
  return snell::guarded_main("snell-demo", [&] { return run(argc, argv); });
}
