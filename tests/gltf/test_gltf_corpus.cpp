// The glTF loader on real third-party files, each loaded by snell_gltf_probe
// in a child process under 2 GiB of address space and 10 s: it must print
// "ok ..." (exit 0), or "error: <message naming the file>" (exit 2, or 3 for a
// required extension snell lacks). A crash, hang, abort or stray exception
// fails the file.
// - The Khronos glTF-Validator corpus (gltf-validator/index.tsv, 372 files):
//   every file as above; of those whose expected report has no errors and
//   which list no extensionsRequired, at least 95% must load (the README
//   names the rest and why).
// - The assimp and tinygltf sample models (gltf-samples/): every file as
//   above, and the valid models named in its README must load.
#include "engine/core/error.hpp"
#include "tests/support/assets_required.hpp"
#include "tests/support/probe_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

namespace snell::test {
namespace {
namespace fs = std::filesystem;

fs::path assets() {
  if (const char* e = std::getenv("SNELL_ASSETS_DIR"); e && *e) return e;
  return SNELL_ASSETS_DIR_DEFAULT;
}

constexpr double kTimeout = 10.0;
constexpr rlim_t kMem = rlim_t(2) << 30;

std::string judge(const fs::path& file, const ProbeResult& r) {
  if (r.timed_out) return "timed out";
  if (r.over_memory) return "resident set over the memory cap";
  if (!r.exited) return "killed by signal " + std::to_string(r.signal) + " (" + strsignal(r.signal) + ")";
  if (r.exit_code == 0) return r.output.rfind("ok ", 0) == 0 ? "" : "exit 0 without 'ok': " + r.output;
  if (r.exit_code != 2 && r.exit_code != 3) return "exit code " + std::to_string(r.exit_code) + ": " + r.output;
  if (r.output.rfind("error: ", 0) != 0) return "exit " + std::to_string(r.exit_code) + " without 'error: ': " + r.output;
  if (r.output.find(file.string()) == std::string::npos) return "error message does not name the file: " + r.output;
  return "";
}

// The JSON of a .gltf, or of a .glb's JSON chunk; null if unreadable.
nlohmann::json json_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string text = bytes;
  if (file.extension() == ".glb") {
    if (bytes.size() < 20) return nullptr;
    uint32_t len = 0;
    std::memcpy(&len, bytes.data() + 12, 4);
    if (len > bytes.size() - 20) return nullptr;
    text = bytes.substr(20, len);
  }
  return nlohmann::json::parse(text, nullptr, false);
}

TEST(GltfCorpus, ValidatorConformanceFilesLoadOrFailCleanly) {
  const fs::path dir = assets() / "gltf-validator";
  SNELL_REQUIRE_ASSET_DIR(dir);
  std::ifstream index(dir / "index.tsv");
  ASSERT_TRUE(index) << dir / "index.tsv";
  struct Row {
    fs::path file;
    int errors;
  };
  std::vector<Row> rows;
  std::string line;
  std::getline(index, line);  // header
  while (std::getline(index, line)) {
    std::istringstream ls(line);
    std::string path, size, errors;
    std::getline(ls, path, '\t');
    std::getline(ls, size, '\t');
    std::getline(ls, errors, '\t');
    const std::string ext = fs::path(path).extension();
    if (ext != ".gltf" && ext != ".glb") continue;
    rows.push_back({dir / path, std::stoi(errors)});
  }
  ASSERT_EQ(rows.size(), 372u) << "the corpus changed";
  std::vector<fs::path> files;
  for (const Row& r : rows) files.push_back(r.file);
  const auto results = run_probes(SNELL_GLTF_PROBE, files, kTimeout, kMem);

  size_t loaded = 0, should = 0, did = 0, with_errors_refused = 0, with_errors = 0;
  std::string not_loaded;
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto rel = fs::relative(rows[i].file, dir).string();
    EXPECT_EQ(judge(rows[i].file, results[i]), "") << rel;
    loaded += results[i].exit_code == 0;
    if (rows[i].errors > 0) {
      ++with_errors;
      with_errors_refused += results[i].exit_code != 0;
      continue;
    }
    const nlohmann::json j = json_of(rows[i].file);
    if (j.is_object() && j.contains("extensionsRequired") && !j["extensionsRequired"].empty()) continue;
    ++should;
    if (results[i].exit_code == 0) ++did;
    else not_loaded += "\n  " + rel + ": " + results[i].output;
  }
  std::printf("validator corpus: %zu files, %zu loaded; %zu/%zu with an error-free report and no required "
              "extensions loaded (%.1f%%); %zu of %zu files with errors refused%s%s\n",
              rows.size(), loaded, did, should, 100.0 * double(did) / double(should), with_errors_refused, with_errors,
              not_loaded.empty() ? "" : "\nnot loaded:", not_loaded.c_str());
  EXPECT_GE(double(did), 0.95 * double(should));
}

TEST(GltfCorpus, SampleModelsLoadOrFailCleanlyAndTheValidOnesLoad) {
  const fs::path dir = assets() / "gltf-samples";
  SNELL_REQUIRE_ASSET_DIR(dir);
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && (e.path().extension() == ".gltf" || e.path().extension() == ".glb"))
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 50u);
  const auto results = run_probes(SNELL_GLTF_PROBE, files, kTimeout, kMem);
  // The valid models of the README, by folder (every file in them must load).
  const std::vector<std::string> valid = {
      "assimp/BoxTextured-glTF/", "assimp/BoxTextured-glTF-Binary/", "assimp/BoxTextured-glTF-Embedded/",
      "assimp/2CylinderEngine-glTF-Binary/", "assimp/textureTransform/", "assimp/cameras/",
      "assimp/glTF-Asset-Generator/Mesh_PrimitiveMode/", "assimp/BoxTexcoords-glTF/", "assimp/SimpleMorph/",
      "assimp/AnimatedMorphCube/", "tinygltf/Cube/", "tinygltf/CubeImageUriSpaces/"};
  size_t loaded = 0, valid_files = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string rel = fs::relative(files[i], dir).string();
    EXPECT_EQ(judge(files[i], results[i]), "") << rel;
    loaded += results[i].exit_code == 0;
    for (const auto& v : valid)
      if (rel.rfind(v, 0) == 0) {
        ++valid_files;
        EXPECT_EQ(results[i].exit_code, 0) << rel << ": " << results[i].output;
      }
  }
  std::printf("sample models: %zu files, %zu loaded, %zu in the valid folders\n", files.size(), loaded, valid_files);
  EXPECT_GT(valid_files, 20u);
}

} // namespace
} // namespace snell::test
