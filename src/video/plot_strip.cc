// SPDX-License-Identifier: MIT
#include "video/plot_strip.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "figures/palette.h"

namespace armbench::video {
namespace {

void SetRgb(float* rgb, const figures::Colour& c, float lighten = 0) {
  rgb[0] = c.r + (1 - c.r) * lighten;
  rgb[1] = c.g + (1 - c.g) * lighten;
  rgb[2] = c.b + (1 - c.b) * lighten;
}

// The id after the last space: "controller sofpd_s" -> "sofpd_s" (the palette's key).
std::string LastWord(const std::string& s) {
  const size_t space = s.rfind(' ');
  return space == std::string::npos ? s : s.substr(space + 1);
}

// What a strip draws from a track: per joint (a controller run, or torques) or per observer.
struct StripLines {
  int joints = 0;
  bool controller = false;  // the track is a controller run's (columns "e ...")
  int tau_col = 0;
  bool per_limit = false;  // torques shown as a fraction of each joint's limit
  int n_lines = 0;
};

StripLines LinesOf(const Track& track, StripKind kind, int first) {
  StripLines s;
  const size_t cols = track.columns.size();
  s.joints = static_cast<int>(track.frames[first].values.size() / cols);
  s.controller = track.columns[0].rfind("e ", 0) == 0;
  s.tau_col = s.controller ? track.limit_column : 0;
  s.per_limit = s.controller && s.tau_col >= 0 && static_cast<int>(track.limits.size()) >= s.joints;
  // Controller runs and torque strips: one line per joint; observer errors: one per observer.
  const int lines =
      s.controller || kind == StripKind::kTorque ? s.joints : static_cast<int>(cols) - 1;
  s.n_lines = std::min(lines, mjMAXLINE - 2);  // two left for the limit lines
  return s;
}

// Fills the figure's lines from frames [first, last] (at most mjMAXLINEPNT points each) and
// colours them; returns the largest |value| drawn.
double FillLines(mjvFigure& f, const Track& track, StripKind kind, int first, int last,
                 const StripLines& s) {
  const size_t cols = track.columns.size();
  const int n = last - first + 1, stride = (n + mjMAXLINEPNT - 1) / mjMAXLINEPNT;
  double peak = 0;
  for (int l = 0; l < s.n_lines; ++l) {
    int p = 0;
    for (int k = first; k <= last; k += stride, ++p) {
      const Frame& fr = track.frames[k];
      const double* v = fr.values.data();
      double y = 0;
      if (s.controller && kind == StripKind::kError) {
        y = v[l * cols + 0];
      } else if (kind == StripKind::kTorque) {
        y = v[l * cols + (s.controller ? std::max(s.tau_col, 0) : 0)];
        if (s.per_limit && track.limits[l] > 0) y /= track.limits[l];
      } else {  // observer estimation error, RMS over the joints
        for (int j = 0; j < s.joints; ++j) {
          const double e = v[j * cols + 1 + l] - v[j * cols];
          y += e * e;
        }
        y = std::sqrt(y / s.joints);
      }
      f.linedata[l][2 * p] = static_cast<float>(fr.t);
      f.linedata[l][2 * p + 1] = static_cast<float>(y);
      peak = std::max(peak, std::fabs(y));
    }
    f.linepnt[l] = p;
    if (s.controller)
      SetRgb(f.linergb[l], figures::ColourOf(LastWord(track.subtitle)),
             s.joints > 1 ? 0.55f * l / (s.joints - 1) : 0);
    else if (kind == StripKind::kTorque)
      SetRgb(f.linergb[l], figures::JointColour(l + 1));
    else
      SetRgb(f.linergb[l], figures::ColourOf(track.columns[1 + l]));
  }
  return peak;
}

// tau_max: the lines a joint's torque crosses when it exceeds its limit (at +-1, normalised).
void AddLimitLines(mjvFigure& f, int n_lines, double t0, double t1) {
  for (int s = 0; s < 2; ++s) {
    float* d = f.linedata[n_lines + s];
    d[0] = static_cast<float>(t0);
    d[2] = static_cast<float>(t1);
    d[1] = d[3] = s ? -1.0f : 1.0f;
    f.linepnt[n_lines + s] = 2;
    SetRgb(f.linergb[n_lines + s], figures::kOverLimitColour);
  }
}

// Ranges, grid, colours of the panel and the strip's title.
void StyleStrip(mjvFigure& f, double t0, double t1, double peak, bool signed_values,
                bool normalised, const char* title) {
  f.range[0][0] = static_cast<float>(t0);
  f.range[0][1] = static_cast<float>(t1);
  f.range[1][0] = signed_values ? static_cast<float>(-1.1 * peak) : 0.0f;
  f.range[1][1] = static_cast<float>(1.1 * peak);
  f.flg_extend = 0;
  f.flg_legend = 0;
  f.flg_ticklabel[0] = 0;  // the caption shows the time
  f.flg_ticklabel[1] = 1;
  f.flg_selection = 1;
  f.gridsize[0] = 5;
  f.gridsize[1] = signed_values ? 3 : 2;
  f.linewidth = 1.5f;
  SetRgb(f.gridrgb, figures::kBoundColour);
  const figures::Colour& panel = figures::kPanelColour;
  f.figurergba[0] = panel.r;
  f.figurergba[1] = panel.g;
  f.figurergba[2] = panel.b;
  f.figurergba[3] = 1;
  f.panergba[0] = panel.r * 0.6f;
  f.panergba[1] = panel.g * 0.6f;
  f.panergba[2] = panel.b * 0.6f;
  f.panergba[3] = 1;
  f.textrgb[0] = f.textrgb[1] = f.textrgb[2] = 0.8f;
  std::snprintf(f.yformat, sizeof(f.yformat), "%s", normalised ? "%.1f" : "%.2g");
  std::snprintf(f.minwidth, sizeof(f.minwidth), "%s", "-0.00");
  std::snprintf(f.title, sizeof(f.title), "%s", title);
}

}  // namespace

PlotStrip::PlotStrip(const Track& track, StripKind kind, int first, int last)
    : figure_(std::make_unique<mjvFigure>()) {
  mjvFigure& f = *figure_;
  mjv_defaultFigure(&f);
  ARMBENCH_DEMAND(!track.columns.empty() && first <= last);
  const StripLines s = LinesOf(track, kind, first);
  double peak = FillLines(f, track, kind, first, last, s);
  const double t0 = track.frames[first].t, t1 = std::max(track.frames[last].t, t0 + 1e-3);
  const bool normalised = kind == StripKind::kTorque && s.per_limit;
  if (normalised) {
    AddLimitLines(f, s.n_lines, t0, t1);
    peak = std::max(peak, 1.0);
  }
  if (!(peak > 0)) peak = 1;
  const char* title = s.controller
                          ? (kind == StripKind::kError ? "e [rad]"
                             : normalised              ? "tau / tau_max"
                                                       : "tau [N m]")
                          : (kind == StripKind::kError ? "rms(tau_hat - tau) [N m]" : "tau [N m]");
  StyleStrip(f, t0, t1, peak, s.controller || kind == StripKind::kTorque, normalised, title);
}

void PlotStrip::Draw(mjrRect box, double t, const mjrContext* con) {
  figure_->selection = static_cast<float>(t);
  mjr_figure(box, figure_.get(), con);
}

int StripHeight(int tile_height) { return std::clamp(tile_height / 4, 48, 200); }

}  // namespace armbench::video
