# engine/: each folder is one library; see the README's layout section.
add_library(snell_base INTERFACE)
target_include_directories(snell_base INTERFACE ${CMAKE_SOURCE_DIR})
target_link_libraries(snell_base INTERFACE fmt::fmt)

foreach(sub graph image optics scene vk objects gltf render trace)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
