// SPDX-License-Identifier: MIT
// One-line progress bar with ETA on stderr, redrawn in place ('\r') a few times per second.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace armbench::video {

class ProgressBar {
 public:
  // Disabled bars print nothing. `what` is shown before the bar (e.g. the output path).
  ProgressBar(std::string what, int total, bool enabled, std::FILE* out = stderr);
  ~ProgressBar();  // ends the line if something was drawn
  // `done` of `total` finished; redraws at most every kRedrawInterval, and at the end.
  void Update(int done);
  // Draws the final state and ends the line.
  void Finish();

  // The line for `done` of `total` after `elapsed` seconds, e.g.
  // "clip.mp4 [##########..........]  50%  30/60 frames  31.2 fps  ETA 0:01".
  static std::string Line(const std::string& what, int done, int total, double elapsed);

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr double kRedrawInterval = 0.25;  // [s]
  void Draw(int done);

  std::string what_;
  int total_;
  bool enabled_;
  std::FILE* out_;
  Clock::time_point start_, last_draw_;
  bool drawn_ = false, finished_ = false;
};

}  // namespace armbench::video
