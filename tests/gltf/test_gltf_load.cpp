// The loader on small files written here: the node hierarchy's transforms
// (TRS and column-major matrices), flat normals when none are given,
// tangents generated from the texture coordinates, COLOR_0 in its three
// encodings, strips expanded, the material
// extensions no sample model has (volume, dispersion, emissive strength),
// and each kind of bad reference refused with a message naming the file and
// the object.
#include "engine/core/error.hpp"
#include "engine/gltf/gltf_model.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstring>
#include <initializer_list>
#include <string>
#include <tuple>

namespace snell::gltf {
namespace {
using json = nlohmann::json;

std::string base64(const std::vector<uint8_t>& b) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < b.size(); i += 3) {
    const uint32_t v = (uint32_t(b[i]) << 16) | (i + 1 < b.size() ? uint32_t(b[i + 1]) << 8 : 0) |
                       (i + 2 < b.size() ? uint32_t(b[i + 2]) : 0);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < b.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < b.size() ? k[v & 63] : '=';
  }
  return out;
}

// One triangle (0,0,0), (1,0,0), (0,1,0) with no normals, as a glTF document.
json triangle_doc() {
  std::vector<uint8_t> bytes(36);
  const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::memcpy(bytes.data(), p, 36);
  return json::parse(R"({
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"children": [1], "translation": [10, 0, 0]}, {"mesh": 0, "scale": [2, 2, 2]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,)" + base64(bytes) + R"("}]
  })");
}

