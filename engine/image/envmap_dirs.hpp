#pragma once
// OpenEXR environment-map conventions (ImfEnvmap.h), reimplemented in double
// precision. Tests compare these against Imf::LatLongMap / Imf::CubeMap.
//
// FRAME. OpenEXR's environment directions are (x, y, z) with +Y up; snell's
// world is right-handed with +Y up, and the mapping is the IDENTITY: a world
// direction d is looked up as OpenEXR direction d, unchanged.
//
// PIXEL SPACE. y-down: pixel (x, y) has its centre at integer coordinates
// (x, y); row min.y is the top row. A PixelWindow is an inclusive box like
// Imath::Box2i (an image loaded by read_envmap has min (0,0), max (w-1,h-1)).
//
// LAT-LONG. latitude in [-pi/2, pi/2] (+pi/2 = +Y, top row), longitude in
// (-pi, pi], longitude = atan2(x, z): 0 is +Z (image centre column),
// +pi/2 is +X (a quarter of the way from the left), -pi/2 is -X, +-pi is -Z
// (the seam: BOTH the leftmost column min.x (+pi) and rightmost max.x (-pi)
// pixel centres lie on it; the 2*pi span covers (max.x - min.x) pixel steps):
//   direction = (sin(lon) cos(lat), sin(lat), cos(lon) cos(lat))
//   px = (0.5 - lon / (2 pi)) * (max.x - min.x) + min.x
//   py = (0.5 - lat / pi)     * (max.y - min.y) + min.y
//
// CUBE. Faces +X, -X, +Y, -Y, +Z, -Z stacked top to bottom in one image of
// width s and height 6s (face f covers rows f*s .. f*s+s-1, relative to the
// window origin, as in Imf::CubeMap::dataWindowForFace which ignores
// dataWindow.min). Within a face, position pif in [0, s-1]^2:
//   a = pif / (s - 1) * 2 - 1 (0 if s == 1);  direction (unnormalised):
//   +X: ( 1, a.x, a.y)   -X: (-1, a.x, a.y)   +Y: (a.x,  1, a.y)
//   -Y: (a.x, -1, a.y)   +Z: (a.x, a.y,  1)   -Z: (a.x, a.y, -1)
// and face pixel -> map pixel (fy0 = f*s top row, fy1 = f*s + s - 1):
//   +X: (pif.y, fy1 - pif.x)      -X: (s-1 - pif.y, fy1 - pif.x)
//   +Y: (pif.x, fy1 - pif.y)      -Y: (pif.x, fy0 + pif.y)
//   +Z: (s-1 - pif.x, fy1 - pif.y) -Z: (pif.x, fy1 - pif.y)
// The face is the major axis (ties: x before y before z, as in OpenEXR).
//
// GLSL (same math; dir need not be normalised; texel centres at (i+0.5)/N):
//   // lat-long, sampler2D of size (W, H):
//   vec2 latlong_uv(vec3 d, vec2 size) {
//     float lon = (d.x == 0.0 && d.z == 0.0) ? 0.0 : atan(d.x, d.z); // atan2(x, z)
//     float lat = asin(clamp(d.y / length(d), -1.0, 1.0));
//     vec2 p = vec2(0.5 - lon / (2.0 * PI), 0.5 - lat / PI) * (size - 1.0); // pixel position
//     return (p + 0.5) / size;
//   }
//   // cube in OpenEXR layout as a sampler2D of size (S, 6S):
//   vec2 exrcube_uv(vec3 d, float S) {
//     vec3 a = abs(d); int f; vec2 q;             // q = pif / (S-1) in [0,1]
//     if (a.x >= a.y && a.x >= a.z) { f = d.x > 0.0 ? 0 : 1; q = (d.yz / a.x + 1.0) * 0.5; }
//     else if (a.y >= a.z)          { f = d.y > 0.0 ? 2 : 3; q = (d.xz / a.y + 1.0) * 0.5; }
//     else                          { f = d.z > 0.0 ? 4 : 5; q = (d.xy / a.z + 1.0) * 0.5; }
//     vec2 pif = q * (S - 1.0); float y1 = float(f) * S + S - 1.0; vec2 p;
//     if (f == 0) p = vec2(pif.y, y1 - pif.x);
//     else if (f == 1) p = vec2(S - 1.0 - pif.y, y1 - pif.x);
//     else if (f == 3) p = vec2(pif.x, y1 - (S - 1.0) + pif.y);
//     else if (f == 4) p = vec2(S - 1.0 - pif.x, y1 - pif.y);
//     else p = vec2(pif.x, y1 - pif.y);           // f == 2 or 5
//     return (p + 0.5) / vec2(S, 6.0 * S);
//   }
// (The lat-long asin form equals OpenEXR's acos/asin split mathematically;
// OpenEXR switches to acos near the poles only for float accuracy.)
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace snell::image {

struct PixelWindow {
  glm::ivec2 min{0, 0};
  glm::ivec2 max{0, 0}; // inclusive
};
inline PixelWindow pixel_window(int width, int height) { return {{0, 0}, {width - 1, height - 1}}; }

// ---- lat-long: glm::dvec2 "latlong" is (latitude, longitude), as Imf::V2f ----
// Zero direction: latitude NaN, longitude 0 (exactly as OpenEXR).
glm::dvec2 latlong_from_direction(const glm::dvec3& dir);                         // Imf::LatLongMap::latLong(dir)
glm::dvec2 latlong_from_pixel(const PixelWindow& w, const glm::dvec2& pixel);     // latLong(dw, pixel)
glm::dvec2 latlong_pixel_from_latlong(const PixelWindow& w, const glm::dvec2& ll); // pixelPosition(dw, ll)
glm::dvec2 latlong_pixel_from_direction(const PixelWindow& w, const glm::dvec3& dir); // pixelPosition(dw, dir)
glm::dvec3 latlong_direction_from_pixel(const PixelWindow& w, const glm::dvec2& pixel); // direction(dw, pixel), unit

// ---- cube ----
enum class CubeFace { PosX = 0, NegX, PosY, NegY, PosZ, NegZ }; // == Imf::CubeMapFace
struct CubeFacePosition {
  CubeFace face = CubeFace::PosX;
  glm::dvec2 pif{0.0}; // position in face, [0, s-1]^2
};

int cube_face_size(const PixelWindow& w);                        // sizeOfFace
PixelWindow cube_face_window(CubeFace face, const PixelWindow& w); // dataWindowForFace
glm::dvec2 cube_pixel_from_face(CubeFace face, const PixelWindow& w, const glm::dvec2& pif); // pixelPosition
CubeFacePosition cube_face_from_direction(const glm::dvec3& dir, const PixelWindow& w);     // faceAndPixelPosition
glm::dvec3 cube_direction_from_face(CubeFace face, const PixelWindow& w, const glm::dvec2& pif); // direction (not unit)
glm::dvec2 cube_pixel_from_direction(const PixelWindow& w, const glm::dvec3& dir);

} // namespace snell::image
