// Table-driven: every schema field can be set (by --set and in the file), rejects
// a wrong type, and each documented range boundary holds.
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/scene/scene.hpp"
#include "engine/scene/scene_schema.hpp"
#include "tests/scene/scene_test_util.hpp"

namespace snell::scene {
namespace {
using json = nlohmann::json;
using test::error_of;
using test::expect_contains;
using test::nest;

// Candidate non-default values for a field; the first one the loader accepts is used.
std::vector<json> candidates(const Field<Scene>& f, const json& def) {
  switch (f.rule.type) {
  case FieldType::Number: {
    double d = def.get<double>();
    return {d + 0.5, d - 0.5, d * 0.5};
  }
  case FieldType::Integer: {
    int64_t d = def.get<int64_t>();
    return {d * 2, d + 1, d - 1};
  }
  case FieldType::Bool: return {!def.get<bool>()};
  case FieldType::String: return {"custom_value"};
  case FieldType::Enum: {
    std::vector<json> out;
    for (auto& c : f.rule.choices)
      if (c != def.get<std::string>()) out.push_back(c);
    return out;
  }
  case FieldType::Vec3:
    return {json::array({def[0].get<double>() + 0.5, def[1].get<double>() + 0.25,
                         def[2].get<double>() + 0.125})};
  case FieldType::List:
    if (f.path == "objects") {  // every entry field given (the getter reports them all)
      json e = json::object();
      for (const EntryField& ef : f.rule.entries->fields) e.merge_patch(nest(ef.path, ef.def));
      e.merge_patch(json::parse(R"({"name": "b", "shape": "box", "size": [1, 2, 3], "position": [0, 1, 0],
                                    "material": {"type": "metal", "metal": "copper", "roughness": 0.2}})"));
      return {json::array({e})};
    }
    return {json::parse(R"([{"amplitude_m": 0.7, "wavelength_m": 7.5, "direction_deg": 45,
                              "speed_mps": 3, "steepness": 0.25}])")};
  case FieldType::Numbers:
  case FieldType::ComplexIor:
  case FieldType::Points: return {};  // entry fields only (tests/scene/test_objects.cpp)
  }
  return {};
}

// What the getter should report after setting v.
json expected_after(const Field<Scene>& f, const json& v, const std::filesystem::path& base) {
  if (f.rule.normalize) {
    glm::dvec3 n = glm::normalize(glm::dvec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>()));
    return json::array({n.x, n.y, n.z});
  }
  if (f.path == "environment.path") return (base / v.get<std::string>()).lexically_normal().string();
  return v;
}

void expect_json_near(const json& got, const json& want, const std::string& what) {
  if (want.is_number()) {
    ASSERT_TRUE(got.is_number()) << what << ": " << got;
    EXPECT_NEAR(got.get<double>(), want.get<double>(), 1e-12) << what;
  } else if (want.is_array() || want.is_object()) {
    ASSERT_EQ(got.size(), want.size()) << what << ": " << got << " vs " << want;
    for (auto it = want.begin(); it != want.end(); ++it) {
      if (want.is_array()) expect_json_near(got[it - want.begin()], *it, what);
      else expect_json_near(got.at(it.key()), *it, what + "." + it.key());
    }
  } else {
    EXPECT_EQ(got, want) << what;
  }
}

// Fields whose non-default value needs another field (cross-field rules).
std::vector<std::string> prerequisites(const std::string& path) {
  if (path == "environment.type") return {"environment.path=x.exr"};  // exr needs a path
  return {};
}

