// libFuzzer harness: the scene loader (JSON text + --set overrides). Input:
// the scene file's text, then optionally a NUL byte and NUL-separated
// "key.path=value" overrides. Every input must either load or throw
// snell::Error with a message; anything else (a crash, another exception,
// a sanitizer report, a hang) is a bug.
#include "engine/core/error.hpp"
#include "engine/scene/scene.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const size_t nul = in.find('\0');
  const std::string text = in.substr(0, nul);
  std::vector<std::string> overrides;
  if (nul != std::string::npos) {
    size_t p = nul + 1;
    while (p <= in.size() && overrides.size() < 16) {
      const size_t q = in.find('\0', p);
      overrides.push_back(in.substr(p, q == std::string::npos ? std::string::npos : q - p));
      if (q == std::string::npos) break;
      p = q + 1;
    }
  }
  try {
    snell::scene::load_scene_text(text, "fuzz.json", overrides, "/nonexistent-base");
  } catch (const snell::Error& e) {
    if (std::string(e.what()).empty()) {
      std::fprintf(stderr, "snell::Error with an empty message\n");
      std::abort();
    }
  }
  return 0;
}
