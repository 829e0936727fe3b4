// The objects list: every entry field settable by --set objects.N.<field> and
// in the file, wrong types, unknown fields, documented ranges (written out
// here, not read from the schema), and the rules between an object's fields.
#include "engine/scene/scene.hpp"
#include "engine/scene/scene_schema.hpp"
#include "tests/scene/scene_test_util.hpp"

namespace snell::scene::objects_test {
namespace {
using json = nlohmann::json;
using test::error_of;
using test::expect_contains;
using test::nest;

// A non-default value for each object field, and what that field needs besides.
struct Sample {
  std::string path;
  json value;
  std::vector<std::string> needs;  // --set overrides applied first
};
const std::vector<Sample> kSamples = {
    {"name", "ball", {}},
    {"shape", "plane", {}},
    {"radius", 2.5, {}},
    {"size", json::array({1.0, 2.0, 3.0}), {"objects.0.shape=box"}},
    {"path", "/abs/model.glb", {"objects.0.shape=gltf"}},
    {"scale", 0.25, {}},
    {"position", json::array({1.0, -2.0, 3.5}), {}},
    {"rotation_deg", json::array({10.0, 20.0, -30.0}), {}},
    {"material.type", "mirror", {}},
    {"material.base_color", json::array({0.1, 0.2, 0.3}), {}},
    {"material.roughness", 0.05, {}},
    {"material.metallic", 1.0, {}},
    {"material.metal", "custom", {"objects.0.material.ior_complex=[[0.2,3.1],[0.4,2.4],[1.4,1.8]]"}},
    {"material.ior_complex", json::array({json::array({0.2, 3.1}), json::array({0.4, 2.4}), json::array({1.4, 1.8})}),
     {"objects.0.material.metal=custom"}},
    {"material.ior", 1.33, {}},
    {"material.dispersion", 0.4, {}},
    {"material.transmission", 0.5, {}},
    {"material.thickness", 0.02, {}},
    {"material.attenuation_color", json::array({0.9, 0.5, 0.1}), {}},
    {"material.attenuation_distance", 0.3, {}},
    {"material.alpha", 0.25, {}},
    {"material.blend", "additive", {}},
    {"material.alpha_mode", "mask", {}},
    {"material.alpha_cutoff", 0.75, {}},
    {"material.alpha_to_coverage", true, {"render.msaa=4"}},
    {"material.texture", "checker", {}},
    {"material.texture_scale", 3.0, {}},
    {"cube_map.update", "faces-per-frame:2", {"objects.0.material.type=mirror"}},
    {"cube_map.resolution", 64, {}},
    {"motion.velocity", json::array({1.0, 0.0, -2.0}), {}},
    {"motion.path", json::array({json::array({0.0, 0.0, 0.0}), json::array({4.0, 0.0, 0.0}), json::array({4.0, 0.5, 3.0})}),
     {}},
    {"motion.speed_mps", 2.5, {}},
};

// The object's field as scene_to_json reports it.
json field_of(const Scene& s, const std::string& path) {
  json j = scene_to_json(s)["objects"][0];
  for (size_t start = 0;;) {
    const size_t dot = path.find('.', start);
    j = j.at(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return j;
    start = dot + 1;
  }
}

TEST(SceneObjects, EverySampleCoversEveryField) {
  for (const Field<Object>& f : object_fields()) {
    bool found = false;
    for (const Sample& s : kSamples) found = found || s.path == f.path;
    EXPECT_TRUE(found) << "no sample for objects.N." << f.path;
  }
}

TEST(SceneObjects, EveryFieldIsSettableBySetAndByFile) {
  for (const Sample& sm : kSamples) {
    SCOPED_TRACE(sm.path);
    std::vector<std::string> set = sm.needs;
    set.push_back("objects.0." + sm.path + "=" + sm.value.dump());
    const Scene by_set = load_scene_json(json::object(), "<set>", set);
    ASSERT_EQ(by_set.objects.size(), 1u);
    EXPECT_EQ(field_of(by_set, sm.path), sm.value);
    EXPECT_NE(field_of(Scene{.objects = {Object{}}}, sm.path), sm.value) << "the sample is the default";
    // The same in a file: the prerequisites first, as --set, then the entry.
    json doc = json::object();
    doc["objects"] = json::array({nest(sm.path, sm.value)});
    const Scene by_file = load_scene_json(doc, "<file>", sm.needs);
    EXPECT_EQ(field_of(by_file, sm.path), sm.value);
    if (sm.value.is_string()) {  // bare word
      set.back() = "objects.0." + sm.path + "=" + sm.value.get<std::string>();
      EXPECT_EQ(field_of(load_scene_json(json::object(), "<bare>", set), sm.path), sm.value);
    }
  }
}

TEST(SceneObjects, EveryFieldRejectsWrongTypeNamingIt) {
  for (const Field<Object>& f : object_fields()) {
    SCOPED_TRACE(f.path);
    const json wrong = f.rule.type == FieldType::String ? json(5) : json("oops");
    const std::string key = "objects.0." + f.path;
    std::string m = error_of([&] { load_scene_json(json::object(), "t.json", {key + "=" + wrong.dump()}); });
    expect_contains(m, {"t.json", key, wrong.dump()});
    json doc = json::object();
    doc["objects"] = json::array({json::object(), nest(f.path, wrong)});
    m = error_of([&] { load_scene_json(doc, "t.json"); });
    expect_contains(m, {"t.json", "objects.1." + f.path, wrong.dump()});
  }
}

TEST(SceneObjects, UnknownFieldsAreNamedWithASuggestion) {
  std::string m = error_of([] {
    load_scene_json(json::parse(R"({"objects": [{"material": {"roughnes": 0.2}}]})"), "u.json");
  });
  expect_contains(m, {"u.json", "unknown field 'objects.0.material.roughnes'", "objects.0.material.roughness"});
  m = error_of([] { load_scene_json(json::object(), "u.json", {"objects.0.colour=[1,0,0]"}); });
  expect_contains(m, {"u.json", "objects.0.colour"});
  m = error_of([] { load_scene_json(json::object(), "u.json", {"objects.0.material=1"}); });
  expect_contains(m, {"u.json", "section"});
  m = error_of([] { load_scene_json(json::parse(R"({"objects": [{"material": 3}]})"), "u.json"); });
  expect_contains(m, {"u.json", "objects.0.material", "section"});
  m = error_of([] { load_scene_json(json::parse(R"({"objects": [7]})"), "u.json"); });
  expect_contains(m, {"u.json", "objects.0", "must be an object"});
  // An index past the end (not the append slot) is out of range.
  m = error_of([] { load_scene_json(json::object(), "u.json", {"objects.1.radius=2"}); });
  expect_contains(m, {"u.json", "index 1 out of range", "objects has 0 entries"});
}

struct Boundary {
  std::string path;               // under objects.0.
  std::vector<std::string> ok, bad;
};
// The documented ranges (scenes/README.md), written out independently.
const std::vector<Boundary> kBoundaries = {
    {"radius", {"1e-6", "1e4"}, {"0", "-1"}},
    {"scale", {"1e-6"}, {"0", "-2"}},
    {"material.base_color", {"[0,0,0]", "[1,1,1]"}, {"[1.01,0,0]", "[0,-0.01,0]", "[0,0]"}},
    {"material.roughness", {"0", "1"}, {"-0.01", "1.01"}},
    {"material.metallic", {"0", "1"}, {"-0.01", "1.01"}},
    {"material.ior", {"1", "4"}, {"0.99", "4.01"}},
    {"material.dispersion", {"0", "10"}, {"-0.1", "10.1"}},
    {"material.transmission", {"0", "1"}, {"1.5"}},
    {"material.thickness", {"0"}, {"-0.001"}},
    {"material.attenuation_distance", {"0", "5"}, {"-1"}},
    {"material.alpha", {"0", "1"}, {"-0.1", "1.1"}},
    {"material.alpha_cutoff", {"0", "1"}, {"2"}},
    {"cube_map.resolution", {"8", "2048"}, {"7", "2049", "64.5"}},
    {"material.texture_scale", {"0.001", "10000"}, {"0", "10001"}},
    {"rotation_deg", {"[720,-45,0.5]"}, {"[0,0]", "[0,0,\"x\"]"}},
};

TEST(SceneObjects, RangeBoundaries) {
  for (const Boundary& b : kBoundaries) {
    const std::string key = "objects.0." + b.path;
    for (const std::string& v : b.ok) {
      SCOPED_TRACE(key + "=" + v);
      EXPECT_NO_THROW(load_scene_json(json::object(), "t.json", {key + "=" + v}));
    }
    for (const std::string& v : b.bad) {
      SCOPED_TRACE(key + "=" + v);
      expect_contains(error_of([&] { load_scene_json(json::object(), "t.json", {key + "=" + v}); }), {"t.json", key});
    }
  }
  // Sizes: each side > 0; a box takes three, a plane two.
  const std::vector<std::string> box = {"objects.0.shape=box"};
  auto with = [](std::vector<std::string> v, const std::string& s) { return v.push_back(s), v; };
  EXPECT_NO_THROW(load_scene_json(json::object(), "t.json", with(box, "objects.0.size=[0.1,2,3]")));
  expect_contains(error_of([&] { load_scene_json(json::object(), "t.json", with(box, "objects.0.size=[1,0,1]")); }),
                  {"objects.0.size", "> 0"});
  expect_contains(error_of([&] { load_scene_json(json::object(), "t.json", with(box, "objects.0.size=[1,1]")); }),
                  {"objects.0.size has 2 numbers", "box takes 3"});
  expect_contains(error_of([] {
                    load_scene_json(json::object(), "t.json", {"objects.0.shape=plane", "objects.0.size=[1,1,1]"});
                  }),
                  {"objects.0.size has 3 numbers", "plane takes 2"});
  expect_contains(error_of([] { load_scene_json(json::object(), "t.json", {"objects.0.size=[1,1,1,1]"}); }),
                  {"objects.0.size", "2 to 3 numbers"});
  // The complex IOR: n > 0, k >= 0, three pairs.
  const std::vector<std::string> custom = {"objects.0.material.metal=custom"};
  expect_contains(error_of([&] {
                    load_scene_json(json::object(), "t.json", with(custom, "objects.0.material.ior_complex=[[0,1],[1,1],[1,1]]"));
                  }),
                  {"objects.0.material.ior_complex", "n > 0"});
  expect_contains(error_of([&] {
                    load_scene_json(json::object(), "t.json", with(custom, "objects.0.material.ior_complex=[[1,-1],[1,1],[1,1]]"));
                  }),
                  {"objects.0.material.ior_complex"});
  expect_contains(error_of([&] {
                    load_scene_json(json::object(), "t.json", with(custom, "objects.0.material.ior_complex=[[1,1],[1,1]]"));
                  }),
                  {"objects.0.material.ior_complex", "3 [n, k] pairs"});
  // At most 256 objects.
  json many = json::object();
  many["objects"] = json::array();
  for (int i = 0; i < 257; ++i) many["objects"].push_back(json::object());
  expect_contains(error_of([&] { load_scene_json(many, "t.json"); }), {"t.json", "objects has 257 entries", "0..256"});
  many["objects"].erase(many["objects"].begin());
  EXPECT_NO_THROW(load_scene_json(many, "t.json"));
}

TEST(SceneObjects, RulesBetweenFieldsNameBothSides) {
  auto msg = [](std::vector<std::string> set) { return error_of([&] { load_scene_json(json::object(), "x.json", set); }); };
  expect_contains(msg({"objects.0.size=[1,1,1]"}), {"x.json", "objects.0.size", "box and plane", "sphere has radius"});
  expect_contains(msg({"objects.0.shape=gltf"}), {"objects.0.shape = \"gltf\" needs objects.0.path"});
  expect_contains(msg({"objects.0.path=a.glb"}), {"objects.0.path", "gltf", "sphere"});
  expect_contains(msg({"objects.0.material.metal=custom"}), {"objects.0.material.ior_complex"});
  expect_contains(msg({"objects.0.material.ior_complex=[[1,1],[1,1],[1,1]]"}),
                  {"objects.0.material.ior_complex", "material.metal = \"gold\"", "custom"});
  expect_contains(msg({"objects.0.material.alpha_to_coverage=true"}), {"alpha_to_coverage", "render.msaa = 4", "is 1"});
  expect_contains(msg({"objects.0.name=a", "objects.1.name=a"}), {"objects.1.name = \"a\"", "objects.0.name", "unique"});
  EXPECT_NO_THROW(load_scene_json(json::object(), "x.json", {"objects.0.name=a", "objects.1.name=b"}));
  // The cube map: a known update policy, and only on what reflects it.
  for (const char* bad : {"sometimes", "faces-per-frame:0", "faces-per-frame:7", "faces-per-frame:", "faces-per-frame:2x",
                          "faces-per-frame:-1", "Once"})
    expect_contains(msg({fmt::format("objects.0.cube_map.update=\"{}\"", bad)}),
                    {"x.json", "objects.0.cube_map.update", bad, "none", "every-frame", "faces-per-frame:K", "once"});
  expect_contains(msg({"objects.0.cube_map.update=\"once\""}),
                  {"objects.0.cube_map.update = \"once\"", "metal, mirror and glass", "objects.0.material.type is \"opaque\""});
  EXPECT_NO_THROW(load_scene_json(json::object(), "x.json", {"objects.0.cube_map.update=\"none\""}));  // opaque: fine
  for (const char* type : {"metal", "mirror", "glass"})
    EXPECT_NO_THROW(load_scene_json(json::object(), "x.json", {"objects.0.cube_map.update=\"every-frame\"",
                                                               fmt::format("objects.0.material.type={}", type)}));
  EXPECT_NO_THROW(load_scene_json(json::object(), "x.json", {"objects.0.shape=box", "objects.1.shape=box"}));
}

TEST(SceneObjects, PathsResolveLikeTheEnvironment) {
  const Scene s = load_scene_json(json::object(), "p.json",
                                  {"objects.0.shape=gltf", "objects.0.path=models/a.glb", "objects.1.material.texture=t.png",
                                   "objects.2.material.texture=checker", "objects.3.shape=gltf",
                                   "objects.3.path=/abs/b.gltf"},
                                  "/scenes");
  EXPECT_EQ(s.objects[0].path, "/scenes/models/a.glb");
  EXPECT_EQ(s.objects[1].material.texture, "/scenes/t.png");
  EXPECT_EQ(s.objects[2].material.texture, "checker");
  EXPECT_EQ(s.objects[3].path, "/abs/b.gltf");
  expect_contains(error_of([] {
                    load_scene_json(json::object(), "p.json", {"objects.0.shape=gltf", "objects.0.path=$models/a.glb"});
                  }),
                  {"objects.0.path", "$models/a.glb", "unknown variable"});
}

TEST(SceneObjects, GlassAndMirrorsAreSharpUnlessARoughnessIsGiven) {
  const Scene s = load_scene_json(json::object(), "g.json",
                                  {"objects.0.material.type=glass", "objects.1.material.type=mirror",
                                   "objects.2.material.type=glass", "objects.2.material.roughness=0.3",
                                   "objects.3.material.type=metal", "objects.4.material.type=opaque"});
  EXPECT_EQ(s.objects[0].material.roughness, 0.0);
  EXPECT_EQ(s.objects[1].material.roughness, 0.0);
  EXPECT_EQ(s.objects[2].material.roughness, 0.3);
  EXPECT_EQ(s.objects[3].material.roughness, 0.5);  // the field's default
  EXPECT_EQ(s.objects[4].material.roughness, 0.5);
}

TEST(SceneObjects, RoundTripsThroughSceneToJson) {
  const Scene s = load_scene_json(json::object(), "r.json",
                                  {"objects.0.shape=box", "objects.0.size=[1,2,3]", "objects.0.rotation_deg=[0,45,0]",
                                   "objects.0.material.type=metal", "objects.0.material.metal=copper",
                                   "objects.1.material.type=transparent", "objects.1.material.alpha=0.5"});
  const json j = scene_to_json(s);
  const Scene again = load_scene_json(j, "again");
  EXPECT_EQ(scene_to_json(again), j);
  ASSERT_EQ(again.objects.size(), 2u);
  EXPECT_EQ(again.objects[0].shape, Object::Shape::Box);
  EXPECT_EQ(again.objects[0].material.metal, Material::Metal::Copper);
  EXPECT_EQ(again.objects[1].material.alpha, 0.5);
}

TEST(SceneObjects, CameraFromAGltfObject) {
  const std::vector<std::string> gltf = {"objects.0.shape=gltf", "objects.0.path=/m/cams.gltf", "objects.0.name=cams"};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), gltf.begin(), gltf.end());
    return extra;
  };
  EXPECT_EQ(load_scene_json(json::object(), "c.json", with({"camera.gltf_object=cams"})).camera.gltf_object, "cams");
  json doc = json::parse(R"({"camera": {"gltf_object": "cams"}, "objects": [{"name": "cams", "shape": "gltf", "path": "/m/c.glb"}]})");
  EXPECT_EQ(load_scene_json(doc, "c.json").camera.gltf_object, "cams");
  expect_contains(error_of([&] { load_scene_json(json::object(), "c.json", with({"camera.gltf_object=other"})); }),
                  {"c.json", "camera.gltf_object = \"other\"", "gltf"});
  expect_contains(error_of([] {
                    load_scene_json(json::object(), "c.json", {"objects.0.name=ball", "camera.gltf_object=ball"});
                  }),
                  {"camera.gltf_object = \"ball\"", "shape \"gltf\""});
}

TEST(SceneWater, ModelNoneTurnsTheWaterOff) {
  EXPECT_TRUE(load_scene_json(json::object(), "w.json").water.enabled);
  const Scene s = load_scene_json(json::object(), "w.json", {"water.model=none"});
  EXPECT_EQ(s.water.model, Water::Model::None);
  EXPECT_FALSE(s.water.enabled);
  EXPECT_FALSE(load_scene_json(json::object(), "w.json", {"water.model=none", "water.enabled=true"}).water.enabled);
}

} // namespace
} // namespace snell::scene::objects_test
