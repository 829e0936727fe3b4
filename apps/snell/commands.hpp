#pragma once
// The subcommands of the `snell` program. Each parses its own flags (--help)
// and returns the process exit code; snell::Error escapes to main().
#include "engine/scene/scene.hpp"

#include <filesystem>

namespace snell::app {

int render_command(int argc, const char* const* argv);
int devices_command(int argc, const char* const* argv);
int scene_fields_command(int argc, const char* const* argv);
int water_command(int argc, const char* const* argv);
int report_command(int argc, const char* const* argv);

// snell render with techniques.refraction = reference: the CPU reference
// tracer (engine/trace) writes the same files as a GPU render (frame-NNNN.exr
// and .png, passes.json with one "reference_trace" entry). The image does not
// depend on time, so it is traced once and written for every frame.
int render_reference(const scene::Scene& scene, const std::filesystem::path& out_dir, int frames);

} // namespace snell::app
