// SPDX-License-Identifier: MIT
#include "cli/video_plan.h"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "model/arm_model.h"
#include "runner/batch.h"
#include "video/mp4_encoder.h"

namespace armbench {
namespace fs = std::filesystem;
namespace {

void CheckWritable(const std::string& path, const std::string& flag) {
  fs::path p = fs::absolute(path);
  std::error_code ec;
  if (!fs::is_directory(p.parent_path(), ec) || access(p.parent_path().c_str(), W_OK) != 0)
    throw InputError(flag + " " + path + ": cannot write: directory '" + p.parent_path().string() +
                     "' does not exist or is not writable");
  const fs::file_status st = fs::symlink_status(p, ec);
  if (fs::is_directory(st)) throw InputError(flag + " " + path + ": cannot write: is a directory");
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw InputError(flag + " " + path + ": cannot write: exists and is not a regular file");
}

// The whole of `text` as a number, or false.
template <typename T>
bool ParseWhole(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  auto r = std::from_chars(text.data(), end, value);
  return r.ec == std::errc() && r.ptr == end;
}

void ParseSize(const std::string& text, video::ClipOptions& o) {
  const size_t x = text.find('x');
  int w = 0, h = 0;
  if (x == std::string::npos || !ParseWhole(text.substr(0, x), w) ||
      !ParseWhole(text.substr(x + 1), h) || w <= 0 || h <= 0)
    throw InputError("--size " + text +
                     ": expected WIDTHxHEIGHT like 640x480, positive integers up to 16384");
  o.width = w;
  o.height = h;
}

double ParseFps(const std::string& text) {
  double fps = 0;
  if (!ParseWhole(text, fps) || !std::isfinite(fps) || fps <= 0)
    throw InputError("--fps " + text + ": expected a number of frames per simulated second > 0");
  return fps;
}

}  // namespace

VideoPlan PlanVideo(const RunArgs& a, const std::vector<const Scenario*>& scenarios) {
  VideoPlan plan;
  plan.wanted = !a.video.empty() || !a.frame.empty();
  if (!plan.wanted && !a.strip.empty())
    throw InputError("--strip " + a.strip + ": draws into a clip: needs --video or --frame");
  if (!plan.wanted) return plan;
  const Scenario& s = *scenarios.front();
  video::ClipOptions& o = plan.options;
  o.fps = a.fps.empty() ? s.video.fps : ParseFps(a.fps);
  o.width = s.video.width;
  o.height = s.video.height;
  o.camera = a.camera.empty() ? s.video.camera : a.camera;
  if (!a.size.empty()) ParseSize(a.size, o);
  o.progress = !a.quiet && isatty(STDERR_FILENO);
  if (a.strip == "error")
    o.strip = video::StripKind::kError;
  else if (a.strip == "torque")
    o.strip = video::StripKind::kTorque;
  else if (!a.strip.empty())
    throw InputError("--strip " + a.strip + ": expected error or torque");
  if (!std::isnan(a.from)) o.t_from = a.from;
  if (!std::isnan(a.to)) o.t_to = a.to;
  if (!(o.t_from >= 0) || !(o.t_to > o.t_from))
    throw InputError("--from/--to: expected 0 <= from < to in seconds of simulated time");
  // Sizes, fps and the GL limit now (the camera needs the models: RunOne checks it).
  plan.origins = {a.size.empty() ? s.file + ": video.size" : "--size " + a.size,
                  a.fps.empty() ? s.file + ": video.fps" : "--fps " + a.fps,
                  a.camera.empty() ? s.file + ": video.camera" : "--camera " + a.camera};
  video::ValidateClipOptions(o, {}, plan.origins);
  if (!a.video.empty()) {
    if (video::ContainerForPath(a.video).empty())
      throw InputError("--video " + a.video +
                       ": expected a file name ending in .mp4, .mkv or .mov (the container)");
    CheckWritable(a.video, "--video");
  }
  if (!a.frame.empty()) {
    if (!ParseWhole(a.frame[0], plan.still_t) || !std::isfinite(plan.still_t) || plan.still_t < 0)
      throw InputError("--frame " + a.frame[0] + ": expected a time T >= 0 in seconds");
    for (const Scenario* sc : scenarios)
      for (const ChildSpec& c : ExpandChildren(*sc)) {
        const double duration = c.label.empty() ? sc->duration : ChildScenario(*sc, c).duration;
        if (plan.still_t > duration) {
          char buf[96];
          std::snprintf(buf, sizeof(buf), "%g s", duration);
          throw InputError("--frame " + a.frame[0] + ": expected a time within the run, at most " +
                           buf + " (duration of " + sc->file +
                           (c.label.empty() ? "" : " " + c.label) + ")");
        }
      }
    plan.still_path = a.frame[1];
    CheckWritable(plan.still_path, "--frame");
  }
  return plan;
}

void ValidateScenarioVideo(const Scenario& s) {
  video::ClipOptions o;
  o.fps = s.video.fps;
  o.width = s.video.width;
  o.height = s.video.height;
  o.camera = s.video.camera;
  video::ValidateClipOptions(o, {s.models->Get(s.model, s.file + ": model").get()},
                             {s.file + ": video.size", s.file + ": video.fps",
                              s.file + ": video.camera"});
}

}  // namespace armbench
