# snell_image: EXR/PNG I/O, tone mapping, OpenEXR environment-map conventions.
add_library(snell_image STATIC
  atomic_write.cpp
  envmap_dirs.cpp
  envmap_sample.cpp
  exr_header_check.cpp
  exr_read.cpp
  exr_write.cpp
  png_write.cpp
  ldr_read.cpp
  mip_chain.cpp
  jpeg_decode.cpp
  tonemap.cpp
  image_error.cpp)
target_include_directories(snell_image PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(snell_image PUBLIC snell_base glm::glm fmt::fmt OpenEXR::OpenEXR PRIVATE OpenEXR::OpenEXRCore JPEG::JPEG)
