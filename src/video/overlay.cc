// SPDX-License-Identifier: MIT
#include "video/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "figures/palette.h"

namespace armbench::video {
namespace {

constexpr int kPad = 4;         // box padding [px]
constexpr int kLineGap = 2;     // extra space between rows [px]
constexpr int kColumnGap = 12;  // space between table columns [px]
constexpr float kHeaderGray = 0.7f;

}  // namespace

const char* FormatValue(double v, char* buf, int size) {
  // What rounds to zero is printed as +0.000: no "-0.000" for a value of -1e-7.
  std::snprintf(buf, size, "%+.3f", std::fabs(v) < 0.0005 ? 0.0 : v);
  return buf;
}

int TextWidth(const char* text, const mjrContext* con) {
  int width = 0;
  for (const char* c = text; *c; ++c) width += con->charWidth[static_cast<unsigned char>(*c)];
  return width;
}

int BigTextWidth(const char* text, const mjrContext* con) {
  int width = 0;
  for (const char* c = text; *c; ++c) width += con->charWidthBig[static_cast<unsigned char>(*c)];
  return width;
}

void DrawCaption(mjrRect box, const std::string& label, const std::string& subtitle, double t,
                 const mjrContext* con, int big_lines) {
  char time[64];
  std::snprintf(time, sizeof(time), "t = %.3f s", t);
  const char* lines[3] = {label.c_str(), subtitle.c_str(), time};
  // mjr_rectangle leaves glViewport at `box` (mjr_text places text relative to it).
  const figures::Colour& panel = figures::kPanelColour;
  mjr_rectangle(box, panel.r, panel.g, panel.b, 1);
  const float sx = 1.0f / box.width, sy = 1.0f / box.height;
  int row = 0, y = box.height - kPad;
  for (const char* line : lines) {
    if (!line[0]) continue;
    const bool big = row < big_lines;
    y -= (big ? con->charHeightBig : con->charHeight) + (row > 0 ? kLineGap : 0);
    const float grey = row == 0 ? 1.0f : kHeaderGray;  // the label stands out
    mjr_text(big ? mjFONT_BIG : mjFONT_NORMAL, line, con, sx * kPad, sy * y, grey, grey, grey);
    ++row;
  }
}

void CaptionSize(const std::string& label, const std::string& subtitle, double t_max,
                 const mjrContext* con, int* width, int* height, int big_lines) {
  char time[64];
  std::snprintf(time, sizeof(time), "t = %.3f s", t_max);
  const char* lines[3] = {label.c_str(), subtitle.c_str(), time};
  int widest = 0, row = 0;
  *height = 2 * kPad;
  for (const char* line : lines) {
    if (!line[0]) continue;
    const bool big = row < big_lines;
    widest = std::max(widest, big ? BigTextWidth(line, con) : TextWidth(line, con));
    *height += (big ? con->charHeightBig : con->charHeight) + (row > 0 ? kLineGap : 0);
    ++row;
  }
  *width = 2 * kPad + widest;
}

OverlayTable::OverlayTable(const std::vector<std::string>& columns,
                           const std::vector<Frame>& frames, const mjrContext* con)
    : columns_(columns) {
  if (columns_.empty() || frames.empty()) return;
  rows_ = static_cast<int>(frames.front().values.size() / columns_.size());
  char buf[64];
  std::snprintf(buf, sizeof(buf), "j%d", rows_);
  label_width_ = TextWidth(buf, con);
  column_width_.resize(columns_.size());
  for (size_t c = 0; c < columns_.size(); ++c)
    column_width_[c] = TextWidth(columns_[c].c_str(), con);
  for (const Frame& f : frames)
    for (size_t i = 0; i < f.values.size(); ++i) {
      const size_t c = i % columns_.size();
      column_width_[c] =
          std::max(column_width_[c], TextWidth(FormatValue(f.values[i], buf, sizeof(buf)), con));
    }
  line_ = con->charHeight + kLineGap;
  width_ = kPad + label_width_;
  for (int w : column_width_) width_ += kColumnGap + w;
  width_ += kPad;
  height_ = 2 * kPad + (rows_ + 1) * line_ - kLineGap;
}

void OverlayTable::Draw(mjrRect box, const std::vector<double>& values,
                        const mjrContext* con) const {
  if (empty()) return;
  const int width = box.width, height = box.height;
  // mjr_rectangle leaves glViewport at `box`; mjr_text then places text in coordinates relative
  // to it (0..1), so pixel positions inside the box are divided by its size.
  mjr_rectangle(box, 0, 0, 0, 0.5f);
  const float sx = 1.0f / width, sy = 1.0f / height;
  // Row r (0 = header) has its text baseline cell bottom at this height from the box bottom.
  auto row_y = [&](int r) { return height - kPad - (r + 1) * con->charHeight - r * kLineGap; };
  char buf[64];
  int x = kPad + label_width_;
  for (size_t c = 0; c < columns_.size(); ++c) {
    x += kColumnGap + column_width_[c];
    const char* header = columns_[c].c_str();
    mjr_text(mjFONT_NORMAL, header, con, sx * (x - TextWidth(header, con)), sy * row_y(0),
             kHeaderGray, kHeaderGray, kHeaderGray);
  }
  for (int r = 0; r < rows_; ++r) {
    std::snprintf(buf, sizeof(buf), "j%d", r + 1);
    mjr_text(mjFONT_NORMAL, buf, con, sx * kPad, sy * row_y(r + 1), kHeaderGray, kHeaderGray,
             kHeaderGray);
    x = kPad + label_width_;
    for (size_t c = 0; c < columns_.size(); ++c) {
      x += kColumnGap + column_width_[c];
      const size_t i = r * columns_.size() + c;
      if (i >= values.size()) break;
      FormatValue(values[i], buf, sizeof(buf));
      const bool over = static_cast<int>(c) == limit_column_ &&
                        r < static_cast<int>(limits_.size()) && std::fabs(values[i]) > limits_[r];
      const figures::Colour& red = figures::kOverLimitColour;
      mjr_text(mjFONT_NORMAL, buf, con, sx * (x - TextWidth(buf, con)), sy * row_y(r + 1),
               over ? red.r : 1, over ? red.g : 1, over ? red.b : 1);
    }
  }
}

}  // namespace armbench::video
