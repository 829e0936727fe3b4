#pragma once
// objects_opaque (graphics): the scene's opaque objects (opaque, metal, mirror,
// glass) through vertex input from one vertex and one index buffer, one
// indexed draw per object with firstInstance = its entry in the objects
// buffer (shaders/shared/object.h). Reads the frame and view constants, the
// environment cube and map, the prefiltered cube, the BRDF table, the IBL
// constants, the objects buffer, the vertex and index buffers; writes the
// geometry's colour target and the scene depth (it draws first: the water
// depth-tests against it, the background goes behind both).
#include "engine/vk/pipeline.hpp"
#include "passes/scene_inputs.hpp"

#include <utility>
#include <vector>

namespace snell::passes {

// What the objects passes read besides the scene inputs.
struct ObjectInputs {
  graph::BufferHandle objects;   // gpu::ObjectGpu per object
  graph::BufferHandle vertices;  // objects::Vertex
  graph::BufferHandle indices;   // uint32 triangle lists
  graph::BufferHandle ibl;       // gpu::IblUniforms
  graph::ImageHandle prefiltered;
  graph::ImageHandle brdf_lut;
  VkSampler prefiltered_sampler = VK_NULL_HANDLE;  // trilinear
};

struct ObjectDraw {
  uint32_t first_index = 0, index_count = 0;
  int32_t vertex_offset = 0;
  uint32_t object = 0;  // entry in the objects buffer
  int kind = 0;         // SNELL_MAT_* of its material (shaders/shared/object.h)
};

class ObjectsPass {
public:
  // fresnel: techniques.fresnel for metals (0 schlick, 1 exact, 2 cg); env_param as WaterSurfacePass.
  // kinds: the material kinds to draw (a pipeline each, the kind a specialization constant).
  ObjectsPass(const vk::Context& ctx, uint32_t fresnel, uint32_t env_param, VkSampleCountFlagBits samples,
              const std::vector<int>& kinds);
  struct Output {
    graph::ImageHandle hdr, depth;
  };
  Output add(graph::Graph& g, const SceneInputs& in, const ViewInputs& view, const ObjectInputs& objects,
             const std::vector<ObjectDraw>& draws, graph::ImageHandle hdr, graph::ImageHandle depth) const;

private:
  const vk::Context& ctx_;
  std::vector<std::pair<int, vk::Pipeline>> pipelines_;  // by material kind
};

} // namespace snell::passes
