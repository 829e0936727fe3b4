# snell_graph: render-graph compiler. Pure data: links only the Vulkan headers
# (enums/structs), never the loader, so it is tested without a Vulkan runtime.
add_library(snell_graph STATIC
  access.cpp
  vk_names.cpp
  graph.cpp
  validate.cpp
  dependencies.cpp
  compiler.cpp
  barriers.cpp
  pooling.cpp
  dump_dot.cpp
  dump_json.cpp
  render_pass.cpp
)
target_link_libraries(snell_graph PUBLIC Vulkan::Headers fmt::fmt nlohmann_json::nlohmann_json snell_base)
