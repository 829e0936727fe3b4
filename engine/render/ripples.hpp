#pragma once
// The interactive ripples technique (water.ripples): asked whether a scene
// needs it (water with ripples enabled), it owns the ripple solver's state
// (water/ripples.hpp: two time levels of an n x n height field around the
// camera, two device buffers that alternate as a step's input and output)
// and each frame declares the steps that bring the field to the frame's
// time (passes/ripples_pass.hpp), forced by the sources the caller gives
// for each step's time (the moving objects' waterlines), and the field as
// one more surface cascade, added to the ocean's or the waves'.
//
// Time: a frame at t takes ceil((t - t_prev) / time_step_s) equal steps, at
// most kMaxStepsPerFrame (longer steps are still stable, only less
// accurate). The first frame, a frame earlier than the last, or one more
// than max(warmup_s, 1 s) after it starts from water at rest at
// t - warmup_s (the dips the sources then hold down, so that the objects
// already in the water do not strike it like drops) and takes up to
// SNELL_MAX_RIPPLE_STEPS steps to t, so a single headless frame already
// shows the wake. A frame at the same time takes none. When the step
// changes length, the older level is moved so that the velocity it stands
// for stays the same (RippleStepGpu::history).
//
// Placement: the grid is centred on the camera snapped to whole cells; when
// the camera moves, the frame's first step reads the state shifted by the
// cells it moved (what leaves the grid is lost, what enters is still water).
// The state is imported as an output, so the steps run in every frame, also
// when no view draws the water.
#include "engine/render/executor.hpp"
#include "engine/scene/scene.hpp"
#include "engine/vk/memory.hpp"
#include "passes/water_waves_pass.hpp"
#include "water/ripples.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace snell::passes {
class RipplesPass;
}

namespace snell::render {

water::RippleParams ripple_params(const scene::Water& w);

class Ripples {
public:
  static bool needed(const scene::Scene& s) { return s.water.enabled && s.water.ripples.enabled; }
  static constexpr int kMaxStepsPerFrame = 4;
  // height_bound_m: the drawn field is clamped to +- this (the water volume's margin).
  Ripples(const vk::Context& ctx, const water::RippleParams& params, double time_step_s, double warmup_s,
          double height_bound_m);
  ~Ripples();

  // The sources at time t (world units); more than kMaxRippleSources: the nearest to the grid's centre.
  using Sources = std::function<std::vector<water::RippleSource>(double t)>;
  // Declares what advances the field to time t with the grid around
  // camera_xz; returns it as a cascade. The field counts as advanced only
  // once commit() says the frame ran (the renderer calls it after the
  // submit): a frame built and never run, or run one pass at a time, leaves
  // the field, its time and its grid as they were.
  passes::SurfaceImages add(graph::Graph& g, double t, glm::dvec2 camera_xz, const Sources& sources);
  void commit();

  // For tests: `count` steps of dt from the current state, the grid where it
  // is, counted as run at once (run the graph before the next call).
  void add_steps(graph::Graph& g, double dt, int count, const std::vector<water::RippleSource>& sources = {});
  // The state (h at the last step, h one step before), n x n each, row-major.
  void set_state(Executor& executor, const std::vector<float>& h, const std::vector<float>& h_prev);
  std::pair<std::vector<float>, std::vector<float>> read_state(Executor& executor) const;

  const water::RippleParams& params() const { return params_; }
  glm::dvec2 centre() const;  // world (x, z) of the grid's centre (as committed)
  double height_bound() const { return height_bound_; }
  void set_height_bound(double m) { height_bound_ = m; }
  int steps_last_frame() const { return now_.steps_last_frame; }

private:
  struct Step {
    double t = 0;  // the time whose sources force it
    glm::ivec2 shift{0};
  };
  // Where the field stands: what the state buffers hold, for which time and grid.
  struct Clock {
    int current = 0;        // the state buffer holding the latest step
    bool valid = false;     // the state buffers hold a field (else the next frame starts at rest)
    std::optional<double> t_prev;
    glm::i64vec2 centre_cells{0};  // the grid's centre in whole cells of the world
    int steps_last_frame = 0;
    double last_dt = 0;     // the last step's length; 0: the field is at rest (or was set), any step fits
  };
  glm::dvec2 centre_of(const Clock& c) const;
  // Writes the host buffers and declares the steps from `c`, first the water
  // at rest under the sources at time *rest when given; advances `c`.
  graph::BufferHandle declare(graph::Graph& g, Clock& c, double dt, const std::vector<Step>& steps,
                              std::optional<double> rest, const Sources& sources);

  const vk::Context& ctx_;
  water::RippleParams params_;
  double time_step_s_, warmup_s_, height_bound_;
  std::unique_ptr<passes::RipplesPass> pass_;
  vk::Buffer state_[2], frame_, lines_;
  Clock now_;                     // as the last committed frame left it
  std::optional<Clock> pending_;  // as the frame add() declared will leave it
  graph::BufferHandle frame_h_, lines_h_;
};

} // namespace snell::render
