#include "engine/trace/trace_scene.hpp"
#include "engine/core/error.hpp"
#include "engine/image/exr_read.hpp"
#include "engine/objects/material_params.hpp"
#include "engine/objects/mesh.hpp"
#include "engine/render/env_cube.hpp"
#include "engine/render/sky_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace snell::trace {
namespace {

using ShapeKind = scene::Object::Shape;
using Type = scene::Material::Type;

Surface surface_of(const scene::Object& o, const std::string& at) {
  const auto& m = o.material;
  Surface s;
  s.closed = o.shape != ShapeKind::Plane;
  switch (m.type) {
  case Type::Glass: {
    if (!s.closed) bad_input("{}: a glass plane has no volume; the reference traces glass spheres and boxes", at);
    if (m.thickness <= 0)
      bad_input("{}.material.thickness = 0 is a thin wall; the reference traces glass volumes (set it > 0)", at);
    s.kind = Surface::Kind::Glass;
    const double spread = (m.ior - 1.0) * 0.025 * m.dispersion;  // KHR_materials_dispersion's half-spread
    s.ior = {m.ior - spread, m.ior, m.ior + spread};
    if (m.attenuation_distance > 0)
      for (int c = 0; c < 3; ++c)
        s.absorption[c] = -std::log(std::max(m.attenuation_color[c], 1e-6)) / m.attenuation_distance;
    s.transmission = m.transmission;
    return s;
  }
  case Type::Mirror: s.kind = Surface::Kind::Mirror; return s;
  case Type::Metal: {
    if (m.roughness > 0)
      bad_input("{}.material.roughness = {}: the reference traces smooth metals only (roughness 0)", at, m.roughness);
    s.kind = Surface::Kind::Metal;
    const auto ior = objects::metal_ior(m);
    for (int c = 0; c < 3; ++c) s.metal[size_t(c)] = {ior[size_t(c)].x, ior[size_t(c)].y};
    return s;
  }
  default:
    bad_input("{}.material.type = {}: the reference traces glass, mirrors and smooth metals in an environment", at,
              scene::to_string(m.type));
  }
}

} // namespace

TraceScene::TraceScene(const scene::Scene& s) {
  const std::string file = s.source.string();
  if (s.water.enabled)
    bad_input("{}: techniques.refraction = reference traces objects in an environment; set water.model = none", file);
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const auto& o = s.objects[i];
    const std::string at = fmt::format("{}: objects.{} ('{}')", file, i, o.name);
    if (o.shape == ShapeKind::Gltf) bad_input("{}.shape = gltf: the reference traces spheres, boxes and planes", at);
    Shape sh;
    sh.shape = o.shape;
    const glm::dmat4 to_world = objects::object_to_world(o.position, o.rotation_deg, 1.0);
    sh.to_object = glm::inverse(to_world);
    sh.normal_to_world = glm::transpose(glm::dmat3(sh.to_object));
    sh.radius = o.radius;
    if (o.shape == ShapeKind::Box && o.size.size() == 3) sh.half = glm::dvec3(o.size[0], o.size[1], o.size[2]) * 0.5;
    if (o.shape == ShapeKind::Plane && o.size.size() == 2) sh.half = glm::dvec3(o.size[0], 0, o.size[1]) * 0.5;
    sh.surface = surface_of(o, at);
    shapes_.push_back(sh);
  }
  const auto& env = s.environment;
  intensity_ = env.intensity;
  exr_ = env.type == scene::Environment::Type::Exr;
  if (exr_) {
    if (env.path.empty()) bad_input("{}: environment.type is 'exr' but environment.path is empty", file);
    map_ = image::read_envmap(env.path);
  } else {
    sun_dir_ = glm::normalize(env.sun_direction);
    turbidity_ = env.turbidity;
    sun_ = render::sun_radiance({sun_dir_, turbidity_});
    sun_intensity_ = env.sun_intensity;
    cos_sun_ = std::cos(render::kSunAngularRadius);
  }
}

std::optional<Hit> TraceScene::intersect(const Ray& r, double t_min) const {
  std::optional<Hit> best;
  for (size_t i = 0; i < shapes_.size(); ++i) {
    const Shape& sh = shapes_[i];
    // In object space; t is the same parameter along the world ray (an affine map).
    const glm::dvec3 o(sh.to_object * glm::dvec4(r.origin, 1.0)), d(sh.to_object * glm::dvec4(r.dir, 0.0));
    double t = std::numeric_limits<double>::infinity();
    glm::dvec3 n_obj(0.0);
    if (sh.shape == ShapeKind::Sphere) {
      const double a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - sh.radius * sh.radius;
      const double disc = b * b - a * c;
      if (disc < 0) continue;
      const double q = std::sqrt(disc);
      for (double root : {(-b - q) / a, (-b + q) / a})
        if (root > t_min) {
          t = root;
          break;
        }
      if (!std::isfinite(t)) continue;
      n_obj = (o + t * d) / sh.radius;
    } else if (sh.shape == ShapeKind::Box) {
      double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
      int a0 = 0, a1 = 0;
      bool miss = false;
      for (int k = 0; k < 3 && !miss; ++k) {
        if (d[k] == 0.0) {
          miss = std::abs(o[k]) > sh.half[k];
          continue;
        }
        double lo = (-sh.half[k] - o[k]) / d[k], hi = (sh.half[k] - o[k]) / d[k];
        if (lo > hi) std::swap(lo, hi);
        if (lo > t0) t0 = lo, a0 = k;
        if (hi < t1) t1 = hi, a1 = k;
      }
      if (miss || t0 > t1) continue;
      int axis = 0;
      if (t0 > t_min) t = t0, axis = a0;
      else if (t1 > t_min) t = t1, axis = a1;
      else continue;
      const glm::dvec3 p = o + t * d;
      n_obj[axis] = p[axis] > 0 ? 1.0 : -1.0;
    } else {  // plane y = 0
      if (d.y == 0.0) continue;
      const double root = -o.y / d.y;
      const glm::dvec3 p = o + root * d;
      if (root <= t_min || std::abs(p.x) > sh.half.x || std::abs(p.z) > sh.half.z) continue;
      t = root;
      n_obj = {0, 1, 0};
    }
    if (!best || t < best->t) best = Hit{t, r.origin + t * r.dir, glm::normalize(sh.normal_to_world * n_obj), i};
  }
  return best;
}

glm::dvec3 TraceScene::environment(const glm::dvec3& d) const {
  if (exr_) return glm::dvec3(render::sample_envmap_bilinear(map_, d)) * intensity_;
  glm::dvec3 l = render::sky_radiance({sun_dir_, turbidity_}, d) * intensity_;
  if (glm::dot(d, sun_dir_) >= cos_sun_) l += sun_ * sun_intensity_;
  return l;
}

} // namespace snell::trace
