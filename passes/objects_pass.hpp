#pragma once
// objects_opaque and objects_blend (graphics): the scene's objects through
// vertex input from one vertex and one index buffer, one indexed draw per
// object with firstInstance = its entry in the objects buffer
// (shaders/shared/object.h), one pipeline per (material kind, alpha handling)
// present, both specialization constants.
// - objects_opaque draws first: opaque, metal, mirror, glass, and transparent
//   objects that are opaque, alpha-tested (mask) or alpha-to-coverage. It
//   writes the geometry's colour target and the scene depth; the water
//   depth-tests against it and the background goes behind both.
// - objects_blend draws last, after the background: alpha-blended and
//   additive objects, in the order given (back to front), depth test on and
//   depth writes off, and resolves the samples when the target is
//   multisampled.
// - water_reflection and water_refraction (engine/render/water_views.hpp)
//   draw the opaque objects again, single-sample, from the camera mirrored in
//   the water and from the camera with its near plane on the water.
// - glass_back (techniques.refraction double) draws the glass objects' back
//   faces before objects_opaque: their outward normal and distance, which the
//   glass then refracts out of (Wyman 2005).
// - glass_front (rough glass under techniques.screen_refraction) draws the
//   rough glass's front faces before glass_backdrop: their outward normal and
//   distance, so that its blur leaves out what lies in front of the glass.
// - objects_glass (techniques.screen_refraction) draws the glass after the
//   background, over the frame, depth-tested and writing depth, refracting
//   the frame as it stood before it (ObjectInputs::backdrop,
//   passes/glass_backdrop_pass.hpp); objects_opaque then leaves the glass out.
// - mirror_view (a planar mirror, ObjectsModule::add_mirror_views): the
//   other objects seen from the camera mirrored in the mirror's plane,
//   single-sample, only where mirror_mask marked the mirror in the stencil
//   (the seed's stencil method), into a target cleared to transparent that
//   the mirror then shows (ObjectInputs::mirrors).
// All of them read the frame and view constants, the environment cube and map, the
// prefiltered cube, the BRDF table, the IBL constants, the textures, the
// objects buffer, the vertex and index buffers.
#include "engine/vk/pipeline.hpp"
#include "passes/fresnel_choice.hpp"
#include "passes/scene_inputs.hpp"

#include <array>
#include <string>
#include <optional>
#include <utility>
#include <vector>

namespace snell::passes {

// What the objects passes read besides the scene inputs.
struct ObjectInputs {
  graph::BufferHandle objects;   // gpu::ObjectGpu per object
  graph::BufferHandle vertices;  // objects::Vertex
  graph::BufferHandle indices;   // uint32 triangle lists
  graph::BufferHandle inner;     // float per vertex: d_N (vertex input binding 1; 0 but for double-refracting glass)
  std::optional<graph::ImageHandle> glass_back;  // techniques.refraction double: the glass_back pass's target
  std::optional<graph::ImageHandle> backdrop;    // objects_glass: the glass_backdrop pass's target
  // and, for rough glass, the chains it blurs its refraction from (glass_backdrop_pass.hpp).
  std::optional<graph::ImageHandle> backdrop_blur, backdrop_distance;
  graph::BufferHandle ibl;       // gpu::IblUniforms
  graph::ImageHandle prefiltered;
  graph::ImageHandle brdf_lut;
  std::vector<graph::ImageHandle> textures;  // by slot; [0] a white stand-in for objects without one
  std::vector<VkSampler> samplers;           // by ObjectDraw::samplers key; [0] linear, repeat
  VkSampler prefiltered_sampler = VK_NULL_HANDLE;  // trilinear
  // The dynamic cube maps this frame (engine/render/dynamic_cubes.hpp), by
  // ObjectDraw::cube; empty where none exists or in the passes that draw them.
  std::vector<graph::ImageHandle> cubes;
  // The planar mirrors' views this frame (mirror_view: premultiplied, alpha
  // the coverage), by ObjectDraw::mirror; empty in the passes that draw them.
  // A rough mirror's is its blurred chain, with its distance chain beside it
  // (passes/mirror_blur_pass.hpp); a sharp mirror has none.
  std::vector<graph::ImageHandle> mirrors;
  std::vector<std::optional<graph::ImageHandle>> mirror_distances;
};

// The objects' one vertex layout (objects::Vertex) as vertex input binding 0.
void set_object_vertex_input(vk::GraphicsPipelineDesc& d);

// The pipeline a draw uses: material kind (SNELL_MAT_*) and alpha handling (SNELL_ALPHA_*).
using ObjectPipelineKey = std::pair<int, int>;

struct ObjectDraw {
  uint32_t first_index = 0, index_count = 0;
  int32_t vertex_offset = 0;
  uint32_t object = 0;  // entry in the objects buffer
  ObjectPipelineKey key{0, 0};
  // Slots in ObjectInputs::textures: base colour, metal-rough, normal,
  // occlusion, emissive (bindings SNELL_TEXTURES_BINDING.. + 4); 0 = white.
  std::array<uint32_t, 5> textures{};
  std::array<uint32_t, 5> samplers{};  // keys into ObjectInputs::samplers
  // Seen from both sides (planes, glTF doubleSided): not culled. Closed and
  // single-sided meshes cull back faces in the opaque stages; blended draws
  // never cull (their far side shows through).
  bool double_sided = true;
  uint32_t owner = 0;  // the scene object (objects.N) the draw is part of
  // The owner's dynamic cube map (ObjectInputs::cubes), which it reflects and
  // refracts instead of the environment; -1: none (or not metal, mirror, glass).
  int32_t cube = -1;
  // The owner's planar mirror view (ObjectInputs::mirrors); -1: none.
  int32_t mirror = -1;
};

class ObjectsPass {
public:
  // Glass: objects_glass, opaque pipelines drawn over the frame (it loads colour and depth).
  enum class Stage { Opaque, Blend, Glass };
  // What a pass's pipelines do besides shading the draws' materials.
  struct Options {
    uint32_t output = 0;  // SNELL_OUTPUT_* (shaders/shared/object.h); back faces are drawn with front faces culled
    bool double_refraction = false;  // glass samples ObjectInputs::glass_back (techniques.refraction double)
    // Draws with a cube (ObjectDraw::cube) bind and read it, which only the
    // camera's own passes do (the cube faces, the water's views and
    // glass_back see every object in the environment).
    bool dynamic_cubes = false;
    bool planar_mirrors = false;  // draws with a mirror view (ObjectDraw::mirror) read it: the camera's passes
    bool masked = false;          // the pipelines test the stencil of a kMirrorDepthFormat image (add_masked)
    bool fog = false;             // environment.fog_density over what is drawn: the camera's passes
    uint32_t screen_steps = 3;    // Stage Glass: techniques.screen_refraction_steps
    bool blurred_backdrop = false;  // Stage Glass: rough glass looks through ObjectInputs::backdrop_blur
    bool rough_mirrors = false;     // with planar_mirrors: some mirror's view is a blurred chain (mirror_distances)
    // A dynamic cube's six faces at once (ViewInputs::view_mask 0x3f): the
    // multiview variants of the shaders (shaders/view_block.glsl). Opaque and
    // single-sample only, without double refraction.
    bool multiview = false;
  };
  // fresnel: techniques.fresnel, for metals (Schlick with the seed's R0, the
  // exact conductor Fresnel, or for cg Schlick's form) and for glass seen from
  // outside (as the water's; from inside it is exact, with total internal
  // reflection); env_param as WaterSurfacePass.
  // keys: the pipelines to build (for Blend, alpha handling blend or additive
  // only). Stage Glass: the glass refracts ObjectInputs::backdrop in screen
  // space (kScreenRefraction).
  ObjectsPass(const vk::Context& ctx, Stage stage, const FresnelChoice& fresnel, uint32_t env_param, VkSampleCountFlagBits samples,
              const std::vector<ObjectPipelineKey>& keys, const Options& options);
  struct Output {
    graph::ImageHandle hdr, depth;
  };
  // Opaque: writes hdr and depth. Blend: tests depth, blends into hdr, and
  // resolves into resolve_into when given (the returned hdr is then that);
  // built masked, into a planar mirror's view, depth its mask (its stencil
  // tested too).
  // Glass: loads hdr and depth, draws over them and writes both.
  Output add(graph::Graph& g, const SceneInputs& in, const ViewInputs& view, const ObjectInputs& objects,
             const std::vector<ObjectDraw>& draws, graph::ImageHandle hdr, graph::ImageHandle depth,
             std::optional<graph::ImageHandle> resolve_into = {}) const;

