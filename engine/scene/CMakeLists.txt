# snell_scene: scene JSON schema, loader, --set overrides, and the shared CLI parser.
add_library(snell_scene STATIC
  scene_schema.cpp
  scene_check.cpp
  scene_validate.cpp
  scene_override.cpp
  scene_load.cpp
  scene_json.cpp
  cli_args.cpp
  cube_update.cpp
  motion.cpp)
target_link_libraries(snell_scene PUBLIC nlohmann_json::nlohmann_json glm::glm fmt::fmt snell_base)
target_link_libraries(snell_scene PRIVATE CLI11::CLI11)
target_compile_definitions(snell_scene PRIVATE "SNELL_ASSETS_DIR=\"${SNELL_ASSETS_DIR}\"")

# Prints the generated field table (plain, or --markdown for scenes/README.md).
add_executable(snell_scene_fields scene_fields_main.cpp)
target_link_libraries(snell_scene_fields PRIVATE snell_scene)
