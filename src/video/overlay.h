// SPDX-License-Identifier: MIT
// 2D overlays drawn with MuJoCo's own text functions in the panel under each tile's 3D view: a
// caption (label, subtitle, simulated time) and a numeric table (one row per joint, one column per
// Track::columns entry), placed by LayOutTile (video/tile_layout.h).
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "video/clip.h"

namespace armbench::video {

// The caption "label / subtitle / t = 1.234 s" (an empty subtitle is left out), one line each,
// in `box` (CaptionSize, top left of the panel), its first big_lines lines in MuJoCo's big font.
// No allocation.
void DrawCaption(mjrRect box, const std::string& label, const std::string& subtitle, double t,
                 const mjrContext* con, int big_lines = 0);
// Size [px] of the caption box for these texts, the time line measured at t_max (the widest).
void CaptionSize(const std::string& label, const std::string& subtitle, double t_max,
                 const mjrContext* con, int* width, int* height, int big_lines = 0);
// The table "   <col 1> <col 2> ... / j1 +0.123 ...". Column widths are fixed over
// the whole clip (measured over all frames at construction), so the table does not jitter.
class OverlayTable {
 public:
  // values of each frame: rows x columns.size(), row-major. Empty columns: no table.
  OverlayTable(const std::vector<std::string>& columns, const std::vector<Frame>& frames,
               const mjrContext* con);
  bool empty() const { return columns_.empty() || rows_ == 0; }
  // Values of `column` with |v| > limits[row] are drawn red.
  void set_limits(int column, const std::vector<double>& limits) {
    limit_column_ = column;
    limits_ = limits;
  }
  int width() const { return width_; }    // [px]
  int height() const { return height_; }  // [px]
  // Draws the values of one frame (values.size() == rows x columns) in `box` (width() x
  // height(), from LayOutTile). No allocation.
  void Draw(mjrRect box, const std::vector<double>& values, const mjrContext* con) const;

 private:
  std::vector<std::string> columns_;
  int rows_ = 0;
  int label_width_ = 0;            // width of the "jN" column [px]
  std::vector<int> column_width_;  // [px]
  int limit_column_ = -1;
  std::vector<double> limits_;
  int line_ = 0, width_ = 0, height_ = 0;
};

// Writes "%+.3f" of v into buf (no allocation); returns buf.
const char* FormatValue(double v, char* buf, int size);
// Width in pixels of text in the context's normal font.
int TextWidth(const char* text, const mjrContext* con);

}  // namespace armbench::video