Model load(const json& doc) {
  const std::string text = doc.dump();
  return load_gltf_memory(reinterpret_cast<const uint8_t*>(text.data()), text.size(), false, "t.gltf", {});
}
std::string error_of(const json& doc) {
  try {
    load(doc);
  } catch (const Error& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(GltfLoad, HierarchyTransformsAndFlatNormals) {
  const Model m = load(triangle_doc());
  ASSERT_EQ(m.primitives.size(), 1u);
  const auto& mesh = m.primitives[0].mesh;
  ASSERT_EQ(mesh.indices.size(), 3u);
  // Parent translation (10, 0, 0) after the child's scale 2.
  EXPECT_EQ(glm::vec3(mesh.vertices[1].position), glm::vec3(12, 0, 0));
  EXPECT_EQ(glm::vec3(mesh.vertices[2].position), glm::vec3(10, 2, 0));
  for (const auto& v : mesh.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6);  // counter-clockwise: +Z
}

TEST(GltfLoad, BadReferencesNameTheFileAndTheObject) {
  auto with = [](auto edit) {
    json d = triangle_doc();
    edit(d);
    return error_of(d);
  };
  auto has = [](const std::string& m, const std::string& part) {
    EXPECT_NE(m.find("t.gltf"), std::string::npos) << m;
    EXPECT_NE(m.find(part), std::string::npos) << m;
  };
  has(with([](json& d) { d["accessors"][0]["count"] = 4; }), "");  // past the view: tinygltf or snell
  has(with([](json& d) { d["nodes"][1]["children"] = {0}; }), "cycle");
  has(with([](json& d) { d["nodes"][1]["mesh"] = 7; }), "mesh 7");
  has(with([](json& d) {
        d["meshes"][0]["primitives"][0]["indices"] = 1;
        d["accessors"].push_back({{"bufferView", 1}, {"componentType", 5121}, {"count", 3}, {"type", "SCALAR"}});
        d["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 3}});
        d["buffers"].push_back({{"byteLength", 3}, {"uri", "data:application/octet-stream;base64,AAEF"}});
      }),
      "index 2 = 5 is out of range");
  has(with([](json& d) { d["nodes"][0]["rotation"] = {0, 0, 0, 0}; }), "unit quaternion");
  has(with([](json& d) { d["extensionsRequired"] = {"KHR_draco_mesh_compression"}; d["extensionsUsed"] = {"KHR_draco_mesh_compression"}; }),
      "KHR_draco_mesh_compression");
  has(with([](json& d) { d["buffers"][0]["uri"] = "$(touch /tmp/snell_pwned).bin"; }), "");
  EXPECT_FALSE(std::filesystem::exists("/tmp/snell_pwned")) << "a URI was expanded by a shell";
}

TEST(GltfLoad, MaterialTexturesAndTheirSamplers) {
  json d = triangle_doc();
  d["meshes"][0]["primitives"][0]["material"] = 0;
  d["materials"] = json::parse(R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0,
      "extensions": {"KHR_texture_transform": {"offset": [0.5, 0], "rotation": 1.5, "scale": [2, 3]}}},
      "roughnessFactor": 0.25, "metallicFactor": 0.5}, "alphaMode": "MASK", "alphaCutoff": 0.3,
      "extensions": {"KHR_materials_ior": {"ior": 1.7}, "KHR_materials_transmission": {"transmissionFactor": 0.8}}}])");
  d["textures"] = json::parse(R"([{"source": 0, "sampler": 0}])");
  d["samplers"] = json::parse(R"([{"wrapS": 33071, "wrapT": 33648, "magFilter": 9728}])");
  d["images"] = json::parse(R"([{"uri": "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR4nGP43+DwHwAHAAK/K9fH4gAAAABJRU5ErkJggg=="}])");
  d["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_ior", "KHR_materials_transmission"};
  const Model m = load(d);
  ASSERT_EQ(m.materials.size(), 1u);
  const Material& mat = m.materials[0];
  EXPECT_EQ(mat.roughness, 0.25f);
  EXPECT_EQ(mat.metallic, 0.5f);
  EXPECT_EQ(mat.alpha_mode, Material::AlphaMode::Mask);
  EXPECT_NEAR(mat.alpha_cutoff, 0.3f, 1e-6);
  EXPECT_NEAR(mat.ior, 1.7f, 1e-6);
  EXPECT_NEAR(mat.transmission, 0.8f, 1e-6);
  ASSERT_TRUE(mat.base_color_tex.valid());
  EXPECT_EQ(mat.base_color_tex.wrap_u, TextureRef::Wrap::Clamp);
  EXPECT_EQ(mat.base_color_tex.wrap_v, TextureRef::Wrap::Mirror);
  EXPECT_TRUE(mat.base_color_tex.nearest);
  EXPECT_EQ(mat.base_color_tex.offset, glm::vec2(0.5f, 0.0f));
  EXPECT_EQ(mat.base_color_tex.scale, glm::vec2(2.0f, 3.0f));
  EXPECT_NEAR(mat.base_color_tex.rotation, 1.5f, 1e-6);
  ASSERT_EQ(m.images.at(0).width, 1u);
  EXPECT_EQ(m.images[0].rgba, (std::vector<uint8_t>{255, 128, 64, 255}));
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  // A sampler that does not exist, a wrap mode that is not glTF's.
  json bad = d;
  bad["textures"][0]["sampler"] = 3;
  EXPECT_NE(error_of(bad).find("sampler 3"), std::string::npos) << error_of(bad);
  bad = d;
  bad["samplers"][0]["wrapS"] = 1234;
  EXPECT_NE(error_of(bad).find("t.gltf"), std::string::npos) << error_of(bad);
}

