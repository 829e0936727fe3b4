// tinygltf's implementation (Debian's libtinygltf-dev header), compiled into
// snell_gltf rather than linked from libtinygltf.so, so that the sanitizer and
// fuzzing builds instrument the parser too (scripts/run-fuzz.sh gltf). Its
// stb_image is left out: images go through snell's decoder (the image loader
// callback in gltf_load.cpp), and snell writes no glTF.
// (TINYGLTF_NO_STB_IMAGE and TINYGLTF_NO_STB_IMAGE_WRITE are set for all of snell_gltf in CMakeLists.txt.)
#define TINYGLTF_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop
