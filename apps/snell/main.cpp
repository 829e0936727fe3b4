// snell: command-line front end. `snell --help` lists the subcommands.
// Exit codes: 0 success, 1 internal error, 2 bad input or unsupported device
// request, 3 validation messages under --validate.
#include "engine/core/guarded_main.hpp"
#include "apps/snell/commands.hpp"
#include "engine/core/error.hpp"

#include <cstring>
#include <exception>
#include <fmt/format.h>
#include <string_view>

namespace {

constexpr const char* kUsage = R"(usage: snell <command> [options]

commands:
  render SCENE.json --out DIR   render frames headless (EXR + PNG + passes.json)
  devices                       list the Vulkan devices snell can use
  water SCENE.json --out F.exr  simulate one FFT ocean patch (height/dx/dz/jacobian EXR + JSON)
  scene-fields                  list every scene field with type, default and range
  report --out DIR              each approximation's error against its run time (JSON, Markdown, plots)

`snell <command> --help` describes each command's options.
exit codes: 0 ok, 1 internal error, 2 bad input / unsupported request, 3 validation messages (--validate)
)";

} // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    fmt::print(argc < 2 ? stderr : stdout, "{}", kUsage);
    return argc < 2 ? 2 : 0;
  }
  const std::string_view cmd = argv[1];
  const std::string program = fmt::format("snell {}", cmd);
  return snell::guarded_main(program.c_str(), [&] {
    if (cmd == "render") return snell::app::render_command(argc - 1, argv + 1);
    if (cmd == "devices") return snell::app::devices_command(argc - 1, argv + 1);
    if (cmd == "water") return snell::app::water_command(argc - 1, argv + 1);
    if (cmd == "report") return snell::app::report_command(argc - 1, argv + 1);
    if (cmd == "scene-fields") return snell::app::scene_fields_command(argc - 1, argv + 1);
    fmt::print(stderr, "snell: unknown command '{}'\n\n{}", cmd, kUsage);
    return 2;
  });
}