// KHR_materials_volume, _dispersion and _emissive_strength, which no sample
// model uses: a material written here with each, its values read back, and
// each one's out-of-range value refused naming the extension and the field.
TEST(GltfLoad, VolumeDispersionAndEmissiveStrength) {
  json d = triangle_doc();
  d["meshes"][0]["primitives"][0]["material"] = 0;
  d["materials"] = json::parse(R"([{"emissiveFactor": [0.5, 0.25, 1.0],
      "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1.0},
                     "KHR_materials_volume": {"thicknessFactor": 0.4, "attenuationColor": [0.9, 0.5, 0.2],
                                              "attenuationDistance": 2.5},
                     "KHR_materials_dispersion": {"dispersion": 0.6},
                     "KHR_materials_emissive_strength": {"emissiveStrength": 4.0}}}])");
  d["extensionsUsed"] = {"KHR_materials_transmission", "KHR_materials_volume", "KHR_materials_dispersion",
                         "KHR_materials_emissive_strength"};
  const Model m = load(d);
  ASSERT_EQ(m.materials.size(), 1u);
  const Material& mat = m.materials[0];
  EXPECT_NEAR(mat.thickness, 0.4f, 1e-7);
  EXPECT_EQ(mat.attenuation_color, glm::vec3(0.9f, 0.5f, 0.2f));
  EXPECT_NEAR(mat.attenuation_distance, 2.5f, 1e-7);
  EXPECT_NEAR(mat.dispersion, 0.6f, 1e-7);
  EXPECT_NEAR(mat.emissive_strength, 4.0f, 1e-7);
  EXPECT_EQ(mat.emissive, glm::vec3(0.5f, 0.25f, 1.0f));
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  // The defaults when an extension leaves a field out: no absorption, no dispersion, strength 1.
  json plain = d;
  plain["materials"][0]["extensions"] = json::parse(R"({"KHR_materials_volume": {}, "KHR_materials_dispersion": {},
      "KHR_materials_emissive_strength": {}})");
  const Material& p = load(plain).materials[0];
  EXPECT_EQ(p.attenuation_distance, 0.0f);
  EXPECT_EQ(p.attenuation_color, glm::vec3(1.0f));
  EXPECT_EQ(p.dispersion, 0.0f);
  EXPECT_EQ(p.emissive_strength, 1.0f);
  for (const auto& [ext, field, value] :
       {std::tuple{"KHR_materials_volume", "attenuationDistance", json(0.0)},
        std::tuple{"KHR_materials_volume", "thicknessFactor", json(-1.0)},
        std::tuple{"KHR_materials_dispersion", "dispersion", json(-0.5)},
        std::tuple{"KHR_materials_emissive_strength", "emissiveStrength", json("bright")}}) {
    json bad = d;
    bad["materials"][0]["extensions"][ext][field] = value;
    const std::string e = error_of(bad);
    EXPECT_NE(e.find(ext), std::string::npos) << e;
    EXPECT_NE(e.find("t.gltf"), std::string::npos) << e;
  }
}

TEST(GltfLoad, VertexAndIndexBudgetsAreNamed) {
  const std::string text = triangle_doc().dump();
  auto message_under = [&](const Limits& limits) {
    try {
      load_gltf_memory(reinterpret_cast<const uint8_t*>(text.data()), text.size(), false, "t.gltf", {}, limits);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(loaded)");
  };
  Limits few;
  few.max_vertices = 2;  // the triangle has 3
  EXPECT_NE(message_under(few).find("limit of vertices"), std::string::npos) << message_under(few);
  Limits corners;
  corners.max_indices = 2;  // and 3 corners
  EXPECT_NE(message_under(corners).find("limit of indices"), std::string::npos) << message_under(corners);
}

TEST(GltfLoad, StripsAreExpandedKeepingTheWinding) {
  json d = triangle_doc();
  std::vector<uint8_t> bytes(48);
  const float p[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  std::memcpy(bytes.data(), p, 48);
  d["buffers"][0] = {{"byteLength", 48}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}};
  d["bufferViews"][0]["byteLength"] = 48;
  d["accessors"][0]["count"] = 4;
  d["accessors"][0]["max"] = {1, 1, 0};
  d["meshes"][0]["primitives"][0]["mode"] = 5;  // triangle strip
  const Model m = load(d);
  ASSERT_EQ(m.primitives.at(0).mesh.indices.size(), 6u);
  for (const auto& v : m.primitives[0].mesh.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6) << "a strip triangle flipped";
}

// A mirroring node (negative determinant) makes glTF's front faces clockwise
// (glTF 2.0, 3.7.2.1); the loaded mesh winds them counter-clockwise again, so
// the winding's normal agrees with the transformed vertex normal.
TEST(GltfLoad, AMirroringNodeKeepsFrontFacesCounterClockwise) {
  for (const char* scale : {"[2, 2, 2]", "[-2, 2, 2]", "[2, -2, -2]", "[-1, -1, -1]"}) {
    json d = triangle_doc();
    d["nodes"][1]["scale"] = json::parse(scale);
    const Model m = load(d);
    const auto& mesh = m.primitives.at(0).mesh;
    ASSERT_EQ(mesh.indices.size(), 3u);
    const glm::vec3 a = mesh.vertices[mesh.indices[0]].position, b = mesh.vertices[mesh.indices[1]].position,
                    c = mesh.vertices[mesh.indices[2]].position;
    const glm::vec3 winding = glm::cross(b - a, c - a);
    for (const auto& v : mesh.vertices) EXPECT_GT(glm::dot(winding, v.normal), 0.0f) << "scale " << scale;
  }
}

// A triangle (0,0,0), (1,0,0), (0,1,0) with +Z normals, texture coordinates
// `uv` (three pairs) and any further attribute accessors appended by the caller.
json lit_triangle_doc(const std::array<float, 6>& uv) {
  std::vector<uint8_t> bytes(36 + 36 + 24);
  const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, n[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  std::memcpy(bytes.data(), p, 36);
  std::memcpy(bytes.data() + 36, n, 36);
  std::memcpy(bytes.data() + 72, uv.data(), 24);
  return json::parse(R"({
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 72, "byteLength": 24}],
    "buffers": [{"byteLength": 96, "uri": "data:application/octet-stream;base64,)" + base64(bytes) + R"("}]
  })");
}

