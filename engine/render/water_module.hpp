#pragma once
// The water technique: asked whether a scene needs it (water.enabled), it
// builds the scene's wave model once (sines / Gerstner wave sets, or the FFT
// ocean's cascades), the projected grid's passes and the surface pass, and
// each frame declares them for a view: nothing at all when the view's
// frustum misses the water volume. A scene without water builds none of it.
#include "engine/render/executor.hpp"
#include "engine/render/frame_uniforms.hpp"
#include "engine/render/ocean.hpp"
#include "engine/render/ripples.hpp"
#include "engine/render/view.hpp"
#include "engine/scene/scene.hpp"
#include "passes/scene_inputs.hpp"
#include "passes/water_surface_pass.hpp"
#include "water/projected_grid.hpp"
#include "water/sines.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace snell::passes {
class WaterWavesPass;
class WaterGridPass;
class WaterSurfacePass;
}

namespace snell::render {

// The scene's waves as the CPU reference model sees them (water/sines.hpp,
// gerstner.hpp). Scene directions are compass-style (0 = +Z, 90 = +X);
// water::make_wave measures from +X.
std::vector<water::WaveComponent> scene_waves(const scene::Water& w);

class WaterModule {
public:
  static bool needed(const scene::Scene& s) { return s.water.enabled; }
  // warnings: where the wave set was limited (Gerstner steepness).
  // reflection, refraction: whether the composite has the objects' views.
  // cube_faces: the water is also drawn into dynamic cube maps' faces (add_face).
  // mirror_views: and into planar mirrors' views (add_mirror).
  WaterModule(const vk::Context& ctx, Executor& executor, const scene::Scene& scene, VkSampleCountFlagBits samples,
              std::vector<std::string>& warnings, bool reflection = false, bool refraction = false,
              bool cube_faces = false, bool mirror_views = false);
  ~WaterModule();

  // water.ripples: what forces them (the moving objects' waterlines at a
  // time) and how high they may be drawn (the water volume grows by it).
  // Until called, still water.
  void set_ripple_sources(Ripples::Sources sources, double height_bound_m);
  const Ripples* ripples() const { return ripples_.get(); }
  // The frame add_surfaces declared has run: what steps with time (the
  // ripples) counts it as done. Not called for a frame built but not run.
  void commit_frame() {
    if (ripples_) ripples_->commit();
  }

  // The volume the displaced surface stays inside (mean height, reach up, down, sideways).
  const water::WaterVolume& volume() const { return volume_; }
  // A camera at height y may see the surface's underside: it is not above the highest crest (View::may_see_underside).
  bool below_crests(double y) const { return y <= volume_.height_m + volume_.up_m; }

  struct Output {
    bool drawn = false;           // the projected grid met the water volume
    double grid_on_screen = 0;    // fraction of its vertices that land on screen (64x64 sample)
    std::optional<graph::ImageHandle> hdr, depth;  // the targets after the water drew (when drawn)
  };
  // The frame's surface images at time t (the wave set's, centred under
  // `camera`, or the FFT cascades', then the ripples' around it), declared once a frame for every view
  // that draws the water, and their cascades added to `layout`. Culled when
  // no view draws.
  std::vector<passes::SurfaceImages> add_surfaces(graph::Graph& g, const scene::Camera& camera, double t,
                                                  FrameLayout& layout);
  // Declares the water for `view`: projects the grid (into view.grid) and,
  // when it is visible, draws `surfaces` into the geometry targets that
  // `targets` creates or returns, compositing the objects' views that
  // `views` declares (only called then: water_views.hpp), which must be
  // those the module was built with.
  Output add(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& vin, View& view,
             const std::vector<passes::SurfaceImages>& surfaces,
             const std::function<std::pair<graph::ImageHandle, graph::ImageHandle>()>& targets,
             const std::function<passes::WaterViews()>& views = {});
  // The water in a dynamic cube map's face (`view`, square, single-sample):
  // a grid of its own density for the face's size, reflecting the
  // environment only (not the objects' views). Draws over target and depth.
  Output add_face(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& vin, View& view,
                  const std::vector<passes::SurfaceImages>& surfaces, graph::ImageHandle target,
                  graph::ImageHandle depth);
  // The water in a planar mirror's view (`view`: the camera mirrored in the
  // mirror's plane, the frame's size, single-sample): the main view's grid
  // density, reflecting the environment only, drawn over `target` where the
  // stencil of `mask` (kMirrorDepthFormat) holds the mirror's outline.
  // unclipped_proj: the mirrored camera's projection before its near plane
  // was put on the mirror (mirror.hpp), which the grid is projected
  // through: the oblique one differs only in depth, and its tilted far
  // plane does not bound a frustum.
  Output add_mirror(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& vin, View& view,
                    const glm::dmat4& unclipped_proj, const std::vector<passes::SurfaceImages>& surfaces,
                    graph::ImageHandle target, graph::ImageHandle mask);

private:
  void setup_waves(const scene::Scene& scene, std::vector<std::string>& warnings);  // sines / Gerstner
  void setup_ocean(Executor& executor, const scene::Scene& scene);                 // FFT cascades
  void update_waves(double t);

  const vk::Context& ctx_;
  bool gerstner_ = false;
  vk::Buffer waves_;
  std::vector<water::WaveComponent> waves_cpu_;  // sines / Gerstner, steepness-limited, per scene
  std::unique_ptr<passes::WaterWavesPass> waves_pass_;
  std::vector<std::unique_ptr<Ocean>> oceans_;  // FFT: one per cascade
  std::unique_ptr<passes::WaterGridPass> grid_pass_;
  std::unique_ptr<passes::WaterSurfacePass> surface_pass_;
  // The projected grid drawn for a viewport: its vertex counts and triangle list (host-visible, written once).
  struct GridMesh {
    glm::ivec2 dims{0};
    vk::Buffer indices;
    uint32_t index_count = 0;
  };
  GridMesh make_grid_mesh(uint32_t width, uint32_t height) const;
  Output draw(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& vin, View& view,
              const std::vector<passes::SurfaceImages>& surfaces, const GridMesh& mesh,
              const passes::WaterSurfacePass& pass,
              const std::function<std::pair<graph::ImageHandle, graph::ImageHandle>()>& targets,
              const std::function<passes::WaterViews()>& views,
              const std::optional<glm::dmat4>& grid_view_proj = std::nullopt);  // default: the view's
  double grid_spacing_px_ = 8;
  GridMesh grid_;                          // the main view's
  std::vector<GridMesh> face_grids_;       // cube faces', by size
  std::unique_ptr<passes::WaterSurfacePass> face_surface_pass_;  // cube faces: single-sample, environment only
  std::unique_ptr<passes::WaterSurfacePass> mirror_surface_pass_;  // mirrors' views: the same, stencil-tested
  water::WaterVolume volume_{};
  double surface_size_m_ = 0;
  std::unique_ptr<Ripples> ripples_;  // water.ripples: one more cascade, the last
  Ripples::Sources ripple_sources_;
};

} // namespace snell::render
