#include "engine/trace/reference_tracer.hpp"
#include "engine/optics/fresnel.hpp"
#include "engine/optics/refraction.hpp"
#include "engine/render/camera.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace snell::trace {
namespace {

constexpr double kOffset = 1e-7;  // m: new rays start this far off the surface, on their side

glm::dvec3 reflect(const glm::dvec3& d, const glm::dvec3& n) { return d - 2.0 * glm::dot(d, n) * n; }

glm::dvec3 only(int channel, const glm::dvec3& v) {
  if (channel < 0) return v;
  glm::dvec3 out(0.0);
  out[channel] = v[channel];
  return out;
}

// At a glass interface: the normal on the ray's side, the index ratio
// n_from / n_to, and whether the ray enters.
struct Interface {
  glm::dvec3 n;
  double eta;
  bool entering;
};
Interface at_glass(const Hit& h, const Ray& r, double ior) {
  const bool entering = glm::dot(r.dir, h.normal) < 0;
  return {entering ? h.normal : -h.normal, entering ? 1.0 / ior : ior, entering};
}

glm::dvec3 trace(const TraceScene& scene, const Ray& ray, int channel, int depth, double weight) {
  const auto hit = scene.intersect(ray);
  if (!hit) return only(channel, scene.environment(ray.dir));
  if (depth >= kMaxDepth || weight < kMinWeight) return glm::dvec3(0.0);
  const Surface& s = scene.surface(hit->object);
  const glm::dvec3 n = glm::dot(ray.dir, hit->normal) < 0 ? hit->normal : -hit->normal;  // facing the ray
  const double cos_i = std::clamp(-glm::dot(ray.dir, n), 0.0, 1.0);
  const Ray reflected{hit->point + n * kOffset, glm::normalize(reflect(ray.dir, n))};
  switch (s.kind) {
  case Surface::Kind::Mirror: return trace(scene, reflected, channel, depth + 1, weight);
  case Surface::Kind::Metal: {
    glm::dvec3 f;
    for (int c = 0; c < 3; ++c) f[c] = optics::fresnel_exact(cos_i, s.metal[size_t(c)]);
    return f * trace(scene, reflected, channel, depth + 1, weight * std::max({f.x, f.y, f.z}));
  }
  case Surface::Kind::Glass: break;
  }
  // Glass: one index for all channels, or the traced channel's.
  const double ior = s.ior[size_t(channel < 0 ? 1 : channel)];
  const Interface i = at_glass(*hit, ray, ior);
  // The segment just travelled was inside when the ray now leaves.
  glm::dvec3 absorbed(1.0);
  if (!i.entering)
    for (int c = 0; c < 3; ++c) absorbed[c] = std::exp(-s.absorption[c] * hit->t);
  const double f = optics::fresnel_exact(cos_i, 1.0 / i.eta);  // far over near
  glm::dvec3 out = f * trace(scene, reflected, channel, depth + 1, weight * f);
  if (const auto t = optics::refract(ray.dir, i.n, i.eta); t && f < 1.0) {
    const double w = (1.0 - f) * s.transmission;
    const Ray refracted{hit->point - i.n * kOffset, glm::normalize(*t)};
    out += w * trace(scene, refracted, channel, depth + 1, weight * w);
  }
  return absorbed * out;
}

} // namespace

glm::dvec3 trace_ray(const TraceScene& scene, const Ray& ray, int channel) {
  return trace(scene, ray, channel, 0, 1.0);
}

std::vector<Ray> refracted_path(const TraceScene& scene, const Ray& ray, int steps, int channel) {
  std::vector<Ray> path{ray};
  for (int k = 0; k < steps; ++k) {
    const Ray& r = path.back();
    const auto hit = scene.intersect(r);
    if (!hit) break;
    const Interface i = at_glass(*hit, r, scene.surface(hit->object).ior[size_t(channel)]);
    if (const auto t = optics::refract(r.dir, i.n, i.eta))
      path.push_back({hit->point - i.n * kOffset, glm::normalize(*t)});
    else
      path.push_back({hit->point + i.n * kOffset, glm::normalize(reflect(r.dir, i.n))});
  }
  return path;
}

image::FloatImage render_reference(const scene::Scene& s, unsigned threads) {
  const TraceScene scene(s);
  const uint32_t w = uint32_t(s.render.width), h = uint32_t(s.render.height);
  const auto cam = render::camera_matrices(s.camera, double(w) / double(h));
  const glm::dmat4 inv = glm::inverse(cam.view_proj);
  bool dispersive = false;
  for (size_t i = 0; i < scene.size(); ++i)
    dispersive |= scene.surface(i).kind == Surface::Kind::Glass && scene.surface(i).ior[0] != scene.surface(i).ior[2];
  const int n = s.techniques.reference_samples;
  image::FloatImage img(w, h, 4);
  std::atomic<uint32_t> next_row{0};
  auto work = [&] {
    for (uint32_t y = next_row++; y < h; y = next_row++)
      for (uint32_t x = 0; x < w; ++x) {
        glm::dvec3 sum(0.0);
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            // Vulkan clip space: x right, y down, reversed Z (near at z = 1).
            const double px = (x + (i + 0.5) / n) / w * 2.0 - 1.0, py = (y + (j + 0.5) / n) / h * 2.0 - 1.0;
            const glm::dvec4 far_h = inv * glm::dvec4(px, py, 0.5, 1.0);
            const glm::dvec3 dir = glm::normalize(glm::dvec3(far_h) / far_h.w - cam.position);
            const Ray ray{cam.position, dir};
            if (!dispersive) sum += trace_ray(scene, ray);
            else
              for (int c = 0; c < 3; ++c) sum += trace_ray(scene, ray, c);
          }
        sum /= double(n * n);
        for (int c = 0; c < 3; ++c) img.at(x, y, c) = float(sum[c]);
        img.at(x, y, 3) = 1.0f;
      }
  };
  const unsigned count = std::max(1u, threads ? threads : std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < count; ++k) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return img;
}

} // namespace snell::trace
