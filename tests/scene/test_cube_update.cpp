// objects.N.cube_map.update: the policy's text and which faces each frame renders.
#include "engine/scene/cube_update.hpp"

#include <gtest/gtest.h>

namespace snell::scene {
namespace {

using Faces = std::vector<uint32_t>;
const Faces kAll{0, 1, 2, 3, 4, 5};

TEST(CubeUpdate, ParsesTheThreeForms) {
  EXPECT_EQ(parse_cube_update("none")->kind, CubeUpdate::Kind::None);
  EXPECT_EQ(parse_cube_update("every-frame")->kind, CubeUpdate::Kind::EveryFrame);
  EXPECT_EQ(parse_cube_update("once")->kind, CubeUpdate::Kind::Once);
  for (int k = 1; k <= 6; ++k) {
    const auto u = parse_cube_update("faces-per-frame:" + std::to_string(k));
    ASSERT_TRUE(u) << k;
    EXPECT_EQ(u->kind, CubeUpdate::Kind::FacesPerFrame);
    EXPECT_EQ(u->faces, k);
  }
  for (const char* bad : {"", "every_frame", "ONCE", "faces-per-frame", "faces-per-frame:", "faces-per-frame:0",
                          "faces-per-frame:7", "faces-per-frame:1.5", "faces-per-frame: 2", "faces-per-frame:+2"})
    EXPECT_FALSE(parse_cube_update(bad)) << bad;
}

TEST(CubeUpdate, EveryFrameRendersAllSixEachFrame) {
  for (uint64_t f : {0ull, 1ull, 2ull, 1000000ull}) EXPECT_EQ(cube_faces_for_frame({CubeUpdate::Kind::EveryFrame, 6}, f), kAll);
}

TEST(CubeUpdate, NoneRendersNothing) {
  for (uint64_t f : {0ull, 1ull, 5ull}) EXPECT_TRUE(cube_faces_for_frame({CubeUpdate::Kind::None, 0}, f).empty());
}

TEST(CubeUpdate, OnceRendersTheFirstFrameOnly) {
  const CubeUpdate once{CubeUpdate::Kind::Once, 6};
  EXPECT_EQ(cube_faces_for_frame(once, 0), kAll);
  for (uint64_t f : {1ull, 2ull, 7ull}) EXPECT_TRUE(cube_faces_for_frame(once, f).empty()) << f;
}

TEST(CubeUpdate, FacesPerFrameIsARoundRobinAfterAFullFirstFrame) {
  // Two a frame: +X -X, +Y -Y, +Z -Z, then again.
  const CubeUpdate two{CubeUpdate::Kind::FacesPerFrame, 2};
  EXPECT_EQ(cube_faces_for_frame(two, 0), kAll);
  EXPECT_EQ(cube_faces_for_frame(two, 1), (Faces{0, 1}));
  EXPECT_EQ(cube_faces_for_frame(two, 2), (Faces{2, 3}));
  EXPECT_EQ(cube_faces_for_frame(two, 3), (Faces{4, 5}));
  EXPECT_EQ(cube_faces_for_frame(two, 4), (Faces{0, 1}));
  // Four a frame wraps around the six: every face is renewed within two frames, none twice in one.
  const CubeUpdate four{CubeUpdate::Kind::FacesPerFrame, 4};
  EXPECT_EQ(cube_faces_for_frame(four, 1), (Faces{0, 1, 2, 3}));
  EXPECT_EQ(cube_faces_for_frame(four, 2), (Faces{0, 1, 4, 5}));
  EXPECT_EQ(cube_faces_for_frame(four, 3), (Faces{2, 3, 4, 5}));
  // Over any six consecutive frames after the first, each face is rendered K times.
  for (int k = 1; k <= 6; ++k) {
    int count[6] = {};
    for (uint64_t f = 5; f < 11; ++f)
      for (uint32_t face : cube_faces_for_frame({CubeUpdate::Kind::FacesPerFrame, k}, f)) ++count[face];
    for (int face = 0; face < 6; ++face) EXPECT_EQ(count[face], k) << "K " << k << " face " << face;
  }
}

} // namespace
} // namespace snell::scene
