#pragma once
// DemoApp: the live window. Owns the GLFW window, the Vulkan context with a
// surface and swapchain, one frame in flight (fence + acquire semaphore, a
// render-finished semaphore per swapchain image), the fly camera and the
// per-scene Renderer, rebuilt on resize and on a water-model switch.
#include "apps/demo/fly_camera.hpp"
#include "apps/demo/glfw_window.hpp"
#include "apps/demo/pass_stats.hpp"
#include "apps/demo/surface.hpp"
#include "apps/demo/swapchain.hpp"
#include "engine/render/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "engine/vk/context.hpp"

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace snell::demo {

struct DemoOptions {
  std::filesystem::path scene;
  std::vector<std::string> overrides;  // --set key=value, in order
  std::string device;                  // --device
  bool validate = false;               // --validate
  int frames = 0;                      // --frames: 0 = until the window closes
  int width = 0, height = 0;           // --size: 0 = the scene's render.width/height
  std::filesystem::path frame_log;     // --frame-log: one JSON line per presented frame ("" = none)
  std::vector<int> press;              // --press: GLFW keys pressed one per presented frame (for tests)
};

// --press text -> GLFW keys: the digits 1-3 and the letters F, M, P (either case).
std::vector<int> parse_press(const std::string& text);

class DemoApp {
public:
  explicit DemoApp(const DemoOptions& options);
  ~DemoApp();
  DemoApp(const DemoApp&) = delete;
  DemoApp& operator=(const DemoApp&) = delete;

  // Runs until the window closes (or --frames frames were presented).
  // Returns the exit code: 0, or 3 with --validate if any message was reported.
  int run();

private:
  scene::Scene make_scene() const;
  void rebuild_renderer();
  // Sets a scene field the keys toggle (water.model, techniques.fresnel,
  // render.msaa, environment.parameterization) and rebuilds the renderer; on
  // failure the previous value stays.
  void switch_setting(const std::string& field, const std::string& value);
  void cycle_setting(const std::string& field, const std::vector<std::string>& values);
  std::string settings_line() const;  // "sines, schlick, msaa 1, cube"
  void recreate_swapchain();
  void handle_input(const InputEvents& events, double dt);
  bool draw_frame(double t);  // false if no image was presented
  void collect_timings();
  void report(double now_s);

  DemoOptions opts_;
  scene::Scene initial_;
  GlfwLibrary glfw_;
  Window window_;
  vk::Context ctx_;
  Surface surface_;
  Swapchain swapchain_;
  vk::UniqueCommandPool pool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;  // freed with pool_
  vk::UniqueSemaphore image_available_;
  vk::UniqueFence in_flight_;
  FlyCamera camera_;
  // The live values of the toggled fields, applied over the scene file and --set.
  std::map<std::string, std::string> live_;
  // live_'s key for the cube maps' update policy (objects.N.cube_map.update of each of cube_objects_).
  static constexpr const char* kCubePolicy = "cube maps";
  std::vector<size_t> cube_objects_;  // the objects the scene gives a cube map
  std::unique_ptr<render::Renderer> renderer_;

  bool need_recreate_ = false;
  bool timings_pending_ = false;  // the last submit's timestamps are not read yet
  bool camera_dirty_ = false;
  PassStats stats_;
  double last_report_s_ = 0;
  int presented_ = 0, presented_at_report_ = 0;
  std::chrono::steady_clock::time_point start_;
};

} // namespace snell::demo
