#pragma once
// The objects technique: asked whether a scene needs it (it has objects), it
// builds what the scene's objects need once (meshes, the objects buffer,
// textures, the image-based lighting: prefiltered cube, BRDF table,
// irradiance) and declares their passes each frame: objects_opaque first,
// objects_blend (only when some object blends) after the background. A scene
// without objects builds none of it.
#include "engine/render/env_cube.hpp"
#include "engine/render/mirror.hpp"
#include "engine/render/view.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/water_views.hpp"
#include "engine/scene/scene.hpp"
#include "engine/vk/memory.hpp"
#include "engine/gltf/gltf_model.hpp"
#include "passes/env_prefilter_pass.hpp"
#include "passes/glass_backdrop_pass.hpp"
#include "passes/mirror_blur_pass.hpp"
#include "passes/mirror_mask_pass.hpp"
#include "passes/objects_pass.hpp"
#include "shaders/shared/object.h"

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

namespace snell::render {

class ObjectsModule {
public:
  static bool needed(const scene::Scene& s) { return !s.objects.empty(); }
  // cube: the environment as uploaded into `environment` (for the irradiance).
  ObjectsModule(const vk::Context& ctx, Executor& executor, const scene::Scene& scene, const vk::Image& environment,
                const CubeFaces& cube, VkSampleCountFlagBits samples);
  ~ObjectsModule();

