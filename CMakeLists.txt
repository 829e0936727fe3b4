cmake_minimum_required(VERSION 3.25)
project(snell VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SNELL_BUILD_TESTS "Build the test suite" ON)
option(SNELL_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(SNELL_BUILD_DEMO "Build the GLFW desktop demo" ON)
set(SNELL_ASSETS_DIR "${CMAKE_SOURCE_DIR}/../shared/assets" CACHE PATH
    "Shared assets (openexr-images/...). Overridden at run time by SNELL_ASSETS_DIR.")

find_package(Vulkan REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(glm REQUIRED)
find_package(OpenEXR REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)

include(cmake/SnellShaders.cmake)

add_subdirectory(engine)
add_subdirectory(water)
add_subdirectory(shaders)
add_subdirectory(passes)
add_subdirectory(apps)

if(SNELL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(SNELL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
