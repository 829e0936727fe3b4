// exr_probe FILE [--rgba]: loads FILE with snell::image::read_envmap (or
// read_exr_rgba with --rgba). Prints "ok WxH <layout>" and exits 0, or
// "error: <message>" and exits 2. Used by the damaged-corpus test, which runs
// it in a child process under memory and time limits.
#include "engine/core/error.hpp"
#include "engine/image/exr_read.hpp"

#include <cstdio>
#include <cstring>
#include <exception>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: exr_probe FILE [--rgba]\n");
    return 1;
  }
  const bool rgba = argc > 2 && std::strcmp(argv[2], "--rgba") == 0;
  try {
    if (rgba) {
      const auto im = snell::image::read_exr_rgba(argv[1]);
      std::printf("ok %ux%u rgba\n", im.width, im.height);
    } else {
      const auto env = snell::image::read_envmap(argv[1]);
      std::printf("ok %ux%u %s\n", env.image.width, env.image.height, snell::image::layout_name(env.layout));
    }
    return 0;
  } catch (const snell::Error& e) {
    std::printf("error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::printf("error: (not a snell::Error) %s\n", e.what());
    return 3;
  }
}
