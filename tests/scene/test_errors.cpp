// Unknown keys, --set forms (bare words, JSON values, wave indices) and their errors.
#include "engine/scene/scene.hpp"
#include "tests/scene/scene_test_util.hpp"

namespace snell::scene {
namespace {
using json = nlohmann::json;
using test::error_of;
using test::expect_contains;

Scene from(const char* text, const std::vector<std::string>& set = {}) {
  return load_scene_json(json::parse(text), "scenes/x.json", set);
}

TEST(SceneUnknown, KeyInFileNamesPathAndSuggests) {
  std::string m = error_of([] { from(R"({"camera": {"fovy": 30}})"); });
  expect_contains(m, {"scenes/x.json", "unknown field 'camera.fovy'", "did you mean 'camera.fov_y_deg'"});
  m = error_of([] { from(R"({"water": {"wind_sped": 3}})"); });
  expect_contains(m, {"'water.wind_sped'", "did you mean 'water.wind_speed'"});
  m = error_of([] { from(R"({"camra": {}})"); });
  expect_contains(m, {"unknown field 'camra'", "did you mean 'camera'"});
  m = error_of([] { from(R"({"render": {"zzzzzzzz": 1}})"); });
  expect_contains(m, {"unknown field 'render.zzzzzzzz'"});
  EXPECT_EQ(m.find("did you mean"), std::string::npos) << m;
}

TEST(SceneUnknown, KeyInsideWaveEntry) {
  std::string m = error_of([] {
    from(R"({"water": {"waves": [{"amplitude_m": 1}, {"amplitud": 0.2, "wavelength_m": 3}]}})");
  });
  expect_contains(m, {"scenes/x.json", "unknown field 'water.waves.1.amplitud'",
                      "did you mean 'water.waves.1.amplitude_m'"});
  m = error_of([] { from(R"({"water": {"waves": [5]}})"); });
  expect_contains(m, {"water.waves.0", "object"});
}

TEST(SceneUnknown, SectionOfWrongType) {
  std::string m = error_of([] { from(R"({"camera": 5})"); });
  expect_contains(m, {"scenes/x.json", "camera", "object"});
  m = error_of([] { load_scene_json(json::array(), "scenes/x.json"); });
  expect_contains(m, {"scenes/x.json", "object"});
}

TEST(SceneUnknown, KeyInSet) {
  std::string m = error_of([] { from("{}", {"camera.fovy=30"}); });
  expect_contains(m, {"scenes/x.json", "--set 'camera.fovy=30'", "camera.fovy", "camera.fov_y_deg"});
  m = error_of([] { from("{}", {"water.waves.0.amp=1"}); });
  expect_contains(m, {"--set 'water.waves.0.amp=1'", "water.waves.0.amp", "amplitude_m"});
  m = error_of([] { from("{}", {"camera=5"}); });
  expect_contains(m, {"--set 'camera=5'", "section"});
  m = error_of([] { from("{}", {"camera.fov_y_deg"}); });
  expect_contains(m, {"--set 'camera.fov_y_deg'", "key.path=value"});
  m = error_of([] { from("{}", {"=3"}); });
  expect_contains(m, {"--set '=3'"});
  m = error_of([] { from("{}", {"water.waves.x.amplitude_m=1"}); });
  expect_contains(m, {"water.waves.x.amplitude_m"});
}

TEST(SceneSet, BareWordsAndJsonValues) {
  Scene s = from("{}", {"water.model=fft", "water.spectrum=pierson-moskowitz",
                        "water.spreading=donelan-banner", "name=my scene"});
  EXPECT_EQ(s.water.model, Water::Model::Fft);
  EXPECT_EQ(s.water.spectrum, Water::Spectrum::PiersonMoskowitz);
  EXPECT_EQ(s.water.spreading, Water::Spreading::DonelanBanner);
  EXPECT_EQ(s.name, "my scene");
  s = from("{}", {"water.model=\"gerstner\"", "camera.position=[0,2,-5]", "water.enabled=false",
                  "render.exposure=0.5", "water.seed=4000000000"});
  EXPECT_EQ(s.water.model, Water::Model::Gerstner);
  EXPECT_EQ(s.camera.position, glm::dvec3(0, 2, -5));
  EXPECT_FALSE(s.water.enabled);
  EXPECT_DOUBLE_EQ(s.render.exposure, 0.5);
  EXPECT_EQ(s.water.seed, 4000000000u);
  // A bare word where a number is wanted is a type error naming the word.
  std::string m = error_of([] { from("{}", {"camera.fov_y_deg=wide"}); });
  expect_contains(m, {"--set 'camera.fov_y_deg=wide'", "camera.fov_y_deg", "\"wide\""});
  m = error_of([] { from("{}", {"water.enabled=yes"}); });
  expect_contains(m, {"water.enabled", "\"yes\""});
}

TEST(SceneSet, OverridesApplyInOrderOverTheFile) {
  Scene s = from(R"({"camera": {"fov_y_deg": 30}})", {"camera.fov_y_deg=40", "camera.fov_y_deg=50"});
  EXPECT_DOUBLE_EQ(s.camera.fov_y_deg, 50);
  // Overrides apply before validation: a bad file value may be fixed by --set.
  s = from(R"({"camera": {"fov_y_deg": 500}})", {"camera.fov_y_deg=45"});
  EXPECT_DOUBLE_EQ(s.camera.fov_y_deg, 45);
  std::string m = error_of([] { from(R"({"camera": {"fov_y_deg": 500}})"); });
  expect_contains(m, {"scenes/x.json", "camera.fov_y_deg", "500"});
}

TEST(SceneSet, WaveIndexPaths) {
  // No waves in the file: index paths edit the default set.
  const std::vector<Wave> defaults = default_waves();
  Scene s = from("{}", {"water.waves.0.amplitude_m=0.3"});
  ASSERT_EQ(s.water.waves.size(), defaults.size());
  EXPECT_DOUBLE_EQ(s.water.waves[0].amplitude_m, 0.3);
  EXPECT_DOUBLE_EQ(s.water.waves[0].wavelength_m, defaults[0].wavelength_m);
  EXPECT_DOUBLE_EQ(s.water.waves[1].amplitude_m, defaults[1].amplitude_m);

  const char* two = R"({"water": {"waves": [{"amplitude_m": 1, "wavelength_m": 20},
                                            {"amplitude_m": 0.5, "wavelength_m": 9}]}})";
  s = from(two, {"water.waves.1.direction_deg=45", "water.waves.2.wavelength_m=4"});
  ASSERT_EQ(s.water.waves.size(), 3u);  // index == size appends an entry
  EXPECT_DOUBLE_EQ(s.water.waves[1].direction_deg, 45);
  EXPECT_DOUBLE_EQ(s.water.waves[1].wavelength_m, 9);
  EXPECT_DOUBLE_EQ(s.water.waves[2].wavelength_m, 4);
  EXPECT_DOUBLE_EQ(s.water.waves[2].amplitude_m, Wave{}.amplitude_m);

  std::string m = error_of([&] { from(two, {"water.waves.5.amplitude_m=1"}); });
  expect_contains(m, {"--set 'water.waves.5.amplitude_m=1'", "index 5", "2 entries"});
  m = error_of([&] { from(two, {"water.waves.0.steepness=2"}); });
  expect_contains(m, {"water.waves.0.steepness", "2", "[0, 1]"});

  s = from(two, {R"(water.waves=[{"amplitude_m": 0.1, "wavelength_m": 2}])"});
  ASSERT_EQ(s.water.waves.size(), 1u);
  EXPECT_DOUBLE_EQ(s.water.waves[0].wavelength_m, 2);
  s = from(two, {"water.waves=[]"});
  EXPECT_TRUE(s.water.waves.empty());
}

} // namespace
} // namespace snell::scene
