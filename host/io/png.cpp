#include "io/png.hpp"

#include <csetjmp>
#include <ostream>
#include <stdexcept>

#include <png.h>

#include "io/atomic_file.hpp"

namespace esoc {
namespace {

void write_to_stream(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::ostream*>(png_get_io_ptr(png))->write(reinterpret_cast<const char*>(data), std::streamsize(length));
}

void flush_stream(png_structp png) { static_cast<std::ostream*>(png_get_io_ptr(png))->flush(); }

// libpng reports errors by longjmp (its own convention: no C++ exception may
// cross its C frames); the message is kept for the exception thrown after.
void on_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

}  // namespace

void write_png(const std::string& path, const render::Image& image) {
  write_atomically(path, [&](std::ostream& out) {
    std::string error;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_error, nullptr);
    if (!png) throw std::runtime_error("libpng: cannot create a writer");
    png_infop info = png_create_info_struct(png);
    if (info && setjmp(png_jmpbuf(png)) == 0) {
      png_set_write_fn(png, &out, write_to_stream, flush_stream);
      png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                   PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
      png_write_info(png, info);
      for (int v = 0; v < image.height; ++v)
        png_write_row(png, const_cast<png_bytep>(&image.rgb[3 * std::size_t(v) * image.width]));
      png_write_end(png, nullptr);
    } else if (!info) {
      error = "cannot create the image header";
    }
    png_destroy_write_struct(&png, &info);
    if (!error.empty()) throw std::runtime_error("libpng: " + error);
  });
}

}  // namespace esoc