  struct Output {
    graph::ImageHandle hdr, depth;
    passes::ObjectInputs inputs;  // the module's resources as this frame imported them
  };
  // The module's resources imported into this frame's graph, for every
  // objects pass of the frame. The prefiltered environment is graph history:
  // until a frame that declared it was submitted whole (commit_frame), the
  // frame declares env_prefilter, which fills it from in.environment; later
  // frames read it as the first left it and schedule no filtering.
  passes::ObjectInputs import(graph::Graph& g, const passes::SceneInputs& in);
  // The frame built last was submitted whole: what it prefiltered is kept.
  void commit_frame() { prefiltered_ready_ = prefiltered_ready_ || prefilter_declared_; }
  // Draws the objects that are not blended into hdr (the geometry's target)
  // and depth (cleared when there are none), front to back from `eye`,
  // reading `inputs` (import(), with the frame's dynamic cube maps); with
  // techniques.refraction double, the glass's back faces (glass_back) first.
  Output add_opaque(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& view,
                    const glm::dvec3& eye, passes::ObjectInputs inputs, graph::ImageHandle hdr,
                    graph::ImageHandle depth) const;
  // A dynamic cube map's face (`view`, single-sample, seen through
  // view_proj): the objects that are not blended but for scene object
  // `without`, each part whose bounding sphere meets the face's frustum,
  // front to back from `eye`, lit by the environment. Declares nothing
  // (returns hdr, depth) when no other object is in the face.
  Output add_cube_face(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& view,
                       const glm::dvec3& eye, const glm::dmat4& view_proj, const passes::ObjectInputs& inputs,
                       uint32_t without, graph::ImageHandle hdr, graph::ImageHandle depth) const;
  // The blended objects in a dynamic cube map's face (after its background),
  // but for scene object `without`, each part whose bounding sphere meets
  // the face's frustum (the face's `camera`), back to front by its view
  // depth, depth-tested against
  // `depth` (cleared first when `depth_written` is false: the face showed
  // only the sky). Declares nothing (returns hdr) when none is in the face.
  graph::ImageHandle add_cube_face_blended(graph::Graph& g, const passes::SceneInputs& in,
                                           const passes::ViewInputs& view, const CameraMatrices& camera,
                                           const passes::ObjectInputs& inputs, uint32_t without,
                                           graph::ImageHandle hdr, graph::ImageHandle depth, bool depth_written) const;
  bool has_blended() const { return !blend_draws_.empty(); }
  // A dynamic cube's six faces at once (`view` has six views, the targets six
  // layers; engine/render/cube_multiview.hpp): the same objects as
  // add_cube_face, every one, as the faces' frusta together see all around.
  // Only after build_cube_multiview().
  Output add_cube_faces(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& view,
                        const passes::ObjectInputs& inputs, uint32_t without, graph::ImageHandle hdr,
                        graph::ImageHandle depth) const;
  // The scene's dynamic cubes may render their faces in one multiview pass:
  // their faces hold objects and sky alone (no water, no blended objects),
  // the device can draw six views and techniques.cube_faces is not six-passes.
  bool cube_multiview_allowed() const { return cube_multiview_; }
  // Builds the six-view pipelines (once multiview is chosen: they are not
  // compiled for a device that fails the self-test).
  void build_cube_multiview();
  // techniques.planar_mirrors: the scene has a plane-shaped mirror.
  bool has_planar_mirrors() const { return !mirrors_.empty(); }
  // Each planar mirror's view of this frame for the camera's `main` view
  // (`view` its inputs), before objects_opaque: mirror<k>_mask marks the
  // mirror's outline in a stencil, then mirror<k>_view draws the other
  // objects seen from the camera mirrored in the mirror's plane (its oblique
  // near plane on the mirror) inside it, `more` draws the rest the view
  // shows (the water) into it, and the blended objects go over all that,
  // back to front along the mirrored view (mirror<k>/objects_blend), under the
  // name scope mirror<k>. A camera behind the mirror sees its other side
  // mirror. A rough mirror's finished view is then blurred into a mip chain
  // with the distances it shows (mirror<k>/blur_base, mirror<k>/mip<m>,
  // passes/mirror_blur_pass.hpp). Returns the views by mirror, and the
  // distance chains (ObjectInputs::mirrors, mirror_distances).
  // `more`: given the view's inputs, its View (the mirrored camera; what it
  // projects into the View's grid reaches the view constants, written
  // after it), the view's target and its mask (depth and stencil,
  // kMirrorDepthFormat), returns the target and the mask as it left them.
  using MirrorViewMore = std::function<std::pair<graph::ImageHandle, graph::ImageHandle>(
      const passes::ViewInputs&, View&, graph::ImageHandle target, graph::ImageHandle mask)>;
  struct MirrorViews {
    std::vector<graph::ImageHandle> views;
    std::vector<std::optional<graph::ImageHandle>> distances;  // a rough mirror's; none for a sharp one
  };
  MirrorViews add_mirror_views(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& view,
                               const View& main, const passes::ObjectInputs& inputs,
                               const MirrorViewMore& more = {}) const;
  // techniques.screen_refraction applies: a single-sample scene with glass
  // and something else for it to refract (another object that is not
  // blended, or water). add_opaque then leaves the glass out.
  bool has_screen_glass() const { return screen_glass_pass_ != nullptr; }
  // The glass over the frame (after the background, before the blended
  // objects): glass_backdrop copies the frame, then objects_glass draws the
  // glass front to back from `eye`, refracting that copy. `inputs`: as
  // add_opaque returned them.
  Output add_screen_glass(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& view,
                          const glm::dvec3& eye, passes::ObjectInputs inputs, graph::ImageHandle hdr,
                          graph::ImageHandle depth) const;
  // The blended objects over everything, back to front by view depth along
  // `forward` from `eye` (blend_order.hpp), testing
  // depth and reading what add_opaque imported (Output::inputs); resolves
  // into resolve_into when given. Returns the final HDR image.
  graph::ImageHandle add_blended(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& view,
                                 const glm::dvec3& eye, const glm::dvec3& forward,
                                 const passes::ObjectInputs& inputs, graph::ImageHandle hdr,
                                 graph::ImageHandle depth, std::optional<graph::ImageHandle> resolve_into) const;

