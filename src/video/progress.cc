// SPDX-License-Identifier: MIT
#include "video/progress.h"

#include <algorithm>
#include <cmath>

namespace armbench::video {

ProgressBar::ProgressBar(std::string what, int total, bool enabled, std::FILE* out)
    : what_(std::move(what)),
      total_(total),
      enabled_(enabled),
      out_(out),
      start_(Clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  if (drawn_ && !finished_) std::fputc('\n', out_);
}

std::string ProgressBar::Line(const std::string& what, int done, int total, double elapsed) {
  constexpr int kWidth = 20;
  const double fraction = total > 0 ? std::clamp(static_cast<double>(done) / total, 0.0, 1.0) : 1;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
  const double rate = elapsed > 0 ? done / elapsed : 0;
  char tail[128];
  if (done > 0 && done < total && rate > 0) {
    const int eta = static_cast<int>(std::ceil((total - done) / rate));
    std::snprintf(tail, sizeof(tail), "%3d%%  %d/%d frames  %.1f fps  ETA %d:%02d",
                  static_cast<int>(100 * fraction), done, total, rate, eta / 60, eta % 60);
  } else {
    std::snprintf(tail, sizeof(tail), "%3d%%  %d/%d frames  %.1f fps  %.1f s",
                  static_cast<int>(100 * fraction), done, total, rate, elapsed);
  }
  return what + " [" + bar + "] " + tail;
}

void ProgressBar::Draw(int done) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  // Trailing spaces wipe a longer previous line.
  std::fprintf(out_, "\r%s   ", Line(what_, done, total_, elapsed).c_str());
  std::fflush(out_);
  drawn_ = true;
}

void ProgressBar::Update(int done) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (std::chrono::duration<double>(now - last_draw_).count() < kRedrawInterval && drawn_) return;
  last_draw_ = now;
  Draw(done);
}

void ProgressBar::Finish() {
  if (!enabled_ || finished_) return;
  Draw(total_);
  std::fputc('\n', out_);
  finished_ = true;
}

}  // namespace armbench::video
