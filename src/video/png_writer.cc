// SPDX-License-Identifier: MIT
#include "video/png_writer.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "core/error.h"

namespace armbench::video {
namespace {

// libpng's message of the last error on this thread.
thread_local char png_error_message[256];

void RecordPngError(png_structp png, png_const_charp message) {
  std::snprintf(png_error_message, sizeof(png_error_message), "%s", message);
  png_longjmp(png, 1);
}

// libpng reports errors by longjmp; this C-style function holds no C++ objects whose
// destructors a longjmp could skip. Returns nullptr on success, else libpng's message.
const char* WritePngStream(FILE* file, int width, int height, png_bytep* rows) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, &RecordPngError, nullptr);
  if (!png) return "cannot create the PNG writer";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "cannot create the PNG info";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return png_error_message;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return nullptr;
}

}  // namespace

void WritePng(const std::string& path, int width, int height, const unsigned char* rgb,
              bool bottom_up) {
  std::vector<png_bytep> rows(height);
  const size_t stride = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    const int source_row = bottom_up ? height - 1 - y : y;
    rows[y] = const_cast<png_bytep>(rgb + source_row * stride);
  }
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  errno = 0;
  const char* error = WritePngStream(file, width, height, rows.data());
  const int write_errno = errno;  // libpng writes with fwrite: the reason of its "Write Error"
  const bool closed = std::fclose(file) == 0;
  // Every failure after the file opened is a failure to write it (libpng: "Write Error").
  if (error)
    throw WriteFailed(path + ": cannot write: " +
                      (write_errno != 0 ? std::string(std::strerror(write_errno)) + " (libpng: " +
                                              error + ")"
                                        : std::string(error)));
  if (!closed) throw WriteFailed(path + ": cannot write: " + std::strerror(errno));
}

}  // namespace armbench::video
