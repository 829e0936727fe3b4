# apps/: the `snell` command-line program and the desktop demo.
add_executable(snell snell/main.cpp snell/render_command.cpp snell/info_commands.cpp)
target_link_libraries(snell PRIVATE snell_render snell_scene snell_image fmt::fmt)
set_target_properties(snell PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