TEST(SceneFields, EveryFieldIsSettableBySetAndByFile) {
  const Scene defaults;
  const std::filesystem::path base = "/scene/dir";
  for (const Field<Scene>& f : scene_fields()) {
    SCOPED_TRACE(f.path);
    // Needs an object list to name (tests/scene/test_objects.cpp: CameraFromAGltfObject).
    if (f.path == "camera.gltf_object") continue;
    const json def = f.get(defaults);
    bool done = false;
    for (const json& v : candidates(f, def)) {
      if (expected_after(f, v, base) == def) continue;
      std::vector<std::string> pre = prerequisites(f.path);
      json pre_doc = json::object();
      for (auto& o : pre)  // bare-string values only
        pre_doc.merge_patch(nest(o.substr(0, o.find('=')), o.substr(o.find('=') + 1)));
      auto with = [&](std::vector<std::string> extra) {
        extra.insert(extra.begin(), pre.begin(), pre.end());
        return extra;
      };
      Scene s;
      try {
        s = load_scene_json(json::object(), "<set>", with({f.path + "=" + v.dump()}), base);
      } catch (const Error&) {
        continue;  // e.g. out of range for this candidate; try the next
      }
      json want = expected_after(f, v, base);
      expect_json_near(f.get(s), want, f.path);
      // For waves, the omitted fields of an entry take Wave{} defaults: all given here.
      json doc = pre_doc;
      doc.merge_patch(nest(f.path, v));
      Scene from_file = load_scene_json(doc, "<file>", {}, base);
      expect_json_near(f.get(from_file), want, f.path + " (file)");
      // Bare-word form for strings and enums.
      if (v.is_string()) {
        Scene bare = load_scene_json(json::object(), "<bare>", with({f.path + "=" + v.get<std::string>()}), base);
        expect_json_near(f.get(bare), want, f.path + " (bare)");
      }
      done = true;
      break;
    }
    EXPECT_TRUE(done) << "no candidate value was accepted for " << f.path;
  }
}

TEST(SceneFields, EveryFieldRejectsWrongType) {
  for (const Field<Scene>& f : scene_fields()) {
    SCOPED_TRACE(f.path);
    json wrong = f.rule.type == FieldType::String ? json(5) : json("oops");
    std::string set = f.path + "=" + wrong.dump();
    std::string m = error_of([&] { load_scene_json(json::object(), "t.json", {set}); });
    expect_contains(m, {"t.json", "--set '" + set + "'", f.path, wrong.dump()});
    m = error_of([&] { load_scene_json(nest(f.path, wrong), "t.json"); });
    expect_contains(m, {"t.json", f.path, wrong.dump()});
  }
}

TEST(SceneFields, EveryFieldRejectsAnUnknownSibling) {
  for (const Field<Scene>& f : scene_fields()) {
    std::string bad = f.path + "x";
    std::string m = error_of([&] { load_scene_json(nest(bad, 1), "t.json"); });
    expect_contains(m, {"t.json", "unknown field '" + bad + "'"});
    m = error_of([&] { load_scene_json(json::object(), "t.json", {bad + "=1"}); });
    expect_contains(m, {"t.json", "--set '" + bad + "=1'", bad});
  }
}

struct Boundary {
  std::string path;
  std::vector<std::string> ok;   // values just inside the range
  std::vector<std::string> bad;  // values just outside
};

// The documented ranges, written out independently of the schema table.
const std::vector<Boundary> kBoundaries = {
    {"camera.fov_y_deg", {"0.001", "179.999"}, {"0", "180", "-5"}},
    {"camera.near", {"1e-6"}, {"0", "-1"}},
    {"camera.far", {"0.1000001", "1e9"}, {"0.1", "0.05", "0"}},  // near = 0.1
    {"environment.intensity", {"0", "50"}, {"-1e-9"}},
    {"environment.sun_intensity", {"0"}, {"-0.001"}},
    {"environment.turbidity", {"1", "10"}, {"0.999", "10.001"}},
    {"environment.sun_direction", {"[0,1e-9,0]", "[1,0,0]"}, {"[0,0,0]", "[0,1]", "[0,1,2,3]"}},
    {"camera.up", {"[1e-9,1,0]"}, {"[0,0,0]"}},
    {"water.wind_speed", {"0", "100"}, {"-0.001", "100.001"}},
    {"water.wind_direction_deg", {"-360", "360"}, {"-360.5", "360.5"}},
    {"water.fetch_km", {"1e-6", "1000000"}, {"0", "-3", "1000001"}},
    {"water.depth_m", {"1e-6"}, {"0", "-10"}},
    {"water.patch_m", {"0.001"}, {"0"}},
    {"water.resolution", {"16", "32", "1024", "4096"}, {"8", "15", "100", "8192", "256.0", "-256"}},
    {"water.cascades", {"1", "4"}, {"0", "5", "2.5"}},
    {"water.swell", {"0", "1"}, {"-0.01", "1.01"}},
    {"water.gamma", {"1", "10"}, {"0.99", "10.01"}},
    {"water.choppiness", {"0", "10"}, {"-0.1", "10.1"}},
    {"water.seed", {"0", "4294967295"}, {"-1", "4294967296"}},
    {"water.waves.0.steepness", {"0", "1"}, {"-0.01", "1.01"}},
    {"water.waves.0.amplitude_m", {"0"}, {"-0.01"}},
    {"water.waves.0.wavelength_m", {"0.001"}, {"0", "-1"}},
    {"water.waves.0.speed_mps", {"0", "2"}, {"-1"}},
    {"water.waves.0.direction_deg", {"-360", "360"}, {"361"}},
    {"render.width", {"1", "16384"}, {"0", "16385", "-1", "12.5"}},
    {"render.height", {"1", "16384"}, {"0", "16385"}},
    {"render.exposure", {"1e-9", "100"}, {"0", "-1"}},
};

