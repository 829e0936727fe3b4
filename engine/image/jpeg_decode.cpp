#include "engine/image/jpeg_decode.hpp"

#include <csetjmp>
#include <cstdio>

#include <jpeglib.h>

namespace snell::image::detail {
namespace {

// libjpeg reports errors through error_exit; this one jumps back to decode().
struct ErrorManager {
  jpeg_error_mgr base;
  jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};
void on_error(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<ErrorManager*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}
void on_message(j_common_ptr, int) {}  // warnings (corrupt data it can recover from): silent

// Only C objects live between setjmp and the calls that may jump: no C++
// destructor is skipped. Returns 0, or 1 with e.message set; 2 over the limits.
int decode(const uint8_t* data, size_t size, uint32_t max_side, uint64_t max_pixels, ErrorManager& e,
           jpeg_decompress_struct& cinfo, std::vector<uint8_t>& out, uint32_t& w, uint32_t& h) {
  cinfo.err = jpeg_std_error(&e.base);
  e.base.error_exit = on_error;
  e.base.emit_message = on_message;
  if (setjmp(e.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return 1;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&cinfo, TRUE);
  if (cinfo.image_width == 0 || cinfo.image_height == 0 || cinfo.image_width > max_side ||
      cinfo.image_height > max_side || uint64_t(cinfo.image_width) * cinfo.image_height > max_pixels) {
    w = cinfo.image_width, h = cinfo.image_height;
    jpeg_destroy_decompress(&cinfo);
    return 2;
  }
  cinfo.out_color_space = JCS_EXT_RGBA;
  jpeg_start_decompress(&cinfo);
  w = cinfo.output_width, h = cinfo.output_height;
  out.resize(size_t(w) * h * 4);  // may throw bad_alloc: within the limits above
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = out.data() + size_t(cinfo.output_scanline) * w * 4;
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return 0;
}

} // namespace

JpegResult decode_jpeg(const uint8_t* data, size_t size, uint32_t max_side, uint64_t max_pixels) {
  JpegResult r;
  ErrorManager e{};
  jpeg_decompress_struct cinfo{};
  const int rc = decode(data, size, max_side, max_pixels, e, cinfo, r.rgba, r.width, r.height);
  if (rc == 1) r.error = std::string("broken JPEG (") + e.message + ")", r.rgba.clear();
  if (rc == 2)
    r.error = "JPEG of " + std::to_string(r.width) + " x " + std::to_string(r.height) +
              " pixels is over the texture limits", r.rgba.clear();
  return r;
}

} // namespace snell::image::detail