  // objects.N.motion: moves the moving objects' parts to where they are at
  // time t (their model matrices in the objects buffer, the centres that
  // order the draws). Nothing to do when none moves. Translation only: a
  // part's normals, its glass's inner distances and its bounds' radius are
  // unchanged. (A moving plane mirror is refused by the scene loader.)
  void move_to(double t);
  bool has_moving() const { return !moving_.empty(); }
  // A sphere holding all of objects.N's parts at its scene position (without motion); radius 0 when it has none.
  struct Sphere {
    glm::dvec3 centre{0.0};
    double radius = 0;
  };
  const Sphere& bounding_sphere(uint32_t object) const { return spheres_.at(object); }

  // Whether the water's view of this kind has anything to draw and the scene
  // switches it on (water_views.hpp): an object reaches above the mean water
  // plane (reflection; blended ones too) or one that is not blended reaches
  // below it (refraction).
  bool draws(WaterViewKind kind) const;
  // water_reflection / water_refraction: the objects that are not blended,
  // seen from `view` (single-sample; alpha-to-coverage drawn as a mask) front
  // to back from its `camera`, into a target of the view's size, which it
  // returns; the blended ones then go over them, back to front by view depth
  // (water_reflection/objects_blend, water_refraction/objects_blend).
  // With draw = false the target is only cleared (the view has nothing in
  // front of its near plane).
  graph::ImageHandle add_water_view(WaterViewKind kind, graph::Graph& g, const passes::SceneInputs& in,
                                    const passes::ViewInputs& view, const CameraMatrices& camera,
                                    const passes::ObjectInputs& inputs, bool draw) const;

  // The prefiltered cube's mips (mip m: roughness m / (mips - 1)) and its face size.
  static constexpr uint32_t kPrefilterMips = 5;
  static constexpr uint32_t kPrefilterMaxSize = 128;
  static constexpr uint32_t kPrefilterSamples = 256;
  static constexpr uint32_t kBrdfTableSize = 32;
  // The scene camera from the first camera of the glTF object named `name`, if it has one.
  std::optional<scene::Camera> gltf_camera(const std::string& name, const scene::Camera& base) const;
  // What loading the scene's glTF models reported (unsupported extensions, skipped primitives).
  const std::vector<std::string>& warnings() const { return warnings_; }

private:
  // Drawn by objects_glass under techniques.screen_refraction: every glass part that is not blended.
  static bool is_screen_glass(const passes::ObjectDraw& d);
  const vk::Context& ctx_;
  vk::Buffer vertices_, indices_, inner_, objects_, ibl_;
  vk::Image prefiltered_, brdf_lut_;
  std::unique_ptr<passes::EnvPrefilterPass> prefilter_pass_;
  bool prefilter_declared_ = false, prefiltered_ready_ = false;
  std::vector<vk::Image> textures_;  // [0] is a 1x1 white stand-in for unused slots
  vk::UniqueSampler trilinear_;
  std::vector<vk::UniqueSampler> texture_samplers_;  // by gltf_objects' sampler_key
  std::vector<passes::ObjectDraw> opaque_draws_, blend_draws_;
  std::vector<glm::dvec3> opaque_centres_, blend_centres_;  // world-space centre of each draw
  std::vector<double> opaque_radii_, blend_radii_;  // a bounding sphere's radius about each centre
  std::unique_ptr<passes::ObjectsPass> opaque_pass_, blend_pass_;
  // techniques.refraction double: the closed glass volumes and their back-face pass.
  std::unique_ptr<passes::ObjectsPass> glass_back_pass_;
  std::vector<passes::ObjectDraw> glass_draws_;  // in any order: glass_back tests and writes depth
  // techniques.screen_refraction: the glass's own pass and the copy it refracts.
  std::unique_ptr<passes::ObjectsPass> screen_glass_pass_;
  std::unique_ptr<passes::GlassBackdropPass> backdrop_pass_;
  // Rough glass among it: its front faces (glass_front), which its blur is cut at.
  std::unique_ptr<passes::ObjectsPass> glass_front_pass_;
  std::vector<passes::ObjectDraw> rough_glass_draws_;
  // techniques.planar_mirrors: each plane-shaped mirror, its mask and view passes.
  struct PlanarMirror {
    uint32_t owner = 0;                     // objects.N
    Plane plane;                            // its front: the side of its +Y normal
    std::vector<passes::ObjectDraw> parts;  // the mirror's own draws (the mask)
    std::vector<glm::dvec3> corners;        // its parts' bounds' corners in the world (its view's scissor)
    double roughness = 0;                   // > 0: its view is blurred (mirror_blur_pass_)
    vk::Buffer uniforms;                    // the mirrored view's ViewUniforms
  };
  std::vector<PlanarMirror> mirrors_;
  std::unique_ptr<passes::MirrorMaskPass> mirror_mask_pass_;
  std::unique_ptr<passes::ObjectsPass> mirror_view_pass_;
  std::unique_ptr<passes::ObjectsPass> mirror_blend_pass_;  // the blended objects in the mirrors' views
  std::unique_ptr<passes::MirrorBlurPass> mirror_blur_pass_;  // the rough mirrors' blurred views
  // The water's views, by WaterViewKind, each only when draws() says so.
  std::unique_ptr<passes::ObjectsPass> water_view_passes_[2];
  std::unique_ptr<passes::ObjectsPass> water_view_blend_passes_[2];  // the blended objects in them (<view>/objects_blend)
  std::unique_ptr<passes::ObjectsPass> cube_face_pass_;  // objects.N.cube_map: the other objects in its faces
  std::unique_ptr<passes::ObjectsPass> cube_faces_pass_;  // the same, six faces in one multiview pass
  bool cube_multiview_ = false;  // cube_multiview_allowed()
  passes::FresnelChoice fresnel_;  // techniques.fresnel and the environment's parameterization, for
  uint32_t env_param_ = 0;         // the pipelines built later (build_cube_multiview)
  std::unique_ptr<passes::ObjectsPass> cube_face_blend_pass_;  // and the blended ones over them
  std::vector<passes::ObjectDraw> water_view_draws_;  // opaque_draws_ with coverage drawn as a mask
  // World-space vertical extent of the objects that are not blended (empty: +inf, -inf).
  double lowest_y_ = std::numeric_limits<double>::infinity(), highest_y_ = -std::numeric_limits<double>::infinity();
  double highest_blend_y_ = -std::numeric_limits<double>::infinity();  // of the blended ones (the reflection shows them)
  double lowest_blend_y_ = std::numeric_limits<double>::infinity();     // (and the refraction)
  std::vector<std::string> warnings_;
  std::vector<std::pair<scene::Object, gltf::Camera>> cameras_;
  // objects.N.motion (objects_motion.cpp): the parts as built, and whose they are.
  std::vector<scene::Motion> motions_;  // by object
  std::vector<uint32_t> moving_;        // the objects that move
  std::vector<glm::dvec3> base_translation_;  // each objects-buffer entry's model translation as built
  std::vector<uint32_t> gpu_owner_;     // objects.N of each objects-buffer entry
  std::vector<glm::dvec3> opaque_centres_base_, blend_centres_base_;
  std::vector<Sphere> spheres_;         // by object  // each glTF object's first camera
};

// The GGX-prefiltered cube of `environment` (a cube sampled in fragment
// shaders): kPrefilterMips mips, face size min(environment's, kPrefilterMaxSize).
vk::Image make_prefiltered_cube(const vk::Context& ctx, const vk::Image& environment);
// Builds it through a one-off graph. Left sampled in fragment shaders.
vk::Image prefilter_environment(const vk::Context& ctx, Executor& executor, const vk::Image& environment,
                                VkSampler sampler, uint32_t samples = ObjectsModule::kPrefilterSamples);

} // namespace snell::render
