// Scene files: parse errors, missing files, path resolution, and the shipped scenes.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "engine/scene/scene.hpp"
#include "tests/scene/scene_test_util.hpp"

namespace snell::scene::files_test {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;
using test::error_of;
using test::expect_contains;
constexpr double kPi = 3.14159265358979323846;

const fs::path kScenes = fs::path(SNELL_REPO_DIR) / "scenes";

TEST(SceneFile, ParseErrorGivesLineAndColumn) {
  test::TempDir dir;
  // Line 3: 4 spaces + "fov_y_deg" (11) + ": " (2) = 17 chars, '6' is column 18, 'x' column 19.
  auto p = dir.write("bad.json", "{\n  \"camera\": {\n    \"fov_y_deg\": 6x0\n  }\n}\n");
  std::string m = error_of([&] { load_scene(p); });
  expect_contains(m, {p.string() + ":3:19:", "invalid JSON"});

  // Unterminated: the error is at end of input, line 3 column 1.
  p = dir.write("eof.json", "{\n  \"name\": \"a\"\n");
  m = error_of([&] { load_scene(p); });
  expect_contains(m, {p.string() + ":3:1:"});

  // Error on the first line: a trailing comma before '}' at column 14.
  p = dir.write("comma.json", "{\"name\": \"a\",}");
  m = error_of([&] { load_scene(p); });
  expect_contains(m, {p.string() + ":1:14:"});
}

TEST(SceneFile, DuplicateKeysAreErrors) {
  test::TempDir dir;
  auto p = dir.write("d.json", R"({"camera": {"fov_y_deg": 40, "near": 1, "fov_y_deg": 50}})");
  std::string m = error_of([&] { load_scene(p); });
  expect_contains(m, {p.string(), "duplicate key 'camera.fov_y_deg'"});
  p = dir.write("w.json", R"({"water": {"waves": [{"amplitude_m": 1}, [], {"steepness": 0.1, "steepness": 0.2}]}})");
  m = error_of([&] { load_scene(p); });
  expect_contains(m, {"duplicate key 'water.waves.2.steepness'"});
  // The same key in different objects is fine.
  p = dir.write("ok.json", R"({"water": {"waves": [{"amplitude_m": 1}, {"amplitude_m": 2}]}})");
  EXPECT_EQ(load_scene(p).water.waves.size(), 2u);
}

TEST(SceneFile, CommentsAreAllowed) {
  test::TempDir dir;
  auto p = dir.write("c.json", "// a scene\n{ /* fov */ \"camera\": {\"fov_y_deg\": 45} }\n");
  EXPECT_DOUBLE_EQ(load_scene(p).camera.fov_y_deg, 45);
}

TEST(SceneFile, MissingFileIsNamed) {
  test::TempDir dir;
  fs::path p = dir.path() / "nope.json";
  std::string m = error_of([&] { load_scene(p); });
  expect_contains(m, {p.string(), "not found"});
  m = error_of([&] { load_scene(dir.path()); });
  expect_contains(m, {dir.path().string()});
}

TEST(SceneFile, ErrorsNameTheFile) {
  test::TempDir dir;
  auto p = dir.write("u.json", R"({"render": {"widht": 5}})");
  std::string m = error_of([&] { load_scene(p); });
  expect_contains(m, {p.string(), "render.widht", "render.width"});
  m = error_of([&] { load_scene(dir.write("ok.json", "{}"), {"render.width=0"}); });
  expect_contains(m, {"ok.json", "--set 'render.width=0'", "render.width"});
}

TEST(SceneFile, EnvironmentPathResolution) {
  test::TempDir dir;
  test::EnvVar env("SNELL_ASSETS_DIR", (dir.path() / "assets").string());
  EXPECT_EQ(assets_dir(), (dir.path() / "assets").lexically_normal());

  auto p = dir.write("sub/a.json", R"({"environment": {"type": "exr", "path": "$assets/env/k.exr"}})");
  EXPECT_EQ(fs::path(load_scene(p).environment.path), dir.path() / "assets" / "env" / "k.exr");

  p = dir.write("sub/b.json", R"({"environment": {"type": "exr", "path": "img/../hdr/b.exr"}})");
  Scene s = load_scene(p);
  EXPECT_EQ(fs::path(s.environment.path), dir.path() / "sub" / "hdr" / "b.exr");
  EXPECT_EQ(s.source, p);

  p = dir.write("sub/c.json", R"({"environment": {"type": "exr", "path": "/abs/dir/c.exr"}})");
  EXPECT_EQ(load_scene(p).environment.path, "/abs/dir/c.exr");

  // --set paths resolve the same way, relative to the scene file.
  s = load_scene(dir.write("sub/d.json", "{}"), {"environment.type=exr", "environment.path=x.exr"});
  EXPECT_EQ(fs::path(s.environment.path), dir.path() / "sub" / "x.exr");

  std::string m = error_of([&] { load_scene(p, {"environment.path=$home/x.exr"}); });
  expect_contains(m, {"environment.path", "$home/x.exr", "$assets"});
}

TEST(SceneFile, AssetsDirFallsBackToCompiledDefault) {
  test::EnvVar env("SNELL_ASSETS_DIR", "");
  EXPECT_FALSE(assets_dir().empty());
  EXPECT_EQ(assets_dir().filename(), "assets");
}

TEST(SceneFile, DefaultSceneIsSelfContainedAndSeesTheGlitter) {
  Scene s = load_scene(kScenes / "default.json");
  EXPECT_EQ(s.environment.type, Environment::Type::Sky);
  EXPECT_TRUE(s.environment.path.empty());
  EXPECT_EQ(s.water.model, Water::Model::Sines);
  EXPECT_GE(s.water.waves.size(), 4u);
  EXPECT_LE(s.water.waves.size(), 6u);
  EXPECT_EQ(s.render.width, 1280);
  EXPECT_EQ(s.render.height, 720);
  // Camera slightly above the water, looking toward the horizon.
  double h = s.camera.position.y - s.water.height_m;
  EXPECT_GT(h, 0.5);
  EXPECT_LT(h, 20);
  glm::dvec3 view = glm::normalize(s.camera.target - s.camera.position);
  double pitch = std::asin(view.y) * 180 / kPi;
  EXPECT_LT(std::abs(pitch), 10);
  // Sun in front: horizontally within ~45 deg of the view, and its mirror image
  // (elevation -e below the horizon) inside the vertical field of view.
  glm::dvec3 sun = s.environment.sun_direction;
  double elev = std::asin(sun.y) * 180 / kPi;
  EXPECT_GT(elev, 3);
  double cos_az = glm::dot(glm::normalize(glm::dvec2(view.x, view.z)), glm::normalize(glm::dvec2(sun.x, sun.z)));
  EXPECT_GT(cos_az, std::cos(45 * kPi / 180));
  EXPECT_LT(elev - pitch, s.camera.fov_y_deg / 2);   // sun in frame
  EXPECT_LT(elev + pitch, s.camera.fov_y_deg / 2);   // glitter (at -elev) in frame
}

TEST(SceneFile, AllShippedScenesLoad) {
  int n = 0;
  for (auto& e : fs::directory_iterator(kScenes)) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(load_scene(e.path()));
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(SceneFile, ShippedExrScenesPointIntoAssets) {
  Scene k = load_scene(kScenes / "kerner-latlong.json");
  EXPECT_EQ(k.environment.type, Environment::Type::Exr);
  EXPECT_EQ(fs::path(k.environment.path), assets_dir() / "openexr-images/env/KernerEnvLatLong.exr");
  Scene c = load_scene(kScenes / "stage-cube.json");
  EXPECT_EQ(fs::path(c.environment.path), assets_dir() / "openexr-images/env/KernerEnvCube.exr");
  Scene f = load_scene(kScenes / "fft-ocean.json");
  EXPECT_EQ(f.water.model, Water::Model::Fft);
  EXPECT_EQ(f.water.spectrum, Water::Spectrum::Jonswap);
  EXPECT_DOUBLE_EQ(f.water.wind_speed, 10);
}

} // namespace
} // namespace snell::scene::files_test
