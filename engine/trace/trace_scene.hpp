#pragma once
// The scene as the reference ray tracer sees it: analytic shapes (sphere,
// box, plane) with their transforms, the surfaces it traces exactly (glass
// volumes, mirrors, smooth metals) and the environment, all in double
// precision. Built from a scene::Scene; anything else it cannot trace (water,
// glTF, rough or diffuse materials, thin-walled glass) is a bad input naming
// the field. The environment follows OpenEXR's envmap conventions, as the
// GPU path does: the EXR looked up bilinearly in the source map (not the
// GPU's resampled cube), or the analytic sky with the sun's disk.
#include "engine/image/envmap.hpp"
#include "engine/scene/scene.hpp"

#include <array>
#include <complex>
#include <optional>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace snell::trace {

struct Ray {
  glm::dvec3 origin, dir;  // dir unit
};

struct Hit {
  double t = 0;          // along the ray
  glm::dvec3 point;
  glm::dvec3 normal;     // unit, outward (for a plane: its +Y side)
  size_t object = 0;
};

struct Surface {
  enum class Kind { Glass, Mirror, Metal } kind = Kind::Mirror;
  std::array<double, 3> ior{1.5, 1.5, 1.5};             // glass, per channel (dispersion)
  glm::dvec3 absorption{0.0};                           // glass: per metre inside
  double transmission = 1.0;                            // glass
  std::array<std::complex<double>, 3> metal{};          // metal: n + ik per channel
  bool closed = true;                                   // sphere, box: has an inside
};

class TraceScene {
public:
  explicit TraceScene(const scene::Scene& s);

  // The nearest hit with t > t_min.
  std::optional<Hit> intersect(const Ray& r, double t_min = 1e-9) const;
  const Surface& surface(size_t object) const { return shapes_[object].surface; }
  size_t size() const { return shapes_.size(); }
  // Radiance arriving along -d from the environment (d unit, pointing away).
  glm::dvec3 environment(const glm::dvec3& d) const;

private:
  struct Shape {
    scene::Object::Shape shape;
    glm::dmat4 to_object;
    glm::dmat3 normal_to_world;
    double radius = 0;
    glm::dvec3 half{0.5};  // box half extents, plane half x / z
    Surface surface;
  };
  std::vector<Shape> shapes_;
  bool exr_ = false;
  image::EnvMap map_;
  double intensity_ = 1, sun_intensity_ = 0, cos_sun_ = 1;
  glm::dvec3 sun_dir_{0, 1, 0}, sun_{0.0};
  double turbidity_ = 3;
};

} // namespace snell::trace
