#include "engine/image/envmap_dirs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace snell::image {
namespace {
constexpr double kPi = std::numbers::pi;
double sign(double a) { return a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0); }
} // namespace

glm::dvec2 latlong_from_direction(const glm::dvec3& d) {
  const double r = std::sqrt(d.z * d.z + d.x * d.x);
  const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  const double lat = r < std::abs(d.y) ? std::acos(r / len) * sign(d.y) : std::asin(d.y / len);
  const double lon = (d.z == 0 && d.x == 0) ? 0.0 : std::atan2(d.x, d.z);
  return {lat, lon};
}

glm::dvec2 latlong_from_pixel(const PixelWindow& w, const glm::dvec2& p) {
  double lat = 0.0, lon = 0.0;
  if (w.max.y > w.min.y) lat = -kPi * ((p.y - w.min.y) / double(w.max.y - w.min.y) - 0.5);
  if (w.max.x > w.min.x) lon = -2.0 * kPi * ((p.x - w.min.x) / double(w.max.x - w.min.x) - 0.5);
  return {lat, lon};
}

glm::dvec2 latlong_pixel_from_latlong(const PixelWindow& w, const glm::dvec2& ll) {
  const double x = ll.y / (-2.0 * kPi) + 0.5;
  const double y = ll.x / (-kPi) + 0.5;
  return {x * double(w.max.x - w.min.x) + w.min.x, y * double(w.max.y - w.min.y) + w.min.y};
}

glm::dvec2 latlong_pixel_from_direction(const PixelWindow& w, const glm::dvec3& dir) {
  return latlong_pixel_from_latlong(w, latlong_from_direction(dir));
}

glm::dvec3 latlong_direction_from_pixel(const PixelWindow& w, const glm::dvec2& p) {
  const glm::dvec2 ll = latlong_from_pixel(w, p);
  return {std::sin(ll.y) * std::cos(ll.x), std::sin(ll.x), std::cos(ll.y) * std::cos(ll.x)};
}

int cube_face_size(const PixelWindow& w) {
  return std::min(w.max.x - w.min.x + 1, (w.max.y - w.min.y + 1) / 6);
}

PixelWindow cube_face_window(CubeFace face, const PixelWindow& w) {
  const int s = cube_face_size(w);
  PixelWindow f;
  f.min = {0, int(face) * s};
  f.max = {s - 1, int(face) * s + s - 1};
  return f;
}

glm::dvec2 cube_pixel_from_face(CubeFace face, const PixelWindow& w, const glm::dvec2& pif) {
  const PixelWindow f = cube_face_window(face, w);
  switch (face) {
  case CubeFace::PosX: return {f.min.x + pif.y, f.max.y - pif.x};
  case CubeFace::NegX: return {f.max.x - pif.y, f.max.y - pif.x};
  case CubeFace::PosY: return {f.min.x + pif.x, f.max.y - pif.y};
  case CubeFace::NegY: return {f.min.x + pif.x, f.min.y + pif.y};
  case CubeFace::PosZ: return {f.max.x - pif.x, f.max.y - pif.y};
  case CubeFace::NegZ: return {f.min.x + pif.x, f.max.y - pif.y};
  }
  return {0.0, 0.0};
}

CubeFacePosition cube_face_from_direction(const glm::dvec3& d, const PixelWindow& w) {
  const double s1 = double(cube_face_size(w) - 1);
  const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  CubeFacePosition r;
  if (ax >= ay && ax >= az) {
    if (ax == 0) return {CubeFace::PosX, {0.0, 0.0}}; // (0,0,0), as OpenEXR
    r.pif = {(d.y / ax + 1) / 2 * s1, (d.z / ax + 1) / 2 * s1};
    r.face = d.x > 0 ? CubeFace::PosX : CubeFace::NegX;
  } else if (ay >= az) {
    r.pif = {(d.x / ay + 1) / 2 * s1, (d.z / ay + 1) / 2 * s1};
    r.face = d.y > 0 ? CubeFace::PosY : CubeFace::NegY;
  } else {
    r.pif = {(d.x / az + 1) / 2 * s1, (d.y / az + 1) / 2 * s1};
    r.face = d.z > 0 ? CubeFace::PosZ : CubeFace::NegZ;
  }
  return r;
}

glm::dvec3 cube_direction_from_face(CubeFace face, const PixelWindow& w, const glm::dvec2& pif) {
  const int s = cube_face_size(w);
  glm::dvec2 a{0.0, 0.0};
  if (s > 1) a = {pif.x / double(s - 1) * 2 - 1, pif.y / double(s - 1) * 2 - 1};
  switch (face) {
  case CubeFace::PosX: return {1, a.x, a.y};
  case CubeFace::NegX: return {-1, a.x, a.y};
  case CubeFace::PosY: return {a.x, 1, a.y};
  case CubeFace::NegY: return {a.x, -1, a.y};
  case CubeFace::PosZ: return {a.x, a.y, 1};
  case CubeFace::NegZ: return {a.x, a.y, -1};
  }
  return {1, 0, 0};
}

glm::dvec2 cube_pixel_from_direction(const PixelWindow& w, const glm::dvec3& dir) {
  const CubeFacePosition fp = cube_face_from_direction(dir, w);
  return cube_pixel_from_face(fp.face, w, fp.pif);
}

} // namespace snell::image
