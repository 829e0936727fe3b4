#pragma once
// The reference ray tracer (techniques.refraction reference): a ground truth
// for the GPU's refraction and reflection of analytic objects in an
// environment, in double precision, deterministic.
// - At every glass interface it follows both the reflected and the refracted
//   ray, weighted by the exact unpolarised Fresnel reflectance (engine/optics)
//   and 1 minus it; past the critical angle only the reflection (total
//   internal reflection). Inside glass the light is absorbed per channel over
//   the distance it travels (Beer-Lambert). With dispersion each channel is
//   traced with its own index.
// - Mirrors reflect all light; smooth metals by the exact conductor Fresnel
//   per channel.
// - A path ends in the environment, or after kMaxDepth interfaces, or when
//   its weight falls below kMinWeight (both count as darkness).
// - Each pixel is the mean of n x n stratified rays through it (a box
//   filter; techniques.reference.samples), the camera as the renderer's
//   (engine/render/camera.hpp), so the images line up pixel for pixel.
#include "engine/image/float_image.hpp"
#include "engine/trace/trace_scene.hpp"

#include <vector>

namespace snell::trace {

constexpr int kMaxDepth = 16;
constexpr double kMinWeight = 1e-5;

// Radiance along the ray; channel -1 traces R, G and B together (glass with
// one index), 0..2 only that channel with its own index (the others are 0).
glm::dvec3 trace_ray(const TraceScene& scene, const Ray& ray, int channel = -1);

// One step along the refracted branch only, for tests of the geometry: the
// rays after each interface, starting with `ray`, until it leaves every
// object or n steps have passed (total internal reflection reflects).
std::vector<Ray> refracted_path(const TraceScene& scene, const Ray& ray, int steps, int channel = 1);

// The image of the scene's camera, RGBA (alpha 1), top row first; threads
// share the rows (the result does not depend on their number).
image::FloatImage render_reference(const scene::Scene& s, unsigned threads = 0);

} // namespace snell::trace