// Appends `bytes` as buffer 1 with one buffer view and an accessor of it;
// returns the accessor's index.
int add_accessor(json& d, const std::vector<uint8_t>& bytes, int component_type, const char* type, bool normalized) {
  const int buffer = int(d["buffers"].size()), view = int(d["bufferViews"].size()), acc = int(d["accessors"].size());
  d["buffers"].push_back({{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}});
  d["bufferViews"].push_back({{"buffer", buffer}, {"byteLength", bytes.size()}});
  json a = {{"bufferView", view}, {"componentType", component_type}, {"count", 3}, {"type", type}};
  if (normalized) a["normalized"] = true;
  d["accessors"].push_back(a);
  return acc;
}
template <class T>
std::vector<uint8_t> bytes_of(std::initializer_list<T> v) {
  std::vector<uint8_t> out(v.size() * sizeof(T));
  std::memcpy(out.data(), std::data(v), out.size());
  return out;
}

// glTF 2.0, 5.25 (node.matrix): a 4x4 column-major local transform. Here a
// quarter turn about +Z (x -> y, y -> -x) then a shift of 5 along +Y, under a
// parent shifted 10 along +X; the expected corners are worked by hand.
TEST(GltfLoad, AMatrixNodeIsColumnMajorAndComposesWithItsParent) {
  json d = triangle_doc();
  d["nodes"][1].erase("scale");
  d["nodes"][1]["matrix"] = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 5, 0, 1};
  const Model m = load(d);
  const auto& v = m.primitives.at(0).mesh.vertices;
  ASSERT_EQ(v.size(), 3u);
  auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-5f; };
  EXPECT_PRED2(near, v[0].position, glm::vec3(10, 5, 0));  // (0,0,0)
  EXPECT_PRED2(near, v[1].position, glm::vec3(10, 6, 0));  // (1,0,0) -> (0,1,0) + (0,5,0) + (10,0,0)
  EXPECT_PRED2(near, v[2].position, glm::vec3(9, 5, 0));   // (0,1,0) -> (-1,0,0) + ...
  for (const auto& x : v) EXPECT_NEAR(x.normal.z, 1.0f, 1e-6);  // still counter-clockwise about +Z

  json bad = triangle_doc();
  bad["nodes"][1]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0};  // 15 numbers
  EXPECT_NE(error_of(bad).find("t.gltf"), std::string::npos) << error_of(bad);
  EXPECT_NE(error_of(bad).find("matrix"), std::string::npos) << error_of(bad);
}

