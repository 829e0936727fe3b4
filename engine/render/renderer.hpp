#pragma once
// Renderer: everything a scene needs on the GPU, built once per scene (the
// environment, the background and tone-map passes, and the techniques the
// scene needs: objects_module.hpp, water_module.hpp), and the per-frame render
// graph they declare. Only what the scene needs is declared: a scene without
// water declares no water passes, one without objects no object passes.
#include "engine/image/float_image.hpp"
#include "engine/render/env_cube.hpp"
#include "engine/render/env_param.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/frame_submit.hpp"
#include "engine/scene/scene.hpp"
#include "engine/vk/pipeline.hpp"

#include <glm/vec2.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace snell::passes {
class BackgroundPass;
class TonemapPass;
}

namespace snell::render {

class ObjectsModule;
class DynamicCubes;
class WaterModule;
class WaterView;

struct DisplayTarget {
  VkImage image;
  vk::ImageSpec spec;  // format / size of the swapchain image
  graph::ExternalState initial, final_state;
};

// What building the frame found about the water.
struct FrameWater {
  bool drawn = false;          // the projected grid met the water volume
  double grid_on_screen = 0;   // fraction of its vertices that land on screen (64x64 sample)
};

struct FrameGraph {
  graph::Graph graph;
  graph::CompiledGraph compiled;
  FrameWater water;
};

struct FrameCapture {
  image::FloatImage radiance;  // linear, RGBA float, top row first
  // With Renderer::set_capture_depth: the scene depth (reversed Z: 0 far, 1
  // near), one float a pixel, top row first; empty where nothing wrote depth
  // or it is multisampled.
  std::vector<float> depth;
  std::vector<PassTiming> passes;
  std::vector<std::string> culled;
  PassTimingMode timing = PassTimingMode::None;
  double frame_ms = 0;   // submit to fence, summed over the frame's submissions
  std::string dot;
  nlohmann::json graph_json;
  bool grid_visible = false;        // the projected grid met the water volume
  double grid_on_screen = 0;        // fraction of its vertices that land on screen (64x64 sample)
};

class Renderer {
public:
  Renderer(const vk::Context& ctx, const scene::Scene& scene, VkFormat display_format = VK_FORMAT_R8G8B8A8_UNORM);
  ~Renderer();

  // Builds and compiles the frame at time t (s). With capture, a readback of the
  // HDR radiance is declared; with a display target, tonemap writes into it.
  // objects.N.cube_map: the k-th dynamic cube map (scene order) after the
  // last frame, 6 faces of RGBA (DynamicCubes::read), and its face size.
  std::vector<float> read_dynamic_cube(size_t k);
  uint32_t dynamic_cube_size(size_t k) const;
  // How the dynamic cubes render their faces (engine/render/cube_multiview.hpp):
  // "six passes" or "multiview", and why: the start-up self-test's result, or
  // what ruled multiview out. Empty without dynamic cubes.
  const std::string& cube_faces() const { return cube_faces_; }
  bool cube_faces_multiview() const;
  FrameGraph build_frame(double t, bool capture, const std::optional<DisplayTarget>& display);
  // Writes per-frame constants and records the compiled frame into cmd,
  // which the caller then submits: what a frame moves on (the ripples, the
  // dynamic cubes' update schedules, the prefiltered environment's first
  // filtering) counts the frame as run. A frame only built (a graph dump, a
  // test) leaves them as they were, and so does a capture with one pass timed
  // alone: it runs the frame as the one it is compared with, which then runs again.
  void record(FrameGraph& frame, VkCommandBuffer cmd);
  // Headless: build, record, submit, wait, read back. With PerPassSubmit each
  // pass is its own submission and its gpu_ms is that submission's wall clock.
  // With `alone` (PerPassSubmit only) just that pass is timed, on its own.
  FrameCapture capture(double t, PassTimingMode timing = PassTimingMode::None,
                       std::optional<uint32_t> alone = std::nullopt);

  // Build, record, submit and wait for a frame that ends in `display` (what the
  // demo presents, without the present): no capture, the tonemap pass kept.
  SubmittedFrame display_frame(double t, const DisplayTarget& display, PassTimingMode timing);

  // Captures also read back the scene depth (FrameCapture::depth): for the
  // error report's geometry measurements.
  void set_capture_depth(bool on);

  // Moves the camera for the next build_frame (the demo's fly camera).
  void set_camera(const scene::Camera& camera) { scene_.camera = camera; }

  const std::vector<std::string>& warnings() const { return warnings_; }
  Executor& executor() { return executor_; }

private:
  CubeFaces upload_environment();  // returns the cube as uploaded (the objects' irradiance reads it)
  VkSampleCountFlagBits samples() const;  // render.msaa
  void set_ripple_sources();  // water.ripples: the moving objects force them
  void choose_cube_faces();   // objects.N.cube_map: six passes or multiview (cube_multiview.hpp)
  void commit_frame();        // the frame built last was submitted whole (record())

  const vk::Context& ctx_;
  scene::Scene scene_;
  uint32_t width_, height_;
  Executor executor_;
  vk::UniqueSampler linear_clamp_, linear_repeat_;
  vk::Image environment_;
  vk::Image env_map_;  // environment.parameterization's map (1x1 when it is the cube)
  vk::UniqueSampler env_map_sampler_;
  glm::dvec3 env_mean_{0};
  vk::Buffer uniforms_, view_uniforms_, readback_;
  vk::Buffer depth_readback_;  // set_capture_depth
  bool depth_captured_ = false;  // the last built frame declared capture_depth
  std::unique_ptr<passes::BackgroundPass> background_pass_;
  std::unique_ptr<passes::TonemapPass> tonemap_pass_;
  // The techniques, each only when the scene needs it.
  std::unique_ptr<ObjectsModule> objects_;
  std::unique_ptr<WaterModule> water_;
  std::unique_ptr<WaterView> water_reflection_, water_refraction_;  // the objects seen by the water
  std::unique_ptr<DynamicCubes> cubes_;  // objects.N.cube_map
  std::string cube_faces_;               // how they render their faces, and why
  std::vector<std::string> warnings_;
};

} // namespace snell::render
