// Defaults, round trips and the generated field tables.
#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>

#include "engine/scene/scene.hpp"
#include "engine/scene/scene_schema.hpp"
#include "tests/scene/scene_test_util.hpp"

namespace snell::scene {
namespace {
using json = nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

TEST(SceneDefaults, EmptyDocumentGivesDocumentedDefaults) {
  Scene s = load_scene_json(json::object(), "<empty>");
  EXPECT_EQ(s.camera.position, glm::dvec3(0, 3, -10));
  EXPECT_EQ(s.camera.target, glm::dvec3(0, 0, 0));
  EXPECT_EQ(s.camera.up, glm::dvec3(0, 1, 0));
  EXPECT_DOUBLE_EQ(s.camera.fov_y_deg, 60);
  EXPECT_DOUBLE_EQ(s.camera.near, 0.1);
  EXPECT_DOUBLE_EQ(s.camera.far, 5000);

  EXPECT_EQ(s.environment.type, Environment::Type::Sky);
  EXPECT_TRUE(s.environment.path.empty());
  EXPECT_DOUBLE_EQ(s.environment.intensity, 1.0);
  EXPECT_DOUBLE_EQ(s.environment.turbidity, 3);
  const glm::dvec3 sun = s.environment.sun_direction;
  EXPECT_NEAR(glm::length(sun), 1.0, 1e-12);
  EXPECT_NEAR(std::asin(sun.y) * 180 / kPi, 20.0, 1e-9);  // elevation ~20 deg
  EXPECT_GT(sun.z, 0.5);  // in front of the default camera (looking along +Z)

  EXPECT_EQ(s.water.model, Water::Model::Sines);
  EXPECT_GE(s.water.waves.size(), 4u);
  EXPECT_LE(s.water.waves.size(), 6u);
  for (const Wave& w : s.water.waves) {
    EXPECT_GT(w.amplitude_m, 0);
    // Wave height H = 2A must stay below the Stokes breaking limit H/L ~ 0.142.
    EXPECT_LT(2 * w.amplitude_m / w.wavelength_m, 0.142);
    EXPECT_GE(w.steepness, 0);
    EXPECT_LE(w.steepness, 1);
  }
  EXPECT_DOUBLE_EQ(s.water.height_m, 0);
  EXPECT_EQ(s.water.spectrum, Water::Spectrum::Jonswap);
  EXPECT_DOUBLE_EQ(s.water.wind_speed, 10);
  EXPECT_DOUBLE_EQ(s.water.wind_direction_deg, 0);
  EXPECT_DOUBLE_EQ(s.water.fetch_km, 100);
  EXPECT_DOUBLE_EQ(s.water.depth_m, 1000);
  EXPECT_EQ(s.water.spreading, Water::Spreading::Hasselmann);
  EXPECT_DOUBLE_EQ(s.water.swell, 0);
  EXPECT_DOUBLE_EQ(s.water.gamma, 3.3);
  EXPECT_DOUBLE_EQ(s.water.patch_m, 256);
  EXPECT_EQ(s.water.resolution, 256);
  EXPECT_DOUBLE_EQ(s.water.choppiness, 1.0);
  EXPECT_EQ(s.water.seed, 1u);
  EXPECT_EQ(s.water.cascades, 1);
  EXPECT_TRUE(s.water.enabled);

  EXPECT_EQ(s.render.width, 1280);
  EXPECT_EQ(s.render.height, 720);
  EXPECT_DOUBLE_EQ(s.render.exposure, 1.0);
  EXPECT_TRUE(s.name.empty());
}

TEST(SceneDefaults, EnumNames) {
  EXPECT_EQ(to_string(Environment::Type::Exr), "exr");
  EXPECT_EQ(to_string(Water::Model::Fft), "fft");
  EXPECT_EQ(to_string(Water::Spectrum::PiersonMoskowitz), "pierson-moskowitz");
  EXPECT_EQ(to_string(Water::Spreading::DonelanBanner), "donelan-banner");
}

TEST(SceneJson, IsCompleteAndRoundTrips) {
  Scene s = load_scene_json(json::object(), "<empty>",
                            {"water.model=fft", "camera.fov_y_deg=35.5", "water.waves.1.steepness=0.9",
                             "environment.path=/abs/sky.exr", "environment.type=exr", "name=rt"});
  json j = scene_to_json(s);
  for (auto& f : scene_fields()) {
    const json* cur = &j;
    std::stringstream parts(f.path);
    for (std::string part; std::getline(parts, part, '.');) {
      ASSERT_TRUE(cur->is_object() && cur->contains(part)) << f.path;
      cur = &(*cur)[part];
    }
  }
  EXPECT_EQ(j["water"]["model"], "fft");
  EXPECT_EQ(j["camera"]["fov_y_deg"], 35.5);
  EXPECT_EQ(j["water"]["waves"][1]["steepness"], 0.9);
  Scene back = load_scene_json(j, "<roundtrip>");
  EXPECT_EQ(scene_to_json(back), j);
}

TEST(SceneHelp, ListsEveryFieldWithRangeAndDoc) {
  std::string help = scene_fields_help();
  for (auto& f : scene_fields()) {
    EXPECT_NE(help.find(f.path), std::string::npos) << f.path;
    EXPECT_NE(help.find(f.doc), std::string::npos) << f.path;
  }
  for (auto& f : wave_fields()) EXPECT_NE(help.find("water.waves.N." + f.path), std::string::npos);
  EXPECT_NE(help.find("(0, 180)"), std::string::npos);  // fov range
  EXPECT_NE(help.find("power of two in [16, 4096]"), std::string::npos);
  EXPECT_NE(help.find("phillips | pierson-moskowitz | jonswap | tma"), std::string::npos);
}

TEST(SceneHelp, ReadmeFieldTableIsUpToDate) {
  std::ifstream in(std::string(SNELL_REPO_DIR) + "/scenes/README.md");
  ASSERT_TRUE(in) << "scenes/README.md missing";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find(scene_fields_markdown()), std::string::npos)
      << "regenerate the table with: snell_scene_fields --markdown";
}

} // namespace
} // namespace snell::scene
