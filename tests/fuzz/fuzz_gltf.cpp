// libFuzzer harness: the glTF loader (engine/gltf) on one file's bytes, from
// memory: .glb when the input starts with "glTF", else .gltf; no external
// files may be named (only data: URIs and the GLB chunk). Every input must
// either load or throw snell::Error; anything else is a bug.
#include "engine/core/error.hpp"
#include "engine/gltf/gltf_model.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  snell::gltf::Limits limits;
  limits.max_total_bytes = uint64_t(256) << 20;  // within libFuzzer's -rss_limit_mb=2048 under ASan
  limits.max_vertices = uint64_t(1) << 20;
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  try {
    const auto m = snell::gltf::load_gltf_memory(data, size, glb, "fuzz.gltf", {}, limits);
    for (const auto& p : m.primitives)
      for (uint32_t i : p.mesh.indices)
        if (i >= p.mesh.vertices.size()) std::abort();  // the loader let a bad index through
  } catch (const snell::Error& e) {
    if (std::strstr(e.what(), "fuzz.gltf") == nullptr) {
      std::fprintf(stderr, "error without the file name: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
