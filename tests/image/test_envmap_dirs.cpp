// envmap_dirs (double precision reimplementation) against OpenEXR's own
// Imf::LatLongMap / Imf::CubeMap (float). Where OpenEXR's float arithmetic
// is exact (cube face selection, face<->pixel maps, directions on dyadic
// grids) results must agree to 1e-9. Lat-long uses float trigonometry in
// OpenEXR, so there the tolerance is float precision: 4e-6 rad for angles
// and 4e-6 * (map size) for pixel positions (a few float ulps).
#include "engine/image/envmap_dirs.hpp"

#include <gtest/gtest.h>

#include <ImfEnvmap.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace snell::image;

namespace {
Imath::Box2i box(const PixelWindow& w) { return Imath::Box2i(Imath::V2i(w.min.x, w.min.y), Imath::V2i(w.max.x, w.max.y)); }
glm::dvec3 d3(const Imath::V3f& v) { return {v.x, v.y, v.z}; }
Imath::V3f v3(const glm::dvec3& v) { return Imath::V3f(float(v.x), float(v.y), float(v.z)); }
} // namespace

TEST(EnvmapDirs, LatLongMatchesOpenExr) {
  std::mt19937 rng(1);
  std::normal_distribution<float> n(0, 1);
  std::uniform_real_distribution<float> u(0, 1);
  const PixelWindow windows[] = {{{0, 0}, {1023, 511}}, {{-7, 13}, {200, 116}}, {{0, 0}, {1, 0}}};
  for (const PixelWindow& w : windows) {
    const Imath::Box2i b = box(w);
    const double scale = 4e-6 * std::max(1, std::max(w.max.x - w.min.x, w.max.y - w.min.y));
    for (int i = 0; i < 2000; ++i) {
      const Imath::V3f dir(n(rng), n(rng), n(rng));
      const Imath::V2f ll = Imf::LatLongMap::latLong(dir);
      const glm::dvec2 mll = latlong_from_direction(d3(dir));
      ASSERT_NEAR(mll.x, ll.x, 4e-6);
      ASSERT_NEAR(mll.y, ll.y, 4e-6);
      const Imath::V2f pp = Imf::LatLongMap::pixelPosition(b, dir);
      const glm::dvec2 mpp = latlong_pixel_from_direction(w, d3(dir));
      ASSERT_NEAR(mpp.x, pp.x, scale) << i;
      ASSERT_NEAR(mpp.y, pp.y, scale) << i;
      const Imath::V2f pix(w.min.x + u(rng) * (w.max.x - w.min.x), w.min.y + u(rng) * (w.max.y - w.min.y));
      const Imath::V3f d = Imf::LatLongMap::direction(b, pix);
      const glm::dvec3 md = latlong_direction_from_pixel(w, {pix.x, pix.y});
      ASSERT_NEAR(md.x, d.x, 4e-6);
      ASSERT_NEAR(md.y, d.y, 4e-6);
      ASSERT_NEAR(md.z, d.z, 4e-6);
      const Imath::V2f lp = Imf::LatLongMap::latLong(b, pix);
      const glm::dvec2 mlp = latlong_from_pixel(w, {pix.x, pix.y});
      ASSERT_NEAR(mlp.x, lp.x, 4e-6);
      ASSERT_NEAR(mlp.y, lp.y, 4e-6);
    }
  }
  // Special directions, exact in float too.
  const Imath::Box2i b(Imath::V2i(0, 0), Imath::V2i(1024, 512));
  const PixelWindow w{{0, 0}, {1024, 512}};
  for (const glm::dvec3& d : {glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 0)}) {
    const Imath::V2f pp = Imf::LatLongMap::pixelPosition(b, v3(d));
    const glm::dvec2 m = latlong_pixel_from_direction(w, d);
    EXPECT_NEAR(m.x, pp.x, 1e-9);
    if (d == glm::dvec3(0.0)) { // zero direction: NaN latitude in OpenEXR, and here
      EXPECT_TRUE(std::isnan(m.y) && std::isnan(pp.y));
    } else {
      EXPECT_NEAR(m.y, pp.y, 1e-9);
    }
  }
}

