#pragma once
// water_surface (graphics): the projected water grid, its displaced vertices
// from the water_grid pass drawn through a triangle index buffer, shaded with
// the seed's composite: Fresnel between the refraction (the objects under
// the water, absorbed on their way, else the water body) and the reflection
// (the objects' planar reflection where it covers, the environment plus the
// sun elsewhere). Reads the frame
// constants, the environment, the grid vertices, the index buffer and the
// normal images; writes the HDR radiance target where the water is (it is the
// first to draw: the background fills the rest behind it) and a transient
// depth buffer. Also drawn over what a cube face or a planar mirror's view
// (masked: its stencil, within ViewInputs::scissor) already holds.
#include "engine/vk/pipeline.hpp"
#include "passes/fresnel_choice.hpp"
#include "passes/scene_inputs.hpp"
#include "passes/water_waves_pass.hpp"

#include <glm/vec2.hpp>
#include <optional>
#include <vector>

namespace snell::passes {


// The composite's views of the objects (engine/render/water_views.hpp):
// whether it has each (specialization constants: without one the shader
// reads nothing for it) and the ripple scale of each lookup.
struct WaterComposite {
  bool local_reflection = false;
  float reflection_ripple = 0.0f;
  bool refraction = false;
  float refraction_ripple = 0.0f;
  bool foam = false;  // water.foam.enabled on a surface whose Jacobian can fold
  bool fog = false;   // environment.fog_density > 0 (the camera's pass)
};

// The targets given to add(), exactly those the pass was built with.
struct WaterViews {
  std::optional<graph::ImageHandle> reflection, refraction;
};

class WaterSurfacePass {
public:
  // cascades: 1..SNELL_MAX_CASCADES; tile_mask: bit i set where cascade i tiles (an FFT patch)
  // rather than fades at its edge.
  // env_param: the map reflections sample (0 the cube, 1 sphere, 2 dual-paraboloid, 3 latlong; SceneInputs::env_map).
  // masked: a planar mirror's view (techniques.planar_mirrors): the depth is
  // kMirrorDepthFormat and the water is drawn only where its stencil holds
  // the mirror's outline (add's depth is then that mask, and its hdr the view).
  WaterSurfacePass(const vk::Context& ctx, uint32_t cascades, uint32_t tile_mask, const FresnelChoice& fresnel = {},
                   uint32_t env_param = 0, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT,
                   const WaterComposite& composite = {}, bool masked = false);
  struct Grid {
    graph::BufferHandle vertices;  // gpu::GridVertex per grid vertex (water_grid)
    graph::BufferHandle indices;   // uint32 triangle list (water::grid_triangle_indices)
    uint32_t index_count = 0;
  };
  struct Output {
    graph::ImageHandle hdr;    // written where the water is; the rest is left for the background
    graph::ImageHandle depth;  // reversed Z, 0 = far: the background is drawn where it stays 0
  };
  // `surfaces`: the cascades whose normals are summed. depth: the frame's
  // scene depth (render_targets.hpp); the pass clears it if it is the first
  // to draw, and stores it if a later pass reads it. When hdr was written
  // earlier in the graph (objects), the pass loads colour and depth and draws
  // over them, depth-tested.
  Output add(graph::Graph& g, const SceneInputs& in, const ViewInputs& view,
             const std::vector<SurfaceImages>& surfaces, const Grid& grid, graph::ImageHandle hdr,
             graph::ImageHandle depth, const WaterViews& views = {}) const;

private:
  vk::Pipeline pipeline_;
  const vk::Context& ctx_;
  uint32_t cascades_;
  WaterComposite composite_;
  bool masked_ = false;
};

} // namespace snell::passes
