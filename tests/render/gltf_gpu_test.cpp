// glTF models on the GPU (validation on, as every GPU test): each valid
// sample model (gltf-samples/, see its README) is scaled to a unit box in
// front of the camera and must render with finite pixels that differ from
// the same scene without it; every file of the valid folders renders finite
// (or names the extension it requires); each broken model, in every broken
// folder, must be refused with an error naming its file, or render with
// finite pixels (never a crash or NaN).
#include "engine/core/error.hpp"
#include "engine/gltf/gltf_model.hpp"
#include "engine/render/renderer.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/assets_required.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <glm/common.hpp>

#include <cmath>
#include <algorithm>
#include <filesystem>

namespace snell::test {
namespace {
namespace fs = std::filesystem;

class GltfGpuTest : public VulkanTest {
protected:
  void SetUp() override {
    VulkanTest::SetUp();
    if (assets_dir_or_empty().empty()) SNELL_ASSETS_MISSING("shared assets not found (set SNELL_ASSETS_DIR)");
    dir_ = fs::path(assets_dir_or_empty()) / "gltf-samples";
    SNELL_REQUIRE_ASSET_DIR(dir_);
  }
  // The scene with the model fitted into a 1.6 m box at (0, 1, 0), or without
  // it, seen from +Z: glTF's front (a single-sided plane faces +Z there, and
  // its back faces are culled).
  std::vector<std::string> scene_with(const fs::path& file, bool model) {
    std::vector<std::string> set = {"water.model=none", "camera.position=[0,1.4,3]", "camera.target=[0,1,0]",
                                    "camera.fov_y_deg=50"};
    if (!model) return set;
    double scale = 1.0;
    glm::dvec3 centre(0.0);
    try {  // fit what loads; a file that does not load is the renderer's to refuse
      const auto m = gltf::load_gltf(file);
      glm::dvec3 lo(1e300), hi(-1e300);
      for (const auto& p : m.primitives)
        for (const auto& v : p.mesh.vertices) lo = glm::min(lo, glm::dvec3(v.position)), hi = glm::max(hi, glm::dvec3(v.position));
      if (hi.x >= lo.x) {
        const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-6});
        scale = 1.6 / extent;
        centre = (lo + hi) * 0.5;
      }
    } catch (const Error&) {
    }
    const glm::dvec3 at = glm::dvec3(0, 1, 0) - centre * scale;
    set.insert(set.end(), {"objects.0.shape=gltf", "objects.0.path=" + file.string(),
                           "objects.0.scale=" + std::to_string(scale),
                           "objects.0.position=[" + std::to_string(at.x) + "," + std::to_string(at.y) + "," +
                               std::to_string(at.z) + "]"});
    return set;
  }
  // Renders the model in front of the camera: true when it rendered (its
  // pixels finite), false when it was refused with a message holding `refusal`.
  bool renders_or_is_refused(const fs::path& file, const std::string& refusal) {
    SCOPED_TRACE(file.string());
    try {
      EXPECT_TRUE(rgb_stats(render(scene_with(file, true))).finite);
      return true;
    } catch (const Error& err) {
      EXPECT_NE(std::string(err.what()).find(refusal), std::string::npos) << err.what();
      return false;
    }
  }
  image::FloatImage render(const std::vector<std::string>& set) {
    render::Renderer r(ctx(), default_scene(64, 36, set));
    return r.capture(0.0).radiance;
  }
  fs::path dir_;
};

