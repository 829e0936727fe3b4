# bench/: snell-bench-fft, our 2D FFT (passes/fft_pass) vs VkFFT on the same device and FFTW on the CPU;
# snell-bench-ocean, the FFT ocean's stages; snell-bench-frame, every pass against a fill-rate floor.
# VkFFT (Debian libvkfft-dev, header-only) is used here only, never in the engine or tests.
find_package(glslang CONFIG QUIET)
find_path(VKFFT_INCLUDE_DIR vkFFT.h)
add_executable(snell-bench-fft fft_bench_main.cpp submit_timer.cpp interleaved.cpp snell_fft_bench.cpp vkfft_bench.cpp fftw_bench.cpp)
target_link_libraries(snell-bench-fft PRIVATE snell_passes snell_render snell_scene nlohmann_json::nlohmann_json)
# FFTW (Debian libfftw3-dev, single precision), the CPU peer column; bench only.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FFTW3F IMPORTED_TARGET fftw3f)
endif()
if(FFTW3F_FOUND)
  target_link_libraries(snell-bench-fft PRIVATE PkgConfig::FFTW3F)
  target_compile_definitions(snell-bench-fft PRIVATE SNELL_HAVE_FFTW=1)
else()
  message(STATUS "snell-bench-fft: FFTW (fftw3f) not found, the FFTW column will be null")
endif()
if(glslang_FOUND AND VKFFT_INCLUDE_DIR)
  target_include_directories(snell-bench-fft SYSTEM PRIVATE ${VKFFT_INCLUDE_DIR})
  target_compile_definitions(snell-bench-fft PRIVATE SNELL_HAVE_VKFFT=1)
  target_link_libraries(snell-bench-fft PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
                        Vulkan::Vulkan)
  # vkFFT.h is a 33k-line header with many unused variables/parameters.
  set_source_files_properties(vkfft_bench.cpp PROPERTIES COMPILE_OPTIONS "-w")
else()
  message(STATUS "snell-bench-fft: VkFFT or glslang not found, VkFFT column will be null")
endif()

# snell-bench-ocean: per-stage GPU ms of the FFT ocean (spectrum, FFT rows/cols, combine) per N.
add_executable(snell-bench-ocean ocean_stages_bench.cpp)
target_link_libraries(snell-bench-ocean PRIVATE snell_render snell_scene nlohmann_json::nlohmann_json)
set_target_properties(snell-bench-fft snell-bench-ocean PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# snell-bench-frame: per-pass times of the scenes against a fill-rate floor pass, per size.
add_executable(snell-bench-frame frame_bench_main.cpp frame_floor.cpp frame_compare.cpp)
target_link_libraries(snell-bench-frame PRIVATE snell_render snell_scene nlohmann_json::nlohmann_json)
target_compile_definitions(snell-bench-frame PRIVATE SNELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(snell-bench-frame PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
