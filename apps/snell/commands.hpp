#pragma once
// The subcommands of the `snell` program. Each parses its own flags (--help)
// and returns the process exit code; snell::Error escapes to main().
namespace snell::app {

int render_command(int argc, const char* const* argv);
int devices_command(int argc, const char* const* argv);
int scene_fields_command(int argc, const char* const* argv);
int water_command(int argc, const char* const* argv);

} // namespace snell::app
