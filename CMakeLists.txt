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
option(SNELL_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer build (scripts/run-sanitizers.sh)" OFF)
option(SNELL_FUZZ "libFuzzer harnesses with ASan + UBSan; needs clang (scripts/run-fuzz.sh)" OFF)
# A clean build compiles each target's files together, up to 8 to a unit
# (CMake's unity build). Most of a file's compile time is the same headers
# (nlohmann::json, GoogleTest, fmt, the standard library), which a unit parses
# once for all its files: on a 2-core machine the build goes from about 15 to
# about 7 minutes. Each file's local names therefore live in a namespace of
# its own where another file of its target has the same ones. For an
# edit-compile loop on one file, configure with -DSNELL_UNITY_BUILD=OFF.
option(SNELL_UNITY_BUILD "Compile each target's files together, up to 8 to a unit (faster clean builds)" ON)
set(SNELL_ASSETS_DIR "${CMAKE_SOURCE_DIR}/../shared/assets" CACHE PATH
    "Shared assets (openexr-images/...). Overridden at run time by SNELL_ASSETS_DIR.")

find_package(Vulkan REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(glm REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(JPEG REQUIRED)  # libjpeg-turbo: texture JPEGs (engine/image/jpeg_decode.hpp)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

if(SNELL_UNITY_BUILD AND NOT SNELL_FUZZ)  # the fuzz harnesses are one file each
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
if(SNELL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SNELL_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SNELL_SANITIZE)
  # Any UBSan finding aborts (no recovery), so the test fails where it happened.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Driver and layer stay loaded so LeakSanitizer can name them (tests/sanitizers/keep_modules.c).
  add_library(snell_keep_modules OBJECT tests/sanitizers/keep_modules.c)
  link_libraries(snell_keep_modules)
endif()

include(cmake/SnellShaders.cmake)

add_subdirectory(engine)
add_subdirectory(water)
add_subdirectory(shaders)
add_subdirectory(passes)
add_subdirectory(apps)

if(SNELL_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(SNELL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(SNELL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