  // Opaque: as add, into targets of the view's size that an earlier pass of
  // the same view did not write (a dynamic cube map's face), named `name`.
  // water_reflection, water_refraction or glass_back (`name`; an
  // Opaque-stage pass with single-sample pipelines): the draws seen from
  // `view` into a target of the view's size named `name` (the HDR format),
  // cleared first to transparent, with a depth of its own (`name`_depth).
  // Returns the target and the depth (stored when a later pass tests
  // against it: the blended objects in the water's views).
  Output add_offscreen(graph::Graph& g, const std::string& name, const SceneInputs& in,
                       const ViewInputs& view, const ObjectInputs& objects, const std::vector<ObjectDraw>& draws) const;

  // mirror_view (`name`; an Opaque-stage pass built masked): the draws seen
  // from `view`, only where `mask`'s stencil is 1 (mirror_mask), depth-tested
  // in it, into a target of the view's size named `name` cleared to
  // transparent. Returns the target and the mask (stored when a later pass
  // draws into the view: the water).
  Output add_masked(graph::Graph& g, const std::string& name, const SceneInputs& in, const ViewInputs& view,
                                const ObjectInputs& objects, const std::vector<ObjectDraw>& draws,
                                graph::ImageHandle mask) const;

private:
  void draw(const graph::PassResources& r, VkCommandBuffer cmd, const SceneInputs& in, const ViewInputs& view,
            const ObjectInputs& o, const std::vector<ObjectDraw>& draws) const;
  // A draw's rough mirror's distance chain (ObjectInputs::mirror_distances), if it has one and this pass reads it.
  std::optional<graph::ImageHandle> mirror_distance(const ObjectInputs& o, const ObjectDraw& dr) const;
  void push(const graph::PassResources& r, VkCommandBuffer cmd, const SceneInputs& in, const ViewInputs& view,
            const ObjectInputs& o, const ObjectDraw& d) const;
  const vk::Context& ctx_;
  Stage stage_;
  bool cull_front_ = false;  // glass_back
  bool double_ = false;      // reads ObjectInputs::glass_back
  bool cubes_ = false;       // reads ObjectInputs::cubes
  bool backdrop_ = false;    // objects_glass: reads ObjectInputs::backdrop
  bool mirrors_ = false;     // reads ObjectInputs::mirrors
  bool masked_ = false;      // add_masked: the stencil-tested pipelines
  uint32_t view_mask_ = 0;   // Options::multiview: the six views
  std::vector<std::pair<ObjectPipelineKey, vk::Pipeline>> pipelines_;
};

} // namespace snell::passes
