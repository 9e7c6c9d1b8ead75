// SPDX-License-Identifier: MIT
// RGB24 image to PNG with libpng.
#pragma once

#include <string>

namespace armbench::video {

// Writes a width x height RGB24 image (tightly packed; bottom_up: rows as OpenGL returns them,
// written flipped so the PNG is upright) to `path` directly (callers use AtomicOutput).
// Throws std::runtime_error.
void WritePng(const std::string& path, int width, int height, const unsigned char* rgb,
              bool bottom_up);

}  // namespace armbench::video
