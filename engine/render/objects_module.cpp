#include "engine/render/objects_module.hpp"
#include "engine/core/error.hpp"
#include "engine/objects/material_params.hpp"
#include "engine/objects/mesh.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/ibl.hpp"
#include "engine/render/upload.hpp"
#include "passes/env_prefilter_pass.hpp"

#include <algorithm>
#include <cstring>

namespace snell::render {
namespace {

objects::Mesh mesh_of(const scene::Object& o, const std::string& origin, size_t i) {
  using S = scene::Object::Shape;
  const auto& sz = o.size;
  switch (o.shape) {
  case S::Sphere: return objects::make_sphere(o.radius);
  case S::Box: return objects::make_box(sz.size() == 3 ? glm::dvec3(sz[0], sz[1], sz[2]) : glm::dvec3(1.0));
  case S::Plane: return objects::make_plane(sz.size() == 2 ? glm::dvec2(sz[0], sz[1]) : glm::dvec2(1.0));
  case S::Gltf: break;
  }
  fail(ErrorKind::Unsupported, "{}: objects.{} ('{}'): shape \"gltf\" is not drawn yet; the loader is still to come",
       origin, i, o.name);
}

template <class T>
vk::Buffer host_buffer(const vk::Context& ctx, const std::vector<T>& data, VkBufferUsageFlags usage, const char* name) {
  vk::Buffer b(ctx, std::max<size_t>(data.size(), 1) * sizeof(T), usage, vk::MemoryUse::Upload, name);
  if (!data.empty()) std::memcpy(b.mapped(), data.data(), data.size() * sizeof(T));
  return b;
}

} // namespace

vk::Image prefilter_environment(const vk::Context& ctx, Executor& executor, const vk::Image& environment,
                                VkSampler sampler, uint32_t samples) {
  const uint32_t mips = ObjectsModule::kPrefilterMips;
  const uint32_t size = std::max(std::min(environment.spec().width, ObjectsModule::kPrefilterMaxSize), 1u << (mips - 1));
  vk::ImageSpec spec{passes::EnvPrefilterPass::kFormat, size, size, 6, mips, VK_SAMPLE_COUNT_1_BIT, true,
                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};  // src: readbacks
  vk::Image out(ctx, spec, "environment_prefiltered");
  const passes::EnvPrefilterPass pass(ctx);
  graph::Graph g;
  const auto src = import_owned(g, "environment", environment, kSampledInFragment, kSampledInFragment);
  const auto dst = import_owned(g, "environment_prefiltered", out, {}, kSampledInFragment, true);
  pass.add(g, src, sampler, dst, size, mips, samples);
  auto compiled = g.compile();
  ctx.submit_and_wait([&](VkCommandBuffer cmd) { executor.record(g, compiled, cmd); });
  return out;
}

ObjectsModule::ObjectsModule(const vk::Context& ctx, Executor& executor, const scene::Scene& scene,
                             const vk::Image& environment, const CubeFaces& cube, VkSampler linear_clamp,
                             VkSampleCountFlagBits samples)
    : ctx_(ctx) {
  const std::string origin = scene.source.string();
  std::vector<objects::Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<gpu::ObjectGpu> gpu;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    const objects::Mesh m = mesh_of(o, origin, i);
    gpu.push_back(objects::object_gpu(o));
    draws_.push_back({uint32_t(indices.size()), uint32_t(m.indices.size()), int32_t(vertices.size()), uint32_t(i),
                      gpu.back().kind.x});
    vertices.insert(vertices.end(), m.vertices.begin(), m.vertices.end());
    indices.insert(indices.end(), m.indices.begin(), m.indices.end());
  }
  vertices_ = host_buffer(ctx, vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "object_vertices");
  indices_ = host_buffer(ctx, indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "object_indices");
  objects_ = host_buffer(ctx, gpu, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "objects");

  // Image-based lighting, once per scene.
  gpu::IblUniforms ibl{};
  const Sh9 sh = sh9_irradiance(cube);
  for (int i = 0; i < 9; ++i) ibl.sh[i] = glm::vec4(glm::vec3(sh[i]), 0.0f);
  ibl.params = glm::vec4(float(kPrefilterMips), 1.0f, 0.0f, 0.0f);
  ibl_ = vk::Buffer(ctx, sizeof(ibl), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::Upload, "ibl_uniforms");
  std::memcpy(ibl_.mapped(), &ibl, sizeof(ibl));
  prefiltered_ = prefilter_environment(ctx, executor, environment, linear_clamp);
  const std::vector<float> table = brdf_table(kBrdfTableSize);
  vk::ImageSpec lut{VK_FORMAT_R32G32_SFLOAT, kBrdfTableSize, kBrdfTableSize, 1, 1, VK_SAMPLE_COUNT_1_BIT, false,
                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
  brdf_lut_ = vk::Image(ctx, lut, "brdf_lut");
  upload_image(ctx, executor, brdf_lut_, table.data(), table.size() * sizeof(float), kSampledInFragment);
  trilinear_ = vk::make_sampler(ctx, "prefiltered trilinear", VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  const auto& tq = scene.techniques;
  std::vector<int> kinds;
  for (const auto& d : draws_)
    if (std::find(kinds.begin(), kinds.end(), d.kind) == kinds.end()) kinds.push_back(d.kind);
  pass_ = std::make_unique<passes::ObjectsPass>(ctx, uint32_t(tq.fresnel), uint32_t(scene.environment.parameterization),
                                                samples, kinds);
}

ObjectsModule::~ObjectsModule() = default;

ObjectsModule::Output ObjectsModule::add(graph::Graph& g, const passes::SceneInputs& in,
                                         const passes::ViewInputs& view, graph::ImageHandle hdr,
                                         graph::ImageHandle depth) const {
  passes::ObjectInputs o;
  o.objects = import_owned(g, "objects", objects_, kHostWritten, {});
  o.vertices = import_owned(g, "object_vertices", vertices_, kHostWritten, {});
  o.indices = import_owned(g, "object_indices", indices_, kHostWritten, {});
  o.ibl = import_owned(g, "ibl_uniforms", ibl_, kHostWritten, {});
  o.prefiltered = import_owned(g, "environment_prefiltered", prefiltered_, kSampledInFragment, kSampledInFragment);
  o.brdf_lut = import_owned(g, "brdf_lut", brdf_lut_, kSampledInFragment, kSampledInFragment);
  o.prefiltered_sampler = trilinear_.get();
  const auto out = pass_->add(g, in, view, o, draws_, hdr, depth);
  return {out.hdr, out.depth};
}

} // namespace snell::render