TEST(EnvmapDirs, CubeMatchesOpenExrExactly) {
  // s - 1 = 256 (a power of two) and integer in-face positions: every
  // OpenEXR float operation is exact, so agreement must be to 1e-9.
  for (const PixelWindow& w : {PixelWindow{{0, 0}, {256, 6 * 257 - 1}}, PixelWindow{{5, -3}, {5 + 256, -3 + 6 * 257 - 1}}}) {
    const Imath::Box2i b = box(w);
    ASSERT_EQ(cube_face_size(w), Imf::CubeMap::sizeOfFace(b));
    for (int f = 0; f < 6; ++f) {
      const auto face = Imf::CubeMapFace(f);
      const Imath::Box2i fw = Imf::CubeMap::dataWindowForFace(face, b);
      const PixelWindow mfw = cube_face_window(CubeFace(f), w);
      EXPECT_EQ(mfw.min.x, fw.min.x);
      EXPECT_EQ(mfw.min.y, fw.min.y);
      EXPECT_EQ(mfw.max.x, fw.max.x);
      EXPECT_EQ(mfw.max.y, fw.max.y);
      for (int y = 0; y <= 256; y += 4)
        for (int x = 0; x <= 256; x += 4) {
          const Imath::V2f pif{float(x), float(y)};
          const Imath::V2f pp = Imf::CubeMap::pixelPosition(face, b, pif);
          const glm::dvec2 mpp = cube_pixel_from_face(CubeFace(f), w, {x, y});
          ASSERT_NEAR(mpp.x, pp.x, 1e-9);
          ASSERT_NEAR(mpp.y, pp.y, 1e-9);
          const Imath::V3f dir = Imf::CubeMap::direction(face, b, pif);
          const glm::dvec3 md = cube_direction_from_face(CubeFace(f), w, {x, y});
          ASSERT_NEAR(md.x, dir.x, 1e-9);
          ASSERT_NEAR(md.y, dir.y, 1e-9);
          ASSERT_NEAR(md.z, dir.z, 1e-9);
          // direction -> face and position back (OpenEXR's own inverse).
          Imf::CubeMapFace of;
          Imath::V2f opif;
          Imf::CubeMap::faceAndPixelPosition(dir, b, of, opif);
          const CubeFacePosition mf = cube_face_from_direction(md, w);
          ASSERT_EQ(int(mf.face), int(of)) << f << " " << x << " " << y;
          ASSERT_NEAR(mf.pif.x, opif.x, 1e-9);
          ASSERT_NEAR(mf.pif.y, opif.y, 1e-9);
        }
    }
  }
}

TEST(EnvmapDirs, CubeMatchesOpenExrOnRandomDirections) {
  std::mt19937 rng(2);
  std::normal_distribution<float> n(0, 1);
  const PixelWindow w{{0, 0}, {255, 6 * 256 - 1}};
  const Imath::Box2i b = box(w);
  for (int i = 0; i < 5000; ++i) {
    const Imath::V3f dir(n(rng), n(rng), n(rng));
    Imf::CubeMapFace of;
    Imath::V2f opif;
    Imf::CubeMap::faceAndPixelPosition(dir, b, of, opif);
    const CubeFacePosition mf = cube_face_from_direction(d3(dir), w);
    ASSERT_EQ(int(mf.face), int(of));
    ASSERT_NEAR(mf.pif.x, opif.x, 255 * 4e-7); // float division rounding only
    ASSERT_NEAR(mf.pif.y, opif.y, 255 * 4e-7);
    const Imath::V2f pp = Imf::CubeMap::pixelPosition(of, b, opif);
    const glm::dvec2 mpp = cube_pixel_from_direction(w, d3(dir));
    ASSERT_NEAR(mpp.x, pp.x, 1e-3);
    ASSERT_NEAR(mpp.y, pp.y, 2e-3);
  }
}

TEST(EnvmapDirs, RoundTripsInDouble) {
  const PixelWindow ll{{0, 0}, {1023, 511}}, cube{{0, 0}, {255, 1535}};
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  for (int i = 0; i < 1000; ++i) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
    const glm::dvec3 back = latlong_direction_from_pixel(ll, latlong_pixel_from_direction(ll, d));
    EXPECT_NEAR(glm::length(back - d), 0.0, 1e-12);
    const CubeFacePosition f = cube_face_from_direction(d, cube);
    const glm::dvec3 cd = glm::normalize(cube_direction_from_face(f.face, cube, f.pif));
    EXPECT_NEAR(glm::length(cd - d), 0.0, 1e-12);
  }
  // Convention spot checks, from the OpenEXR formulas on paper:
  // +Z is the centre of a lat-long map, +X a quarter from the left, +Y the top row.
  EXPECT_NEAR(latlong_pixel_from_direction(ll, {0, 0, 1}).x, 511.5, 1e-9);
  EXPECT_NEAR(latlong_pixel_from_direction(ll, {1, 0, 0}).x, 1023 * 0.25, 1e-9);
  EXPECT_NEAR(latlong_pixel_from_direction(ll, {0, 1, 0}).y, 0.0, 1e-9);
  EXPECT_EQ(cube_face_from_direction({0, 0, -2}, cube).face, CubeFace::NegZ);
}
