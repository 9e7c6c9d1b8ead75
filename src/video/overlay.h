// 2D overlays drawn with MuJoCo's own text functions after mjr_render: a caption box
// (label, subtitle, simulated time) at the top left and a numeric table (one row per joint,
// one column per Track::columns entry) at the bottom left of a viewport.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "video/clip.h"

namespace armbench::video {

// Top-left box: "label\nsubtitle\nt = 1.234 s" (mjr_overlay). No allocation.
void DrawCaption(mjrRect viewport, const std::string& label, const std::string& subtitle,
                 double t, const mjrContext* con);

// Bottom-left table "   <col 1> <col 2> ... / j1 +0.123 ...". Column widths are fixed over
// the whole clip (measured over all frames at construction), so the table does not jitter.
class OverlayTable {
 public:
  // values of each frame: rows x columns.size(), row-major. Empty columns: no table.
  OverlayTable(const std::vector<std::string>& columns, const std::vector<Frame>& frames,
               const mjrContext* con);
  bool empty() const { return columns_.empty() || rows_ == 0; }
  // Draws the values of one frame (values.size() == rows x columns). No allocation.
  void Draw(mjrRect viewport, const std::vector<double>& values, const mjrContext* con) const;

 private:
  std::vector<std::string> columns_;
  int rows_ = 0;
  int label_width_ = 0;            // width of the "jN" column [px]
  std::vector<int> column_width_;  // [px]
};

// Writes "%+.3f" of v into buf (no allocation); returns buf.
const char* FormatValue(double v, char* buf, int size);
// Width in pixels of text in the context's normal font.
int TextWidth(const char* text, const mjrContext* con);

}  // namespace armbench::video
