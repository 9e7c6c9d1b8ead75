// SPDX-License-Identifier: MIT
#include "video/layout.h"

#include <cmath>

namespace armbench::video {

std::vector<mjrRect> TileViewports(int n, int width, int height) {
  int cols = n <= 3 ? n : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  if (cols < 1) cols = 1;
  const int rows = (n + cols - 1) / cols;
  std::vector<mjrRect> rects;
  rects.reserve(n);
  for (int i = 0; i < n; ++i) {
    const int col = i % cols, row = i / cols;  // row 0 is the top row
    const int in_row = row == rows - 1 ? n - row * cols : cols;
    // A shorter last row keeps the full rows' tile width and is centred (5 tracks: 3 + 2).
    const int shift = (cols - in_row) * width / (2 * cols);
    const int left = shift + col * width / cols, right = shift + (col + 1) * width / cols;
    const int top = row * height / rows, bottom = (row + 1) * height / rows;  // from the top
    rects.push_back(mjrRect{left, height - bottom, right - left, bottom - top});
  }
  return rects;
}

}  // namespace armbench::video
