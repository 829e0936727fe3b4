#pragma once
// The dynamic cube maps technique (objects.N.cube_map): asked whether a scene
// needs it (an object's cube_map.update is not "none"), it owns one cube per such object
// (RGBA32F, cube_map.resolution a side) and each frame declares the faces its
// update policy renders (engine/scene/cube_update.hpp): per face
// cube_<name>/<face>/..., the scene without the object seen from its centre
// (the passes that `draw_face` declares: the other objects, the water, the
// sky and the blended objects over them) into a square target, copied into
// the face's layer, whose mips are then blitted down to 1x1 (the lookups
// filter by the pixel's footprint, and a metal's roughness picks a level).
// The cube is graph
// history, so the faces not rendered keep earlier frames' content, and a
// frame that renders none declares nothing for it: a static scene with
// "once" pays nothing after its first frame. The object's metal, mirror and
// glass parts then reflect and refract the cube instead of the environment
// (ObjectDraw::cube, shaders/object.frag). A scene without cube maps builds
// none of it.
#include "engine/render/executor.hpp"
#include "engine/render/view.hpp"
#include "engine/scene/cube_update.hpp"
#include "engine/scene/scene.hpp"
#include "engine/vk/memory.hpp"
#include "passes/scene_inputs.hpp"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace snell::render {

class DynamicCubes {
public:
  static bool needed(const scene::Scene& s);
  // The objects (objects.N) with a cube map, in scene order: cube slot k is the k-th.
  static std::vector<uint32_t> owners(const scene::Scene& s);
  DynamicCubes(const vk::Context& ctx, const scene::Scene& scene);

  // Declares the passes of one face into `target` and `depth` (the face's
  // size, single-sample) and returns the final target: `view` is the face's
  // camera (the water projects its grid into it), `without` the object whose
  // cube it is.
  using DrawFace = std::function<graph::ImageHandle(const passes::ViewInputs& vin, View& view, uint32_t without)>;
  // The six faces at once (engine/render/cube_multiview.hpp): `vin` has six
  // views (view_mask 0x3f), the targets six layers; returns the final target.
  using DrawFaces = std::function<graph::ImageHandle(const passes::ViewInputs& vin, uint32_t without)>;
  // This frame's faces of every cube, and the cubes by slot for the objects'
  // draws (ObjectInputs::cubes). The same until commit_frame(). With
  // use_multiview(true) and draw_faces, a frame that renders all six faces of
  // a cube renders them in one multiview pass.
  std::vector<graph::ImageHandle> add(graph::Graph& g, const DrawFace& draw_face, const DrawFaces& draw_faces = {});
  void use_multiview(bool on) { multiview_ = on; }
  bool multiview() const { return multiview_; }
  // The frame built last was submitted whole: each cube's update schedule
  // moves on (a frame only built, or one timing a pass alone, leaves it, so the
  // next frame neither skips faces nor reads a cube nothing has filled).
  void commit_frame();

  // objects.N.motion: each cube's centre follows its object to time t.
  void move_to(double t);

  // The cube of slot k as it stands after the last submitted frame: 6 faces
  // in layer order, each size x size RGBA, row t = 0 first (for tests).
  std::vector<float> read(const vk::Context& ctx, Executor& executor, size_t slot) const;
  uint32_t size(size_t slot) const { return cubes_.at(slot).size; }
  // How many faces the last add() rendered, over all cubes (for tests and the benchmark's notes).
  uint32_t faces_rendered() const { return faces_rendered_; }
  static constexpr double kNear = 0.02;  // m: the face cameras' near plane

private:
  struct Cube {
    uint32_t object = 0;
    std::string name;  // cube_<object name or index>
    glm::dvec3 centre{0.0};
    glm::dvec3 position{0.0};  // the object's scene position, and how it moves
    scene::Motion motion;
    uint32_t size = 0;
    uint32_t mips = 1;  // the full chain, size down to 1
    scene::CubeUpdate update;
    vk::Image image;
    std::array<vk::Buffer, 6> view_uniforms;
    vk::Buffer multiview_uniforms;  // the six faces' ViewUniforms, for a multiview pass
    uint64_t frames = 0;  // frames submitted so far
  };
  // All six faces of c in one multiview pass (draw_faces); returns the cube's new version.
  graph::ImageHandle add_in_one_pass(graph::Graph& g, Cube& c, graph::ImageHandle cube, const DrawFaces& draw_faces);
  std::vector<Cube> cubes_;
  double far_ = 5000;
  double water_height_ = 0;
  bool water_ = false;
  uint32_t faces_rendered_ = 0;
  bool multiview_ = false;
  VkFilter blit_filter_ = VK_FILTER_LINEAR;
};

} // namespace snell::render