TEST(SceneFields, RangeBoundaries) {
  for (const Boundary& b : kBoundaries) {
    for (const std::string& v : b.ok) {
      SCOPED_TRACE(b.path + "=" + v);
      EXPECT_NO_THROW(load_scene_json(json::object(), "t.json", {b.path + "=" + v}));
    }
    for (const std::string& v : b.bad) {
      SCOPED_TRACE(b.path + "=" + v);
      std::string m = error_of([&] { load_scene_json(json::object(), "t.json", {b.path + "=" + v}); });
      expect_contains(m, {"t.json", b.path});
    }
  }
}

TEST(SceneFields, RangeErrorsNameValueAndAllowedRange) {
  std::string m = error_of([] { load_scene_json(json::parse(R"({"camera": {"fov_y_deg": 200}})"), "r.json"); });
  expect_contains(m, {"r.json", "camera.fov_y_deg", "200", "(0, 180)"});
  m = error_of([] { load_scene_json(json::object(), "r.json", {"water.wind_speed=-3"}); });
  expect_contains(m, {"r.json", "--set 'water.wind_speed=-3'", "water.wind_speed", "-3", "[0, 100]"});
  m = error_of([] { load_scene_json(json::object(), "r.json", {"water.resolution=100"}); });
  expect_contains(m, {"water.resolution", "100", "power of two"});
  m = error_of([] { load_scene_json(json::object(), "r.json", {"water.model=foam"}); });
  expect_contains(m, {"water.model", "\"foam\"", "sines", "gerstner", "fft"});
  m = error_of([] {
    load_scene_json(json::parse(R"({"water": {"waves": [{}, {"steepness": 1.5}]}})"), "r.json");
  });
  expect_contains(m, {"r.json", "water.waves.1.steepness", "1.5", "[0, 1]"});
}

TEST(SceneFields, CameraCrossFieldRules) {
  std::string m = error_of([] { load_scene_json(json::object(), "c.json", {"camera.far=0.05"}); });
  expect_contains(m, {"c.json", "camera.far", "camera.near"});
  m = error_of([] { load_scene_json(json::object(), "c.json", {"camera.target=[0,3,-10]"}); });
  expect_contains(m, {"c.json", "camera.position", "camera.target"});
  // Default view direction is target - position = (0,-3,10): an up along it is invalid.
  m = error_of([] { load_scene_json(json::object(), "c.json", {"camera.up=[0,-3,10]"}); });
  expect_contains(m, {"c.json", "camera.up", "parallel"});
  m = error_of([] { load_scene_json(json::object(), "c.json", {"camera.up=[0,0.6,-2]"}); });
  expect_contains(m, {"camera.up"});
  EXPECT_NO_THROW(load_scene_json(json::object(), "c.json", {"camera.up=[0.01,-3,10]"}));
  m = error_of([] { load_scene_json(json::object(), "c.json", {"environment.type=exr"}); });
  expect_contains(m, {"c.json", "environment.path"});
}

TEST(SceneFields, SunDirectionIsNormalised) {
  Scene s = load_scene_json(json::object(), "s.json", {"environment.sun_direction=[3,4,0]"});
  EXPECT_NEAR(s.environment.sun_direction.x, 0.6, 1e-15);
  EXPECT_NEAR(s.environment.sun_direction.y, 0.8, 1e-15);
  EXPECT_EQ(s.environment.sun_direction.z, 0.0);
}

} // namespace
} // namespace snell::scene
