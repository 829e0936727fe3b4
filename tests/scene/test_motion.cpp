// objects.N.motion (engine/scene/motion.hpp): where a moving object is at a
// time, against positions worked out by hand, and the fields' bad input.
#include "engine/core/error.hpp"
#include "engine/scene/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace snell::scene::motion_test {
using json = nlohmann::json;

namespace {
void expect_near(glm::dvec3 a, glm::dvec3 b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}
std::string error_of(const json& doc) {
  try {
    load_scene_json(doc, "motion.json");
  } catch (const snell::Error& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST(SceneMotion, PathIsWalkedByArcLengthAndLoops) {
  Motion m;
  m.path = {{0, 0, 0}, {3, 0, 0}, {3, 0, 4}};  // sides 3, 4, and 5 back: perimeter 12
  m.speed_mps = 2;
  EXPECT_DOUBLE_EQ(motion_path_length(m), 12.0);
  expect_near(motion_offset(m, 0), {0, 0, 0}, 1e-12);
  expect_near(motion_offset(m, 0.75), {1.5, 0, 0}, 1e-12);     // 1.5 m along the first side
  expect_near(motion_offset(m, 2.5), {3, 0, 2}, 1e-12);        // 5 m: 2 m up the second
  expect_near(motion_offset(m, 4.75), {1.5, 0, 2}, 1e-12);     // 9.5 m: 2.5 m back along the hypotenuse
  expect_near(motion_offset(m, 6.0), {0, 0, 0}, 1e-12);        // one lap
  expect_near(motion_offset(m, -0.75), {0.9, 0, 1.2}, 1e-12);   // 1.5 m before the start: 3.5 m down the hypotenuse
  // At a billion seconds the lap is reduced in double first: 2e9 m = 166666666 laps + 8 m.
  expect_near(motion_offset(m, 1e9), motion_offset(m, 4.0), 1e-6);
  EXPECT_EQ(motion_y_range(m), std::make_pair(0.0, 0.0));
}

TEST(SceneMotion, VelocityAddsAndSceneAtMovesOnlyMovingObjects) {
  Scene s;
  s.objects.resize(2);
  s.objects[0].position = {1, 0.5, 2};
  s.objects[0].motion.velocity = {2, 0, -1};
  s.objects[1].position = {-4, 0, 0};
  const Scene later = scene_at(s, 3.0);
  expect_near(later.objects[0].position, {7, 0.5, -1}, 1e-12);
  expect_near(later.objects[1].position, {-4, 0, 0}, 0);
  EXPECT_FALSE(later.objects[0].motion.moves());
  Motion up;
  up.velocity = {0, 0.1, 0};
  EXPECT_TRUE(std::isinf(motion_y_range(up).second));
}

TEST(SceneMotion, BadMotionNamesTheField) {
  const json ball = {{"shape", "sphere"}};
  auto with = [&](const json& motion) {
    json o = ball;
    o["motion"] = motion;
    return json{{"objects", json::array({o})}};
  };
  EXPECT_NE(error_of(with({{"path", json::array({json::array({1, 2, 3})})}})).find("objects.0.motion.path"),
            std::string::npos);
  EXPECT_NE(error_of(with({{"path", json::array({json::array({1, 2})})}})).find("[x, y, z]"), std::string::npos);
  EXPECT_NE(error_of(with({{"path", json::array({json::array({1, 2, 3}), json::array({1, 2, 3})})}}))
                .find("all the same"),
            std::string::npos);
  EXPECT_NE(error_of(with({{"speed_mps", 0}})).find("objects.0.motion.speed_mps"), std::string::npos);
  EXPECT_NE(error_of(with({{"velocity", json::array({1, 0})}})).find("objects.0.motion.velocity"), std::string::npos);
  EXPECT_NE(error_of(with({{"spin", 1}})).find("unknown field"), std::string::npos);
  json mirror = {{"objects", json::array({{{"shape", "plane"},
                                           {"material", {{"type", "mirror"}, {"roughness", 0}}},
                                           {"motion", {{"velocity", json::array({1, 0, 0})}}}}})}};
  EXPECT_NE(error_of(mirror).find("cannot move"), std::string::npos) << error_of(mirror);
  EXPECT_EQ(error_of(with({{"velocity", json::array({1, 0, 0})}})), "");
}

} // namespace snell::scene::motion_test
