// snell devices / snell scene-fields: what the machine offers, what a scene may say.
#include "apps/snell/commands.hpp"
#include "engine/render/scene_limits.hpp"
#include "engine/scene/cli_args.hpp"
#include "engine/scene/scene.hpp"
#include "engine/vk/context.hpp"

#include <fmt/format.h>

namespace snell::app {

int devices_command(int argc, const char* const* argv) {
  cli::Parser p("snell devices", "List the Vulkan devices; --device takes an index or a name from this list.");
  p.parse_or_exit(argc, argv);
  for (auto& d : vk::Context::list_devices())
    fmt::print("[{}] {} (Vulkan {}.{}.{})\n", d.index, d.name, VK_API_VERSION_MAJOR(d.api_version),
               VK_API_VERSION_MINOR(d.api_version), VK_API_VERSION_PATCH(d.api_version));
  return 0;
}

int scene_fields_command(int argc, const char* const* argv) {
  cli::Parser p("snell scene-fields",
                "Print every scene field: dotted path, type, default, range and meaning; with --device, also the "
                "limits that depend on that device (checked before any work when a scene is rendered).");
  p.flag("markdown", "", "print a Markdown table instead of plain text")
      .flag("device", "NAME|INDEX", "also print this device's limits on the scene fields (\"\" = the default device)");
  auto args = p.parse_or_exit(argc, argv);
  fmt::print("{}", args.has("markdown") ? scene::scene_fields_markdown() : scene::scene_fields_help());
  if (args.has("device")) {
    vk::ContextOptions o;
    o.device = args.get("device");
    vk::Context ctx(o);
    fmt::print("\nlimits on '{}':\n", ctx.device_name());
    for (const auto& row : render::device_limit_rows(ctx)) fmt::print("  {:<42} {}\n", row.field, row.limit);
  }
  return 0;
}

} // namespace snell::app
