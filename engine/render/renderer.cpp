#include "engine/render/renderer.hpp"
#include "engine/core/error.hpp"
#include "engine/image/exr_read.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/cube_multiview.hpp"
#include "engine/render/dynamic_cubes.hpp"
#include "engine/render/env_cube.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/frame_uniforms.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/objects_module.hpp"
#include "engine/render/scene_limits.hpp"
#include "engine/render/upload.hpp"
#include "engine/render/view.hpp"
#include "engine/render/water_module.hpp"
#include "engine/render/water_views.hpp"
#include "engine/scene/motion.hpp"
#include "passes/background_pass.hpp"
#include "passes/capture_pass.hpp"
#include "passes/render_targets.hpp"
#include "passes/tonemap_pass.hpp"

#include <algorithm>
#include <cstring>
#include <functional>

namespace snell::render {
namespace {

constexpr uint32_t kSkyCubeSize = 128;

} // namespace

Renderer::Renderer(const vk::Context& ctx, const scene::Scene& scene, VkFormat display_format)
    : ctx_(ctx), scene_(scene), width_(uint32_t(scene.render.width)), height_(uint32_t(scene.render.height)),
      executor_(ctx) {
  check_scene_limits(ctx, scene);  // before any work: device and host limits, named
  linear_clamp_ = vk::make_sampler(ctx, "linear clamp", VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  linear_repeat_ = vk::make_sampler(ctx, "linear repeat", VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT);
  const CubeFaces cube = upload_environment();
  if (ObjectsModule::needed(scene_)) {
    objects_ = std::make_unique<ObjectsModule>(ctx, executor_, scene_, environment_, cube, samples());
    warnings_.insert(warnings_.end(), objects_->warnings().begin(), objects_->warnings().end());
    if (const auto& name = scene_.camera.gltf_object; !name.empty()) {
      const auto cam = objects_->gltf_camera(name, scene_.camera);
      if (!cam) bad_input("{}: camera.gltf_object = \"{}\": the model has no camera", scene_.source.string(), name);
      scene_.camera = *cam;
    }
  }

  uniforms_ = vk::Buffer(ctx, sizeof(gpu::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::Upload,
                         "frame_uniforms");
  view_uniforms_ = vk::Buffer(ctx, sizeof(gpu::ViewUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                              vk::MemoryUse::Upload, "view_uniforms");
  readback_ = vk::Buffer(ctx, VkDeviceSize(width_) * height_ * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         vk::MemoryUse::Readback, "capture_readback");
  const bool cube_multiview = objects_ && objects_->cube_multiview_allowed();
  background_pass_ = std::make_unique<passes::BackgroundPass>(ctx, samples(), cube_multiview);
  tonemap_pass_ = std::make_unique<passes::TonemapPass>(ctx, display_format);
  if (WaterModule::needed(scene_)) {
    // The water's views of the objects, each when an object is on its side of the water.
    if (objects_ && objects_->draws(WaterViewKind::Reflection))
      water_reflection_ = std::make_unique<WaterView>(ctx, scene_, WaterViewKind::Reflection);
    if (objects_ && objects_->draws(WaterViewKind::Refraction))
      water_refraction_ = std::make_unique<WaterView>(ctx, scene_, WaterViewKind::Refraction);
    water_ = std::make_unique<WaterModule>(ctx, executor_, scene_, samples(), warnings_, water_reflection_ != nullptr,
                                           water_refraction_ != nullptr, DynamicCubes::needed(scene_),
                                           objects_ && objects_->has_planar_mirrors());
  }
  if (objects_ && DynamicCubes::needed(scene_)) {
    cubes_ = std::make_unique<DynamicCubes>(ctx, scene_);
    choose_cube_faces();
  }
  if (water_ && water_->ripples()) set_ripple_sources();
}

void Renderer::choose_cube_faces() {
  using CF = scene::Techniques::CubeFaces;
  const CF asked = scene_.techniques.cube_faces;
  if (!objects_->cube_multiview_allowed()) {
    cube_faces_ = asked == CF::SixPasses                 ? "six passes (techniques.cube_faces)"
                  : !cube_multiview_supported(ctx_)      ? "six passes (the device has no six-view multiview)"
                                                         : "six passes (the faces hold water or blended objects)";
    return;
  }
  if (asked == CF::Multiview) {
    objects_->build_cube_multiview();
    cubes_->use_multiview(true);
    cube_faces_ = "multiview (techniques.cube_faces, without the self-test)";
    return;
  }
  // The start-up self-test, at the largest cube's size.
  uint32_t size = 0;
  for (size_t k = 0; k < DynamicCubes::owners(scene_).size(); ++k) size = std::max(size, cubes_->size(k));
  const CubeMultiviewCheck check = check_cube_multiview(ctx_, executor_, *background_pass_, environment_,
                                                        linear_clamp_.get(), make_frame_uniforms(scene_, {}), size);
  if (check.passed()) objects_->build_cube_multiview();
  cubes_->use_multiview(check.passed());
  cube_faces_ = fmt::format("{} (the multiview self-test {})", check.passed() ? "multiview" : "six passes",
                            check.describe());
}

bool Renderer::cube_faces_multiview() const { return cubes_ && cubes_->multiview(); }

void Renderer::set_ripple_sources() {
  // Each moving object's bounding sphere, where it crosses the mean water plane (water::waterline_dip).
  struct Mover {
    glm::dvec3 centre;
    double radius;
    scene::Motion motion;
  };
  std::vector<Mover> movers;
  double reach = 0;
  for (size_t i = 0; objects_ && i < scene_.objects.size(); ++i)
    if (scene_.objects[i].motion.moves()) {
      const auto& s = objects_->bounding_sphere(uint32_t(i));
      if (s.radius <= 0) continue;
      movers.push_back({s.centre, s.radius, scene_.objects[i].motion});
      reach = std::max(reach, s.radius);
    }
  const double level = scene_.water.height_m, strength = scene_.water.ripples.strength;
  water_->set_ripple_sources(
      [movers, level, strength](double t) {
        std::vector<water::RippleSource> out;
        for (const Mover& m : movers)
          if (const auto dip = water::waterline_dip(m.centre + scene::motion_offset(m.motion, t), m.radius, level, strength))
            out.push_back(*dip);
        return out;
      },
      water::ripple_height_bound(reach, strength));
}

Renderer::~Renderer() = default;

CubeFaces Renderer::upload_environment() {
  const auto& env = scene_.environment;
  CubeFaces cube;
  std::function<glm::dvec3(const glm::dvec3&)> radiance;
  image::EnvMap map;
  const SkyParams sky{glm::normalize(env.sun_direction), env.turbidity};
  // environment.map_kib with the cube as the reflections' map sizes the cube itself.
  const bool cube_budget = env.parameterization == EnvParam::Cube && env.map_kib > 0;
  const uint32_t budget_face = std::min(env_param_extent(EnvParam::Cube, uint64_t(env.map_kib) * 1024).x,
                                        ctx_.properties().limits.maxImageDimensionCube);
  if (env.type == scene::Environment::Type::Exr) {
    if (env.path.empty()) bad_input("{}: environment.type is 'exr' but environment.path is empty", scene_.source.string());
    map = image::read_envmap(env.path);
    radiance = [&map](const glm::dvec3& d) { return glm::dvec3(sample_envmap_bilinear(map, d)); };
    cube = cube_from_radiance(cube_budget ? budget_face : cube_size_for(map), radiance);
  } else {
    radiance = [&sky](const glm::dvec3& d) { return sky_radiance(sky, d); };
    cube = cube_from_radiance(cube_budget ? budget_face : kSkyCubeSize, radiance);
  }
  env_mean_ = upper_hemisphere_mean(cube);
  vk::ImageSpec spec{VK_FORMAT_R32G32B32A32_SFLOAT, cube.size, cube.size, 6, 1, VK_SAMPLE_COUNT_1_BIT, true,
                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
  environment_ = vk::Image(ctx_, spec, "environment");
  upload_image(ctx_, executor_, environment_, cube.rgba.data(), cube.rgba.size() * sizeof(float), kSampledInFragment);

  // The map reflections sample when it is not the cube; else a 1x1 stand-in
  // the water pass binds and never reads.
  const EnvParam param = env.parameterization;
  EnvParamMap pm;
  if (param != EnvParam::Cube) {
    uint64_t budget = env.map_kib > 0 ? uint64_t(env.map_kib) * 1024 : cube.rgba.size() * sizeof(float);
    const uint32_t max_side = ctx_.properties().limits.maxImageDimension2D;
    const glm::uvec2 e = env_param_extent(param, budget);
    if (std::max(e.x, e.y) > max_side) {
      if (env.map_kib > 0)
        fail(ErrorKind::Unsupported,
             "{}: environment.map_kib = {} makes a {} map of {} x {} texels, over '{}''s maxImageDimension2D = {}",
             scene_.source.string(), env.map_kib, to_string(param), e.x, e.y, ctx_.device_name(), max_side);
      // The cube's size by default: the largest map the device can hold instead.
      const double scale = double(max_side) / double(std::max(e.x, e.y));
      budget = uint64_t(double(budget) * scale * scale * 0.999);
      warnings_.push_back(fmt::format("environment: the {} map is limited to {} texels a side by the device "
                                      "(maxImageDimension2D), less than the cube's memory", to_string(param), max_side));
    }
    pm = build_env_param_map(param, budget, radiance);
  } else {
    pm.width = pm.height = 1;
    pm.rgba = {0.0f, 0.0f, 0.0f, 1.0f};
  }
  vk::ImageSpec ms{VK_FORMAT_R32G32B32A32_SFLOAT, pm.width, pm.height, 1, 1, VK_SAMPLE_COUNT_1_BIT, false,
                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
  env_map_ = vk::Image(ctx_, ms, "environment_map");
  upload_image(ctx_, executor_, env_map_, pm.rgba.data(), pm.bytes(), kSampledInFragment);
  // The lat-long wraps in longitude; every map clamps at its other edges.
  env_map_sampler_ = vk::make_sampler(ctx_, "environment_map", VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                      0.0f, param == EnvParam::LatLong ? VK_SAMPLER_ADDRESS_MODE_REPEAT
                                                                       : VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  return cube;
}

void Renderer::set_capture_depth(bool on) {
  depth_readback_ = on ? vk::Buffer(ctx_, VkDeviceSize(width_) * height_ * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                    vk::MemoryUse::Readback, "capture_depth_readback")
                       : vk::Buffer();
}

std::vector<float> Renderer::read_dynamic_cube(size_t k) {
  if (!cubes_) fail(ErrorKind::Internal, "{}: the scene has no dynamic cube map", scene_.source.string());
  return cubes_->read(ctx_, executor_, k);
}

uint32_t Renderer::dynamic_cube_size(size_t k) const {
  if (!cubes_) fail(ErrorKind::Internal, "{}: the scene has no dynamic cube map", scene_.source.string());
  return cubes_->size(k);
}

VkSampleCountFlagBits Renderer::samples() const { return VkSampleCountFlagBits(scene_.render.msaa); }

FrameGraph Renderer::build_frame(double t, bool capture, const std::optional<DisplayTarget>& display) {
  using graph::ImageDesc;
  FrameGraph f;
  auto& g = f.graph;
  g.set_output_extent(width_, height_);  // for targets sized relative to the output
  // Every imported resource is bound at import (graph_import.hpp).
  const auto environment = import_owned(g, "environment", environment_, kSampledInFragment, kSampledInFragment);
  const auto env_map = import_owned(g, "environment_map", env_map_, kSampledInFragment, kSampledInFragment);
  const auto uniforms_h = import_owned(g, "frame_uniforms", uniforms_, kHostWritten, {});
  const auto view_uniforms_h = import_owned(g, "view_uniforms", view_uniforms_, kHostWritten, {});
  passes::SceneInputs in{uniforms_h, environment, linear_clamp_, linear_repeat_, env_map, env_map_sampler_};
  // The main camera's view; reflection techniques will add views of their own.
  View view;
  view.camera = camera_matrices(scene_.camera, double(width_) / double(height_));
  view.width = width_;
  view.height = height_;
  view.may_see_underside = water_ && water_->below_crests(scene_.camera.position.y);
  view.under_water = scene_.water.enabled && scene_.camera.position.y < scene_.water.height_m;
  const passes::ViewInputs vin{view_uniforms_h, width_, height_};

  FrameLayout layout{env_mean_};
  layout.has_water = scene_.water.enabled;
  auto hdr = passes::BackgroundPass::create_target(g, vin);
  // With render.msaa > 1 the geometry draws into a multisampled target that
  // the background, drawn last, resolves into hdr.
  const bool msaa = samples() != VK_SAMPLE_COUNT_1_BIT;
  std::optional<graph::ImageHandle> target, depth;  // the geometry's, created by the first to draw
  auto geometry_targets = [&] {
    if (!target) {
      target = msaa ? passes::BackgroundPass::create_msaa_target(g, vin, samples()) : hdr;
      depth = passes::create_scene_depth(g, vin, samples());
    }
  };
  // What every view of this frame shares: the objects' resources and the water's surface images.
  passes::ObjectInputs object_inputs;
  if (objects_) objects_->move_to(t);  // objects.N.motion
  if (cubes_) cubes_->move_to(t);
  if (objects_) object_inputs = objects_->import(g, in);
  std::vector<passes::SurfaceImages> surfaces;
  if (water_) surfaces = water_->add_surfaces(g, scene_.camera, t, layout);
  if (cubes_) {
    // Each cube face: the other objects, the water, the sky and the blended objects, single-sample.
    const auto draw_face = [&](const passes::ViewInputs& fv, View& face, uint32_t without) {
      face.may_see_underside = water_ && water_->below_crests(face.camera.position.y);
      auto ft = g.create_image("target", {passes::BackgroundPass::kHdrFormat, fv.width, fv.height});
      auto fd = passes::create_scene_depth(g, fv);
      const auto o = objects_->add_cube_face(g, in, fv, face.camera.position, face.camera.view_proj, object_inputs,
                                             without, ft, fd);
      bool drawn = o.hdr != ft;  // a new version: the other objects were drawn
      ft = o.hdr, fd = o.depth;
      if (water_)
        if (const auto w = water_->add_face(g, in, fv, face, surfaces, ft, fd); w.hdr)
          ft = *w.hdr, fd = *w.depth, drawn = true;
      ft = drawn ? background_pass_->add_behind(g, in, fv, ft, fd) : background_pass_->add(g, in, fv, ft);
      // The blended objects over it all, as in the camera's view.
      return objects_->add_cube_face_blended(g, in, fv, face.camera, object_inputs, without, ft, fd, drawn);
    };
    // All six faces in one multiview pass (engine/render/cube_multiview.hpp): the other objects and the sky.
    const auto draw_faces = [&](const passes::ViewInputs& fv, uint32_t without) {
      auto ft = g.create_image("target", {passes::BackgroundPass::kHdrFormat, fv.width, fv.height, 6});
      auto fd = g.create_image("depth", {passes::kSceneDepthFormat, fv.width, fv.height, 6});
      const auto o = objects_->add_cube_faces(g, in, fv, object_inputs, without, ft, fd);
      return o.hdr != ft ? background_pass_->add_behind(g, in, fv, o.hdr, o.depth) : background_pass_->add(g, in, fv, ft);
    };
    object_inputs.cubes = cubes_->add(g, draw_face, cubes_->multiview() ? DynamicCubes::DrawFaces(draw_faces)
                                                                        : DynamicCubes::DrawFaces{});
  }
  if (objects_) {
    geometry_targets();
    if (objects_->has_planar_mirrors()) {
      ObjectsModule::MirrorViewMore water_in_mirror;  // the water a mirror sees, over its objects
      if (water_)
        water_in_mirror = [&](const passes::ViewInputs& mv_in, View& mv, graph::ImageHandle t, graph::ImageHandle mask) {
          mv.may_see_underside = water_->below_crests(mv.camera.position.y);
          mv.under_water = mv.camera.position.y < scene_.water.height_m;
          const auto w = water_->add_mirror(g, in, mv_in, mv, view.camera.proj, surfaces, t, mask);
          return w.hdr ? std::pair(*w.hdr, *w.depth) : std::pair(t, mask);
        };
      auto mirrors = objects_->add_mirror_views(g, in, vin, view, object_inputs, water_in_mirror);
      object_inputs.mirrors = std::move(mirrors.views);
      object_inputs.mirror_distances = std::move(mirrors.distances);
    }
    auto o = objects_->add_opaque(g, in, vin, view.camera.position, std::move(object_inputs), *target, *depth);
    target = o.hdr, depth = o.depth;
    object_inputs = std::move(o.inputs);
  }
  if (water_) {
    const auto geometry = [&] {
      geometry_targets();
      return std::pair(*target, *depth);
    };
    const auto views = [&] {
      passes::WaterViews v;
      for (auto [w, out] : {std::pair(water_reflection_.get(), &v.reflection), std::pair(water_refraction_.get(), &v.refraction)})
        if (w) *out = w->add(g, in, *objects_, object_inputs, view);
      return v;
    };
    const auto w = water_->add(g, in, vin, view, surfaces, geometry, views);
    f.water.drawn = w.drawn;
    f.water.grid_on_screen = w.grid_on_screen;
    if (w.hdr) target = w.hdr, depth = w.depth;
  }
  // The background behind whatever was drawn, or everywhere; then blended
  // objects over it all. The last of them resolves the samples into hdr.
  const bool blended = objects_ && objects_->has_blended();
  const auto resolve = [&](bool last) { return msaa && last ? std::optional(hdr) : std::nullopt; };
  if (target) {
    auto behind = background_pass_->add_behind(g, in, vin, *target, *depth, resolve(!blended));
    if (objects_ && objects_->has_screen_glass()) {  // single-sample: nothing to resolve
      auto o = objects_->add_screen_glass(g, in, vin, view.camera.position, object_inputs, behind, *depth);
      behind = o.hdr, depth = o.depth;
    }
    hdr = blended ? objects_->add_blended(g, in, vin, view.camera.position, view.camera.forward, object_inputs, behind,
                                          *depth, resolve(true))
                  : behind;
  } else {
    hdr = background_pass_->add(g, in, vin, hdr);
  }
  const auto uniforms = make_frame_uniforms(scene_, layout);
  std::memcpy(uniforms_.mapped(), &uniforms, sizeof(uniforms));
  const auto view_uniforms = make_view_uniforms(view);
  std::memcpy(view_uniforms_.mapped(), &view_uniforms, sizeof(view_uniforms));

  depth_captured_ = false;
  if (capture) {
    const auto readback = import_owned(g, "capture_readback", readback_, {}, kHostRead, true);
    passes::add_capture_pass(g, hdr, readback, width_, height_);
    if (depth_readback_.get() && depth && !msaa) {
      const auto dr = import_owned(g, "capture_depth_readback", depth_readback_, {}, kHostRead, true);
      passes::add_depth_capture_pass(g, *depth, dr, width_, height_);
      depth_captured_ = true;
    }
  }
  graph::ImageHandle display_h;
  if (display) {
    const auto& s = display->spec;
    display_h = g.import_image("display", ImageDesc{s.format, s.width, s.height}, display->initial,
                               display->final_state, true, display->image);
  } else {
    display_h = g.create_image("display", g.output_relative(VK_FORMAT_R8G8B8A8_UNORM));
  }
  tonemap_pass_->add(g, in, hdr, display_h, float(scene_.render.exposure));
  f.compiled = g.compile();
  return f;
}

void Renderer::commit_frame() {
  if (water_) water_->commit_frame();
  if (objects_) objects_->commit_frame();
  if (cubes_) cubes_->commit_frame();
}

void Renderer::record(FrameGraph& f, VkCommandBuffer cmd) {
  // Per-pass timestamps only where they are GPU times (the demo shows them there).
  executor_.record(f.graph, f.compiled, cmd, whole_frame_mode_for(ctx_) == PassTimingMode::Timestamps);
  commit_frame();  // the caller submits what was recorded
}

SubmittedFrame Renderer::display_frame(double t, const DisplayTarget& display, PassTimingMode timing) {
  auto frame = build_frame(t, false, display);
  auto submitted = submit_frame(ctx_, executor_, frame.graph, frame.compiled, timing);
  commit_frame();
  return submitted;
}

FrameCapture Renderer::capture(double t, PassTimingMode timing, std::optional<uint32_t> alone) {
  auto frame = build_frame(t, true, std::nullopt);
  auto submitted = submit_frame(ctx_, executor_, frame.graph, frame.compiled, timing, alone);
  if (!alone) commit_frame();  // timed alone: the same frame is run again to compare
  FrameCapture out;
  out.timing = timing;
  out.passes = std::move(submitted.passes);
  out.frame_ms = submitted.frame_ms;
  out.culled = frame.compiled.culled;
  out.dot = graph::to_dot(frame.compiled);
  out.graph_json = graph::to_json(frame.compiled);
  out.grid_visible = frame.water.drawn;
  out.grid_on_screen = frame.water.grid_on_screen;
  readback_.invalidate();
  out.radiance = image::FloatImage(width_, height_, 4);
  std::memcpy(out.radiance.data.data(), readback_.mapped(), out.radiance.data.size() * sizeof(float));
  if (depth_captured_) {
    depth_readback_.invalidate();
    out.depth.resize(size_t(width_) * height_);
    std::memcpy(out.depth.data(), depth_readback_.mapped(), out.depth.size() * sizeof(float));
  }
  return out;
}

} // namespace snell::render
