// SPDX-License-Identifier: MIT
#include "runner/progress.h"

#include <unistd.h>

#include <cstdio>

namespace armbench {

namespace {

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

Progress::Progress(std::string what, size_t total, bool enabled)
    : what_(std::move(what)),
      total_(total),
      enabled_(enabled && total > 0),
      tty_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void Progress::Done() {
  const size_t done = done_.fetch_add(1) + 1;
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const double since = Seconds(now - last_print_);
  const size_t decile = done * 10 / total_;
  const bool due = tty_ ? since >= 0.25 || done == total_
                        : decile > last_decile_ || since >= 30 || done == total_;
  if (!due) return;
  last_decile_ = decile;
  last_print_ = now;
  Print(done, done == total_);
}

void Progress::Note(const std::string& line) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (line_open_) std::fputs("\r\033[K", stderr);
  std::fprintf(stderr, "%s\n", line.c_str());
  line_open_ = false;
}

void Progress::Finish() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (line_open_) std::fputc('\n', stderr);
  line_open_ = false;
}

void Progress::Print(size_t done, bool final) {
  const double elapsed = Seconds(std::chrono::steady_clock::now() - start_);
  char line[256];
  int len = std::snprintf(line, sizeof(line), "armbench: %s: %zu/%zu runs (%zu%%), %.1f s",
                          what_.c_str(), done, total_, done * 100 / total_, elapsed);
  if (!final && done > 0 && len > 0 && static_cast<size_t>(len) < sizeof(line))
    std::snprintf(line + len, sizeof(line) - len, ", ETA %.0f s",
                  elapsed / static_cast<double>(done) * static_cast<double>(total_ - done));
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s", line);
    line_open_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

}  // namespace armbench
