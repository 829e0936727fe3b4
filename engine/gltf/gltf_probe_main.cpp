// snell_gltf_probe FILE: loads a glTF file; prints "ok <primitives> <vertices>"
// and exits 0, or prints the error and exits 2 (3 for an unsupported required
// extension). Used by tests/gltf under memory and time limits.
#include "engine/core/error.hpp"
#include "engine/gltf/gltf_model.hpp"

#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  if (argc != 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::printf("usage: snell_gltf_probe FILE\n\nLoads a glTF 2.0 file (.gltf or .glb) and prints \"ok\" with its "
                "primitive and vertex counts (exit 0), or the error (exit 2; 3 for an unsupported required "
                "extension).\n");
    return argc == 2 ? 0 : 2;
  }
  try {
    const auto m = snell::gltf::load_gltf(argv[1]);
    size_t vertices = 0;
    for (const auto& p : m.primitives) vertices += p.mesh.vertices.size();
    std::printf("ok %zu %zu\n", m.primitives.size(), vertices);
    for (const auto& w : m.warnings) std::printf("warning: %s\n", w.c_str());
    return 0;
  } catch (const snell::Error& e) {
    std::printf("error: %s\n", e.what());
    return e.kind() == snell::ErrorKind::Unsupported ? 3 : 2;
  }
}
