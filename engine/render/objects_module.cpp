#include "engine/render/objects_module.hpp"
#include "engine/core/error.hpp"
#include "engine/objects/material_params.hpp"
#include "engine/objects/blend_order.hpp"
#include "engine/objects/inner_distance.hpp"
#include "engine/objects/mesh.hpp"
#include "engine/render/cube_multiview.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/frustum.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/ibl.hpp"
#include "engine/render/scene_fresnel.hpp"
#include "engine/render/upload.hpp"
#include "engine/render/gltf_objects.hpp"
#include "engine/scene/motion.hpp"
#include "engine/gltf/gltf_model.hpp"

#include <map>
#include "engine/image/ldr_read.hpp"
#include "engine/image/mip_chain.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include "passes/env_prefilter_pass.hpp"
#include "passes/render_targets.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include <glm/common.hpp>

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
  fail(ErrorKind::Internal, "{}: objects.{} ('{}'): a glTF object has no analytic mesh", origin, i, o.name);
}

template <class T>
vk::Buffer host_buffer(const vk::Context& ctx, const std::vector<T>& data, VkBufferUsageFlags usage, const char* name) {
  vk::Buffer b(ctx, std::max<size_t>(data.size(), 1) * sizeof(T), usage, vk::MemoryUse::Upload, name);
  if (!data.empty()) std::memcpy(b.mapped(), data.data(), data.size() * sizeof(T));
  return b;
}

// The least sphere holding both (radius 0: none yet).
ObjectsModule::Sphere enclosing(const ObjectsModule::Sphere& a, const ObjectsModule::Sphere& b) {
  if (a.radius <= 0) return b;
  const double d = glm::length(b.centre - a.centre);
  if (d + b.radius <= a.radius) return a;
  if (d + a.radius <= b.radius) return b;
  const double r = 0.5 * (d + a.radius + b.radius);
  return {a.centre + (b.centre - a.centre) * ((r - a.radius) / d), r};
}

// The pipelines a pass needs for its draws: each (kind, alpha) once, in order.
std::vector<passes::ObjectPipelineKey> pipeline_keys(const std::vector<passes::ObjectDraw>& draws) {
  std::vector<passes::ObjectPipelineKey> keys;
  for (const auto& d : draws)
    if (std::find(keys.begin(), keys.end(), d.key) == keys.end()) keys.push_back(d.key);
  return keys;
}

// The split sum's table depends on nothing but its size: computed once per
// process (4 M GGX samples, about 0.3 s on one core), so that a renderer built
// again (the demo on resize, the tests' many scenes) does not redo it.
const std::vector<float>& split_sum_table() {
  static const std::vector<float> table = brdf_table(ObjectsModule::kBrdfTableSize);
  return table;
}

} // namespace

bool ObjectsModule::is_screen_glass(const passes::ObjectDraw& d) { return d.key.first == SNELL_MAT_GLASS; }

vk::Image make_prefiltered_cube(const vk::Context& ctx, const vk::Image& environment) {
  const uint32_t mips = ObjectsModule::kPrefilterMips;
  const uint32_t size = std::max(std::min(environment.spec().width, ObjectsModule::kPrefilterMaxSize), 1u << (mips - 1));
  vk::ImageSpec spec{passes::EnvPrefilterPass::kFormat, size, size, 6, mips, VK_SAMPLE_COUNT_1_BIT, true,
                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};  // src: readbacks
  return vk::Image(ctx, spec, "environment_prefiltered");
}

vk::Image prefilter_environment(const vk::Context& ctx, Executor& executor, const vk::Image& environment,
                                VkSampler sampler, uint32_t samples) {
  vk::Image out = make_prefiltered_cube(ctx, environment);
  const passes::EnvPrefilterPass pass(ctx);
  graph::Graph g;
  const auto src = import_owned(g, "environment", environment, kSampledInFragment, kSampledInFragment);
  const auto dst = import_owned(g, "environment_prefiltered", out, {}, kSampledInFragment, true);
  pass.add(g, src, sampler, dst, out.spec().width, out.spec().mips, samples);
  run_once(ctx, executor, g);
  return out;
}