// The .gltf and .glb files in `folders` (under gltf-samples/), each folder's whole tree; a missing folder fails.
std::vector<fs::path> model_files(const fs::path& dir, const std::vector<std::string>& folders) {
  std::vector<fs::path> out;
  for (const auto& sub : folders) {
    const fs::path folder = dir / sub;
    if (!fs::is_directory(folder)) {
      ADD_FAILURE() << folder << " is not in the shared assets";
      continue;
    }
    for (const auto& e : fs::recursive_directory_iterator(folder))
      if (e.path().extension() == ".gltf" || e.path().extension() == ".glb") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

double changed_fraction(const image::FloatImage& a, const image::FloatImage& b) {
  size_t n = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) {
      double d = 0;
      for (uint32_t c = 0; c < 3; ++c) d = std::max(d, double(std::abs(a.at(x, y, c) - b.at(x, y, c))));
      n += d > 1e-3;
    }
  return double(n) / (a.width * a.height);
}

TEST_F(GltfGpuTest, ValidSampleModelsRender) {
  const std::vector<std::string> models = {
      "assimp/BoxTextured-glTF/BoxTextured.gltf", "assimp/BoxTextured-glTF-Binary/BoxTextured.glb",
      "assimp/BoxTextured-glTF-Embedded/BoxTextured.gltf", "assimp/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
      "assimp/textureTransform/TextureTransformTest.gltf", "assimp/BoxTexcoords-glTF/boxTexcoords.gltf",
      "assimp/SimpleMorph/glTF/SimpleMorph.gltf", "assimp/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf",
      "tinygltf/Cube/Cube.gltf"};
  const auto empty = render(scene_with({}, false));
  for (const auto& rel : models) {
    SCOPED_TRACE(rel);
    const fs::path file = dir_ / rel;
    if (!fs::exists(file)) {
      ADD_FAILURE() << file << " is not in the shared assets";
      continue;
    }
    const auto img = render(scene_with(file, true));
    EXPECT_TRUE(rgb_stats(img).finite);
    const double f = changed_fraction(img, empty);
    std::printf("  %-58s %5.1f%% of the pixels show the model\n", rel.c_str(), 100 * f);
    EXPECT_GT(f, 0.02);
  }
}

// Every file of every valid folder the samples' README lists (the morph,
// skin, clear-coat and primitive-mode tests too): it renders with finite
// pixels, validation-clean, or, only where the file requires an extension
// snell lacks (extensionsRequired), is refused saying so.
TEST_F(GltfGpuTest, EveryValidSampleFileRendersFiniteOrNamesItsRequiredExtension) {
  const std::vector<std::string> folders = {
      "assimp/BoxTextured-glTF", "assimp/BoxTextured-glTF-Binary", "assimp/BoxTextured-glTF-Embedded",
      "assimp/BoxTextured-glTF-pbrSpecularGlossiness", "assimp/BoxTextured-glTF-techniqueWebGL",
      "assimp/2CylinderEngine-glTF-Binary", "assimp/ClearCoat-glTF", "assimp/textureTransform",
      "assimp/MorphStressTest", "assimp/AnimatedMorphCube", "assimp/AnimatedMorphSphere", "assimp/SimpleMorph",
      "assimp/MorphPrimitivesTest", "assimp/cameras", "assimp/glTF-Asset-Generator", "assimp/glTF-Sample-Models",
      "assimp/simple_skin", "assimp/BoxTexcoords-glTF", "tinygltf/Cube", "tinygltf/CubeImageUriSpaces",
      "tinygltf/Extensions-issue97", "tinygltf/Extensions-overwrite-issue261"};
  size_t rendered = 0, refused = 0;
  for (const fs::path& file : model_files(dir_, folders))
    ++(renders_or_is_refused(file, "requires the extension") ? rendered : refused);
  std::printf("  valid sample files: %zu rendered finite, %zu refused for a required extension\n", rendered, refused);
  EXPECT_GE(rendered, 30u);
  EXPECT_LE(refused, 1u);
}

// camera.gltf_object: the model's own camera (Cameras.gltf looks at its plane).
TEST_F(GltfGpuTest, TheModelsCameraSeesTheModel) {
  const fs::path file = dir_ / "assimp/cameras/Cameras.gltf";
  const std::vector<std::string> base = {"water.model=none", "objects.0.shape=gltf", "objects.0.path=" + file.string(),
                                         "objects.0.name=cams", "camera.gltf_object=cams"};
  const auto img = render(base);
  EXPECT_TRUE(rgb_stats(img).finite);
  // The plane fills the middle of the camera's view.
  const auto centre = [](const image::FloatImage& im) { return glm::dvec3(im.at(32, 18, 0), im.at(32, 18, 1), im.at(32, 18, 2)); };
  render::Renderer r(ctx(), default_scene(64, 36, {"water.model=none"}));
  const auto sky = r.capture(0.0).radiance;
  EXPECT_GT(changed_fraction(img, sky), 0.1);
  EXPECT_GT(glm::length(centre(img) - centre(sky)), 1e-3);
}

TEST_F(GltfGpuTest, BrokenSampleModelsAreRefusedOrRenderFinite) {
  size_t refused = 0, rendered = 0;
  for (const fs::path& file :
       model_files(dir_, {"assimp/IndexOutOfRange", "assimp/BoxWithInfinites-glTF-Binary", "assimp/BoxBadNormals-glTF-Binary",
                          "assimp/RecursiveNodes", "assimp/MissingBin", "assimp/IncorrectVertexArrays",
                          "tinygltf/BoundsChecking", "assimp/wrongTypes", "assimp/issue_3269", "assimp/SchemaFailures",
                          "assimp/TestNoRootNode", "tinygltf/regression"}))
    ++(renders_or_is_refused(file, file.filename().string()) ? rendered : refused);
  std::printf("  broken models: %zu refused, %zu rendered finite\n", refused, rendered);
  EXPECT_GT(refused, 5u);
}

} // namespace
} // namespace snell::test
