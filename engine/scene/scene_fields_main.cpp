// snell_scene_fields [--markdown]: prints every scene field (path, type, default, range, doc).
#include <cstdio>

#include "engine/core/error.hpp"
#include "engine/scene/cli_args.hpp"
#include "engine/scene/scene.hpp"

int main(int argc, char** argv) {
  try {
    snell::cli::Parser p("snell_scene_fields", "Prints the table of every scene file field.");
    p.flag("markdown", "", "print a Markdown table (as in scenes/README.md)");
    snell::cli::Args a = p.parse_or_exit(argc, argv);
    std::string s = a.has("markdown") ? snell::scene::scene_fields_markdown()
                                      : snell::scene::scene_fields_help();
    std::fputs(s.c_str(), stdout);
    return 0;
  } catch (const snell::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return e.exit_code();
  }
}