ObjectsModule::ObjectsModule(const vk::Context& ctx, Executor& executor, const scene::Scene& scene,
                             const vk::Image& environment, const CubeFaces& cube, VkSampleCountFlagBits samples)
    : ctx_(ctx) {
  const std::string origin = scene.source.string();
  // Textures: slot 0 a white stand-in; then one per distinct image file
  // (material.texture) and per glTF image and colour space.
  const uint8_t white[4] = {255, 255, 255, 255};
  auto upload_texture = [&](const image::Rgba8Image& img, bool srgb, const std::string& name) {
    if (textures_.size() >= SNELL_MAX_TEXTURES)
      bad_input("{}: more than {} textures in one scene ({})", origin, SNELL_MAX_TEXTURES, name);
    // With its mip chain, filtered on the CPU (sRGB colour as linear light).
    const std::vector<image::Rgba8Image> chain = image::mip_chain(img, srgb);
    std::vector<std::span<const uint8_t>> levels;
    for (const auto& l : chain) levels.emplace_back(l.rgba);
    vk::ImageSpec spec{srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM, img.width, img.height, 1,
                       uint32_t(chain.size()), VK_SAMPLE_COUNT_1_BIT, false,
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
    textures_.emplace_back(ctx, spec, name);
    upload_image_levels(ctx, executor, textures_.back(), levels, kSampledInFragment);
    return uint32_t(textures_.size() - 1);
  };
  upload_texture(image::Rgba8Image{1, 1, {white, white + 4}}, false, "texture_white");
  std::map<std::string, uint32_t> file_slots;
  auto file_slot = [&](const std::string& p) {
    if (auto it = file_slots.find(p); it != file_slots.end()) return it->second;
    return file_slots[p] = upload_texture(image::read_ldr_rgba8(p), true, p);
  };

  std::vector<objects::Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<float> inner;  // d_N per vertex: only double-refracting glass needs it
  std::vector<gpu::ObjectGpu> gpu;
  const bool double_refraction = scene.techniques.refraction == scene::Techniques::Refraction::Double;
  // The objects with a dynamic cube map, in scene order: slot k is the k-th (dynamic_cubes.hpp).
  std::vector<int32_t> cube_slot(scene.objects.size(), -1);
  int32_t cubes = 0;
  for (size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].cube_map.enabled()) cube_slot[i] = cubes++;
  // The planar mirrors (techniques.planar_mirrors), in scene order: slot k is mirrors_[k].
  std::vector<int32_t> mirror_slot(scene.objects.size(), -1);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    if (!scene.techniques.planar_mirrors || o.shape != scene::Object::Shape::Plane ||
        o.material.type != scene::Material::Type::Mirror)
      continue;
    mirror_slot[i] = int32_t(mirrors_.size());
    PlanarMirror m;
    m.owner = uint32_t(i);
    m.roughness = o.material.roughness;
    m.uniforms = vk::Buffer(ctx, sizeof(gpu::ViewUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::Upload,
                            fmt::format("mirror{}_view", mirrors_.size()));
    mirrors_.push_back(std::move(m));
  }
  spheres_.resize(scene.objects.size());
  uint32_t owner = 0;  // the scene object whose parts add_part receives
  auto add_part = [&](ObjectPart&& part) {
    const auto& m = part.mesh;
    if (m.indices.empty()) return;
    // The part's world-space centre (of its bounds), for the draw orders.
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const auto& v : m.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    const glm::dvec3 centre(part.gpu.model * glm::vec4((lo + hi) * 0.5f, 1.0f));
    double radius = 0;  // of a sphere about the centre holding the bounds' corners in the world
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 corner(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
      radius = std::max(radius, glm::length(glm::dvec3(part.gpu.model * glm::vec4(corner, 1.0f)) - centre));
    }
    const bool blended_part = part.gpu.kind.z == SNELL_ALPHA_BLEND || part.gpu.kind.z == SNELL_ALPHA_ADDITIVE;
    const auto [moves_down, moves_up] = scene::motion_y_range(scene.objects[owner].motion);
    for (int c = 0; c < 8; ++c) {  // the bounds' corners in the world, wherever it moves
      const glm::vec3 corner(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
      const double y = (part.gpu.model * glm::vec4(corner, 1.0f)).y;
      if (blended_part)
        highest_blend_y_ = std::max(highest_blend_y_, y + moves_up),
        lowest_blend_y_ = std::min(lowest_blend_y_, y + moves_down);
      else lowest_y_ = std::min(lowest_y_, y + moves_down), highest_y_ = std::max(highest_y_, y + moves_up);
    }
    spheres_[owner] = enclosing(spheres_[owner], Sphere{centre, radius});
    gpu_owner_.push_back(owner);
    // Metal, mirror and glass parts reflect their object's cube map.
    const int kind = part.gpu.kind.x;
    const bool reflects = kind == SNELL_MAT_METAL || kind == SNELL_MAT_MIRROR || kind == SNELL_MAT_GLASS;
    const int32_t cube = reflects ? cube_slot[owner] : -1;
    part.gpu.kind.y = cube >= 0 ? 1 : 0;
    const int32_t mirror = kind == SNELL_MAT_MIRROR ? mirror_slot[owner] : -1;
    part.gpu.kind.w = mirror >= 0 ? 1 : 0;
    gpu.push_back(part.gpu);
    const passes::ObjectDraw d{uint32_t(indices.size()), uint32_t(m.indices.size()), int32_t(vertices.size()),
                               uint32_t(gpu.size() - 1), {part.gpu.kind.x, part.gpu.kind.z}, part.textures,
                               part.samplers, part.double_sided, owner, cube, mirror};
    if (mirror >= 0) {  // the plane y = 0 of the part, in the world
      auto& m = mirrors_[size_t(mirror)];
      const glm::dvec3 n = glm::normalize(glm::dvec3(glm::dmat3(glm::dmat4(part.gpu.normal_model)) * glm::dvec3(0, 1, 0)));
      m.plane = Plane{n, glm::dot(n, glm::dvec3(part.gpu.model * glm::vec4(0, 0, 0, 1)))};
      m.parts.push_back(d);
      for (int c = 0; c < 8; ++c) {
        const glm::vec3 corner(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
        m.corners.emplace_back(part.gpu.model * glm::vec4(corner, 1.0f));
      }
    }
    const bool blended = d.key.second == SNELL_ALPHA_BLEND || d.key.second == SNELL_ALPHA_ADDITIVE;
    (blended ? blend_draws_ : opaque_draws_).push_back(d);
    (blended ? blend_centres_ : opaque_centres_).push_back(centre);
    (blended ? blend_radii_ : opaque_radii_).push_back(radius);
    // Closed glass volumes refract twice: their back faces and d_N.
    const bool refracts_twice = double_refraction && !blended && !d.double_sided && d.key.first == SNELL_MAT_GLASS &&
                                part.gpu.glass.w >= 0.0f;
    if (refracts_twice) glass_draws_.push_back(d);
    if (double_refraction) {  // one d_N per vertex of every part, 0 where the part does not refract twice
      const std::vector<float> dn = refracts_twice ? objects::inner_distances(m, part.gpu.model)
                                                   : std::vector<float>(m.vertices.size(), 0.0f);
      inner.insert(inner.end(), dn.begin(), dn.end());
    }
    vertices.insert(vertices.end(), m.vertices.begin(), m.vertices.end());
    indices.insert(indices.end(), m.indices.begin(), m.indices.end());
  };
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    owner = uint32_t(i);
    if (o.shape == scene::Object::Shape::Gltf) {
      gltf::Model model;
      try {
        model = gltf::load_gltf(o.path);
      } catch (const Error& e) {
        fail(e.kind(), "{}: objects.{} ('{}'): {}", origin, i, o.name, e.what());
      }
      for (const auto& w : model.warnings) warnings_.push_back(fmt::format("objects.{}: {}", i, w));
      if (!model.cameras.empty()) cameras_.emplace_back(o, model.cameras.front());
      std::map<std::pair<int, bool>, uint32_t> image_slots;
      auto slot = [&](int image, bool srgb) {
        const auto key = std::make_pair(image, srgb);
        if (auto it = image_slots.find(key); it != image_slots.end()) return it->second;
        return image_slots[key] = upload_texture(model.images.at(size_t(image)), srgb,
                                                 fmt::format("{} image {}", o.path, image));
      };
      for (ObjectPart& part : gltf_parts(o, model, slot)) add_part(std::move(part));
      continue;
    }
    ObjectPart part;
    part.mesh = mesh_of(o, origin, i);
    part.double_sided = o.shape == scene::Object::Shape::Plane;  // spheres and boxes are closed
    part.gpu = objects::object_gpu(o);
    if (part.gpu.texture.x > 1.5f) part.textures[0] = file_slot(o.material.texture);
    add_part(std::move(part));
  }
  vertices_ = host_buffer(ctx, vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "object_vertices");
  indices_ = host_buffer(ctx, indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "object_indices");
  inner_ = host_buffer(ctx, inner, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "object_inner_distances");
  objects_ = host_buffer(ctx, gpu, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "objects");
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    motions_.push_back(scene.objects[i].motion);
    if (motions_.back().moves()) moving_.push_back(uint32_t(i));
  }
  if (!moving_.empty()) {
    for (const auto& e : gpu) base_translation_.emplace_back(e.model[3]);
    opaque_centres_base_ = opaque_centres_, blend_centres_base_ = blend_centres_;
  }

  // Image-based lighting, once per scene.
  gpu::IblUniforms ibl{};
  const Sh9 sh = sh9_irradiance(cube);
  for (int i = 0; i < 9; ++i) ibl.sh[i] = glm::vec4(glm::vec3(sh[i]), 0.0f);
  ibl.params = glm::vec4(float(kPrefilterMips), 1.0f, 0.0f, 0.0f);
  ibl_ = vk::Buffer(ctx, sizeof(ibl), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::Upload, "ibl_uniforms");
  std::memcpy(ibl_.mapped(), &ibl, sizeof(ibl));
  prefiltered_ = make_prefiltered_cube(ctx, environment);  // filled by the first frame (import())
  prefilter_pass_ = std::make_unique<passes::EnvPrefilterPass>(ctx);
  const std::vector<float>& table = split_sum_table();
  vk::ImageSpec lut{VK_FORMAT_R32G32_SFLOAT, kBrdfTableSize, kBrdfTableSize, 1, 1, VK_SAMPLE_COUNT_1_BIT, false,
                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
  brdf_lut_ = vk::Image(ctx, lut, "brdf_lut");
  upload_image(ctx, executor, brdf_lut_, table.data(), table.size() * sizeof(float), kSampledInFragment);
  trilinear_ = vk::make_sampler(ctx, "prefiltered trilinear", VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  // Every combination of glTF's wrap modes and magnification (sampler_key).
  const VkSamplerAddressMode modes[3] = {VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                         VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT};
  for (uint32_t key = 0; key < 18; ++key)
    texture_samplers_.push_back(vk::make_sampler(ctx, fmt::format("object texture {}", key),
                                                 key >= 9 ? VK_FILTER_NEAREST : VK_FILTER_LINEAR, modes[(key / 3) % 3],
                                                 VK_LOD_CLAMP_NONE, modes[key % 3]));
  const auto& tq = scene.techniques;
  using Stage = passes::ObjectsPass::Stage;
  const passes::FresnelChoice fresnel = scene_fresnel(tq);
  const auto param = uint32_t(scene.environment.parameterization);
  // The opaque pass runs even with no opaque objects: it clears the depth the
  // blended ones test against (one pipeline, no draws).
  // techniques.screen_refraction: the glass in a pass of its own after the
  // background, when there is something besides it to refract.
  std::vector<passes::ObjectDraw> glass, others;
  for (const auto& d : opaque_draws_) (is_screen_glass(d) ? glass : others).push_back(d);
  const bool screen = tq.screen_refraction && samples == VK_SAMPLE_COUNT_1_BIT && !glass.empty() &&
                      (!others.empty() || scene.water.enabled);
  auto opaque_keys = pipeline_keys(screen ? others : opaque_draws_);
  if (opaque_keys.empty()) opaque_keys.push_back({SNELL_MAT_OPAQUE, SNELL_ALPHA_OPAQUE});
  const bool twice = !glass_draws_.empty();
  const bool dynamic = cubes > 0;
  const bool planar = !mirrors_.empty();
  const bool rough_mirrors = std::any_of(mirrors_.begin(), mirrors_.end(), [](const PlanarMirror& m) { return m.roughness > 0; });
  // The camera's own passes: dynamic cubes, planar mirrors and fog apply there only.
  const bool fog = scene.environment.fog_density > 0;
  opaque_pass_ = std::make_unique<passes::ObjectsPass>(
      ctx, Stage::Opaque, fresnel, param, samples, opaque_keys,
      passes::ObjectsPass::Options{.double_refraction = twice,
                                   .dynamic_cubes = dynamic,
                                   .planar_mirrors = planar,
                                   .fog = fog,
                                   .rough_mirrors = rough_mirrors});
  if (screen) {
    // Rough glass looks through the backdrop blurred by its lobe: the chains,
    // and pipelines that read them (only then: the lookup is not free).
    for (const auto& d : glass)
      if (gpu[d.object].f0.w > 0) rough_glass_draws_.push_back(d);
    const bool rough = !rough_glass_draws_.empty();
    screen_glass_pass_ = std::make_unique<passes::ObjectsPass>(
        ctx, Stage::Glass, fresnel, param, samples, pipeline_keys(glass),
        passes::ObjectsPass::Options{.double_refraction = twice,
                                     .dynamic_cubes = dynamic,
                                     .fog = fog,
                                     .screen_steps = uint32_t(tq.screen_refraction_steps),
                                     .blurred_backdrop = rough});
    backdrop_pass_ = std::make_unique<passes::GlassBackdropPass>(ctx, rough);
    if (rough)  // where the rough glass is and how far: the chains leave out what is in front of it
      glass_front_pass_ = std::make_unique<passes::ObjectsPass>(ctx, Stage::Opaque, fresnel, param, VK_SAMPLE_COUNT_1_BIT,
                                                                pipeline_keys(rough_glass_draws_),
                                                                passes::ObjectsPass::Options{.output = SNELL_OUTPUT_FRONT_FACES});
  }
  if (twice)  // the back faces' normal and distance, single-sample, for the glass to refract out of
    glass_back_pass_ = std::make_unique<passes::ObjectsPass>(ctx, Stage::Opaque, fresnel, param, VK_SAMPLE_COUNT_1_BIT,
                                                             pipeline_keys(glass_draws_),
                                                             passes::ObjectsPass::Options{.output = SNELL_OUTPUT_BACK_FACES});
  if (!blend_draws_.empty())
    blend_pass_ = std::make_unique<passes::ObjectsPass>(ctx, Stage::Blend, fresnel, param, samples, pipeline_keys(blend_draws_),
                                                        passes::ObjectsPass::Options{.dynamic_cubes = dynamic, .fog = fog});
  // The water's views: one sample, so alpha-to-coverage has no samples to
  // cover and is tested as a mask at the object's cutoff, writing alpha 1.
  water_view_draws_ = opaque_draws_;
  for (auto& d : water_view_draws_)
    if (d.key.second == SNELL_ALPHA_COVERAGE) d.key.second = SNELL_ALPHA_MASK;
  if (planar) {  // the mirrors' views: the same single-sample draws, stencil-tested
    mirror_mask_pass_ = std::make_unique<passes::MirrorMaskPass>(ctx);
    if (rough_mirrors)  // their views blurred by their lobes
      mirror_blur_pass_ = std::make_unique<passes::MirrorBlurPass>(ctx);
    mirror_view_pass_ = std::make_unique<passes::ObjectsPass>(ctx, Stage::Opaque, fresnel, param, VK_SAMPLE_COUNT_1_BIT,
                                                              pipeline_keys(water_view_draws_),
                                                              passes::ObjectsPass::Options{.masked = true});
    if (!blend_draws_.empty())  // and the blended objects over them, back to front
      mirror_blend_pass_ = std::make_unique<passes::ObjectsPass>(ctx, Stage::Blend, fresnel, param,
                                                                 VK_SAMPLE_COUNT_1_BIT, pipeline_keys(blend_draws_),
                                                                 passes::ObjectsPass::Options{.masked = true});
  }
  // The cube maps' faces: the same single-sample draws, every object in the environment.
  if (dynamic && !water_view_draws_.empty())
    cube_face_pass_ = std::make_unique<passes::ObjectsPass>(ctx, Stage::Opaque, fresnel, param, VK_SAMPLE_COUNT_1_BIT,
                                                            pipeline_keys(water_view_draws_), passes::ObjectsPass::Options{});
  cube_multiview_ = dynamic && !water_view_draws_.empty() && blend_draws_.empty() && !scene.water.enabled &&
                   scene.techniques.cube_faces != scene::Techniques::CubeFaces::SixPasses &&
                   cube_multiview_supported(ctx);
  fresnel_ = fresnel, env_param_ = param;
  if (dynamic && !blend_draws_.empty())
    cube_face_blend_pass_ = std::make_unique<passes::ObjectsPass>(ctx, Stage::Blend, fresnel, param,
                                                                  VK_SAMPLE_COUNT_1_BIT, pipeline_keys(blend_draws_),
                                                                  passes::ObjectsPass::Options{});
  const auto& w = scene.water;
  const bool wanted[2] = {w.enabled && w.reflection_enabled && std::max(highest_y_, highest_blend_y_) > w.height_m,
                          w.enabled && w.refraction_enabled && std::min(lowest_y_, lowest_blend_y_) < w.height_m};
  // The blended objects in each view that one of them reaches into (the
  // refraction's absorbed on their way up).
  const bool blended_in[2] = {highest_blend_y_ > w.height_m, lowest_blend_y_ < w.height_m};
  for (int k = 0; k < 2; ++k)
    if (wanted[k] && blended_in[k] && !blend_draws_.empty())
      water_view_blend_passes_[k] = std::make_unique<passes::ObjectsPass>(
          ctx, Stage::Blend, fresnel, param, VK_SAMPLE_COUNT_1_BIT, pipeline_keys(blend_draws_),
          passes::ObjectsPass::Options{.output = uint32_t(WaterViewKind(k) == WaterViewKind::Refraction
                                                              ? SNELL_OUTPUT_UNDER_WATER
                                                              : SNELL_OUTPUT_RADIANCE)});
  for (int k = 0; k < 2; ++k)
    if (wanted[k])
      water_view_passes_[k] = std::make_unique<passes::ObjectsPass>(
          ctx, Stage::Opaque, fresnel, param, VK_SAMPLE_COUNT_1_BIT, pipeline_keys(water_view_draws_),
          passes::ObjectsPass::Options{.output = uint32_t(WaterViewKind(k) == WaterViewKind::Refraction
                                                              ? SNELL_OUTPUT_UNDER_WATER
                                                              : SNELL_OUTPUT_RADIANCE)});
}

ObjectsModule::~ObjectsModule() = default;

std::optional<scene::Camera> ObjectsModule::gltf_camera(const std::string& name, const scene::Camera& base) const {
  for (const auto& [o, c] : cameras_)
    if (o.name == name) return scene_camera_from_gltf(o, c, base);
  return std::nullopt;
}

passes::ObjectInputs ObjectsModule::import(graph::Graph& g, const passes::SceneInputs& in) {
  // Once per frame: every objects pass of the frame reads the same.
  passes::ObjectInputs o;
  const vk::ImageSpec& ps = prefiltered_.spec();
  o.prefiltered = g.import_history("environment_prefiltered",
                                   graph::ImageDesc{ps.format, ps.width, ps.height, 6, ps.mips, ps.samples, true},
                                   prefiltered_ready_ ? kSampledInFragment : graph::ExternalState{}, kSampledInFragment,
                                   prefiltered_.get());
  prefilter_declared_ = !prefiltered_ready_;
  if (prefilter_declared_)
    o.prefiltered = prefilter_pass_->add(g, in.environment, in.linear_clamp, o.prefiltered, ps.width, ps.mips,
                                         kPrefilterSamples);
  o.objects = import_owned(g, "objects", objects_, kHostWritten, {});
  o.vertices = import_owned(g, "object_vertices", vertices_, kHostWritten, {});
  o.indices = import_owned(g, "object_indices", indices_, kHostWritten, {});
  o.inner = import_owned(g, "object_inner_distances", inner_, kHostWritten, {});
  o.ibl = import_owned(g, "ibl_uniforms", ibl_, kHostWritten, {});
  o.brdf_lut = import_owned(g, "brdf_lut", brdf_lut_, kSampledInFragment, kSampledInFragment);
  for (size_t i = 0; i < textures_.size(); ++i)
    o.textures.push_back(import_owned(g, fmt::format("object_texture{}", i), textures_[i], kSampledInFragment,
                                      kSampledInFragment));
  o.prefiltered_sampler = trilinear_.get();
  for (const auto& sm : texture_samplers_) o.samplers.push_back(sm.get());
  return o;
}

ObjectsModule::Output ObjectsModule::add_opaque(graph::Graph& g, const passes::SceneInputs& in,
                                                const passes::ViewInputs& view, const glm::dvec3& eye,
                                                passes::ObjectInputs inputs, graph::ImageHandle hdr,
                                                graph::ImageHandle depth) const {
  // Front to back, so that the depth test rejects hidden pixels before they are shaded.
  std::vector<passes::ObjectDraw> ordered;
  const auto order = objects::back_to_front(opaque_centres_, eye);
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    if (!screen_glass_pass_ || !is_screen_glass(opaque_draws_[*it])) ordered.push_back(opaque_draws_[*it]);
  if (glass_back_pass_)  // techniques.refraction double: the glass's back faces first
    inputs.glass_back = glass_back_pass_->add_offscreen(g, "glass_back", in, view, inputs, glass_draws_).hdr;
  const auto out = opaque_pass_->add(g, in, view, inputs, ordered, hdr, depth);
  return {out.hdr, out.depth, std::move(inputs)};
}

ObjectsModule::Output ObjectsModule::add_cube_face(graph::Graph& g, const passes::SceneInputs& in,
                                                   const passes::ViewInputs& view, const glm::dvec3& eye,
                                                   const glm::dmat4& view_proj, const passes::ObjectInputs& inputs,
                                                   uint32_t without, graph::ImageHandle hdr,
                                                   graph::ImageHandle depth) const {
  // The other objects' parts that can land in this face, front to back.
  std::vector<passes::ObjectDraw> ordered;
  const auto order = objects::back_to_front(opaque_centres_, eye);
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    if (water_view_draws_[*it].owner != without && sphere_in_frustum(view_proj, opaque_centres_[*it], opaque_radii_[*it]))
      ordered.push_back(water_view_draws_[*it]);
  if (ordered.empty() || !cube_face_pass_) return {hdr, depth, {}};  // nothing else to see: the water and sky clear
  const auto out = cube_face_pass_->add(g, in, view, inputs, ordered, hdr, depth);
  return {out.hdr, out.depth, {}};
}

void ObjectsModule::build_cube_multiview() {
  if (!cube_multiview_) fail(ErrorKind::Internal, "cube faces in one pass: the scene's faces do not allow it");
  if (!cube_faces_pass_)
    cube_faces_pass_ = std::make_unique<passes::ObjectsPass>(ctx_, passes::ObjectsPass::Stage::Opaque, fresnel_,
                                                             env_param_, VK_SAMPLE_COUNT_1_BIT,
                                                             pipeline_keys(water_view_draws_),
                                                             passes::ObjectsPass::Options{.multiview = true});
}

ObjectsModule::Output ObjectsModule::add_cube_faces(graph::Graph& g, const passes::SceneInputs& in,
                                                    const passes::ViewInputs& view, const passes::ObjectInputs& inputs,
                                                    uint32_t without, graph::ImageHandle hdr,
                                                    graph::ImageHandle depth) const {
  if (!cube_faces_pass_) fail(ErrorKind::Internal, "cube faces in one pass: build_cube_multiview() was not called");
  std::vector<passes::ObjectDraw> draws;
  for (const auto& d : water_view_draws_)
    if (d.owner != without) draws.push_back(d);
  if (draws.empty()) return {hdr, depth, {}};  // nothing else to see: the sky clears
  const auto out = cube_faces_pass_->add(g, in, view, inputs, draws, hdr, depth);
  return {out.hdr, out.depth, {}};
}

graph::ImageHandle ObjectsModule::add_cube_face_blended(graph::Graph& g, const passes::SceneInputs& in,
                                                        const passes::ViewInputs& view, const CameraMatrices& camera,
                                                        const passes::ObjectInputs& inputs, uint32_t without,
                                                        graph::ImageHandle hdr, graph::ImageHandle depth,
                                                        bool depth_written) const {
  std::vector<passes::ObjectDraw> ordered;
  for (const size_t i : objects::back_to_front_by_depth(blend_centres_, camera.position, camera.forward))
    if (blend_draws_[i].owner != without &&
        sphere_in_frustum(camera.view_proj, blend_centres_[i], blend_radii_[i]))
      ordered.push_back(blend_draws_[i]);
  if (ordered.empty() || !cube_face_blend_pass_) return hdr;
  if (!depth_written) depth = passes::add_depth_clear(g, depth);
  return cube_face_blend_pass_->add(g, in, view, inputs, ordered, hdr, depth).hdr;
}

bool ObjectsModule::draws(WaterViewKind kind) const { return water_view_passes_[int(kind)] != nullptr; }

graph::ImageHandle ObjectsModule::add_water_view(WaterViewKind kind, graph::Graph& g, const passes::SceneInputs& in,
                                                 const passes::ViewInputs& view, const CameraMatrices& camera,
                                                 const passes::ObjectInputs& inputs, bool draw) const {
  const glm::dvec3& eye = camera.position;
  const auto& pass = water_view_passes_[int(kind)];
  const bool reflection = kind == WaterViewKind::Reflection;
  if (!pass) fail(ErrorKind::Internal, "{}: the objects were built without it", reflection ? "water_reflection" : "water_refraction");
  std::vector<passes::ObjectDraw> ordered;
  if (draw) {
    const auto order = objects::back_to_front(opaque_centres_, eye);
    for (auto it = order.rbegin(); it != order.rend(); ++it) ordered.push_back(water_view_draws_[*it]);
  }
  const char* name = reflection ? "water_reflection" : "water_refraction";
  const auto out = pass->add_offscreen(g, name, in, view, inputs, ordered);
  // The blended objects over it, back to front along the view: premultiplied,
  // so its alpha stays the coverage (local.a, and the refraction's).
  const auto& blend_pass = water_view_blend_passes_[int(kind)];
  if (!draw || !blend_pass) return out.hdr;
  std::vector<passes::ObjectDraw> blended;
  for (const size_t i : objects::back_to_front_by_depth(blend_centres_, eye, camera.forward))
    blended.push_back(blend_draws_[i]);
  const graph::NameScope scope(g, name);
  return blend_pass->add(g, in, view, inputs, blended, out.hdr, out.depth).hdr;
}

graph::ImageHandle ObjectsModule::add_blended(graph::Graph& g, const passes::SceneInputs& in,
                                              const passes::ViewInputs& view, const glm::dvec3& eye,
                                              const glm::dvec3& forward, const passes::ObjectInputs& inputs,
                                              graph::ImageHandle hdr, graph::ImageHandle depth,
                                              std::optional<graph::ImageHandle> resolve_into) const {
  std::vector<passes::ObjectDraw> ordered;
  for (const size_t i : objects::back_to_front_by_depth(blend_centres_, eye, forward)) ordered.push_back(blend_draws_[i]);
  return blend_pass_->add(g, in, view, inputs, ordered, hdr, depth, resolve_into).hdr;
}

} // namespace snell::render