// Without TANGENT the loader derives it from the texture coordinates (glTF
// 2.0, 3.7.2.1: MikkTSpace-style, w the bitangent sign; v grows down the
// image, so cross(N, T) * w points toward decreasing v). Worked by hand for
// this triangle: dP/du = +X and dP/dv = +Y give T = (1, 0, 0, -1); mirroring
// u gives T = (-1, 0, 0, +1).
TEST(GltfLoad, TangentsAreGeneratedFromTheTextureCoordinatesWhenAbsent) {
  struct Case {
    std::array<float, 6> uv;
    glm::vec4 tangent;
  };
  for (const Case& c : {Case{{0, 0, 1, 0, 0, 1}, {1, 0, 0, -1}}, Case{{1, 0, 0, 0, 1, 1}, {-1, 0, 0, 1}},
                        Case{{0, 1, 1, 1, 0, 0}, {1, 0, 0, 1}}}) {
    const Model m = load(lit_triangle_doc(c.uv));
    for (const auto& v : m.primitives.at(0).mesh.vertices) {
      EXPECT_NEAR(glm::length(glm::vec3(v.tangent) - glm::vec3(c.tangent)), 0.0f, 1e-5f)
          << "uv " << c.uv[2] << "," << c.uv[3] << ": " << v.tangent.x << " " << v.tangent.y << " " << v.tangent.z;
      EXPECT_EQ(v.tangent.w, c.tangent.w) << "uv " << c.uv[2] << "," << c.uv[3];
    }
  }
  // A TANGENT the file gives is kept; a zero one is replaced by the derived tangent.
  for (const bool zero : {false, true}) {
    json d = lit_triangle_doc({0, 0, 1, 0, 0, 1});
    const float t = zero ? 0.0f : 1.0f;
    const int acc = add_accessor(d, bytes_of<float>({0, t, 0, 1, 0, t, 0, 1, 0, t, 0, 1}), 5126, "VEC4", false);
    d["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = acc;
    const glm::vec4 want = zero ? glm::vec4(1, 0, 0, -1) : glm::vec4(0, 1, 0, 1);
    const Model m = load(d);
    for (const auto& v : m.primitives.at(0).mesh.vertices)
      EXPECT_NEAR(glm::length(v.tangent - want), 0.0f, 1e-5f) << (zero ? "zero TANGENT" : "given TANGENT");
  }
}

// glTF 2.0, 3.7.2.1: COLOR_0 is VEC3 or VEC4 of float, or of normalized
// unsigned byte or short (x / 255, x / 65535); VEC3 has alpha 1.
TEST(GltfLoad, VertexColoursInEveryEncoding) {
  struct Case {
    const char* name;
    std::vector<uint8_t> bytes;
    int component_type;
    const char* type;
    glm::vec4 want0;
  };
  const std::vector<Case> cases = {
      {"float VEC3", bytes_of<float>({0.25f, 0.5f, 1, 0, 0, 0, 0, 0, 0}), 5126, "VEC3", {0.25f, 0.5f, 1, 1}},
      {"float VEC4", bytes_of<float>({0.25f, 0.5f, 1, 0.75f, 0, 0, 0, 0, 0, 0, 0, 0}), 5126, "VEC4", {0.25f, 0.5f, 1, 0.75f}},
      {"ubyte VEC4", bytes_of<uint8_t>({51, 102, 255, 0, 0, 0, 0, 0, 0, 0, 0, 0}), 5121, "VEC4", {0.2f, 0.4f, 1, 0}},
      {"ushort VEC3", bytes_of<uint16_t>({65535, 13107, 0, 0, 0, 0, 0, 0, 0, 0}), 5123, "VEC3", {1, 0.2f, 0, 1}},
  };
  for (const Case& c : cases) {
    json d = triangle_doc();
    auto bytes = c.bytes;
    bytes.resize(std::max<size_t>(bytes.size(), 4));
    const int acc = add_accessor(d, bytes, c.component_type, c.type, c.component_type != 5126);
    d["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = acc;
    const Model m = load(d);
    // Flat normals: one vertex per corner, in index order, so vertex 0 is corner 0.
    const glm::vec4 got = m.primitives.at(0).mesh.vertices.at(0).color;
    EXPECT_NEAR(glm::length(got - c.want0), 0.0f, 1e-6f) << c.name << ": " << got.x << " " << got.y << " " << got.z << " " << got.w;
  }
  // Without COLOR_0 the colour is white.
  EXPECT_EQ(load(triangle_doc()).primitives.at(0).mesh.vertices.at(0).color, glm::vec4(1.0f));
}

} // namespace
} // namespace snell::gltf
