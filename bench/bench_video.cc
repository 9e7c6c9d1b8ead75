// SPDX-License-Identifier: MIT
// Headless clip throughput at 640x480 on the ER3: render only, render + readback, encode only
// and the whole WriteClip pipeline (render thread + encoder thread), as frames per second of
// wall-clock time ("fps" counters; llvmpipe and libx264 use several threads, so real time is
// what matters), and as CPU milliseconds per frame over every thread ("cpu_ms/frame", steadier
// on a loaded machine). Tracks carry a ghost target (one more render pass for its outline)
// unless an argument says otherwise.
#include <benchmark/benchmark.h>
#include "build_info.h"

#include <sys/resource.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "model/arm_model.h"
#include "video/clip.h"
#include "video/frame_renderer.h"
#include "video/mp4_encoder.h"

namespace armbench::video {
namespace {

constexpr int kWidth = 640, kHeight = 480;
constexpr double kFps = 30;

const mjModel* Er3() {
  static MjModelPtr model =
      LoadMjcf(std::string(ARMBENCH_SOURCE_DIR) + "/models/er3.xml", "bench_video");
  return model.get();
}

// `frames` frames of every joint swinging, with a two-column overlay table, its torque limits
// and a ghost target, like the recording of a setpoint run (the default clip of a controller
// run; an observer run has no ghost, one render pass less).
Track SwingTrack(int frames, const std::string& label, double phase = 0, bool ghost = true) {
  const mjModel* m = Er3();
  Track track;
  track.model = m;
  track.label = label;
  track.subtitle = "controller bench";
  track.columns = {"e [rad]", "tau [N m]"};
  track.limit_column = 1;
  track.limits.assign(m->nq, 10.0);
  if (ghost) track.ghost_qpos.assign(m->nq, 0.5);
  for (int k = 0; k < frames; ++k) {
    Frame f;
    f.t = k / kFps;
    for (int i = 0; i < m->nq; ++i) {
      const double q = 0.8 * std::sin(2 * M_PI * 0.4 * f.t + i + phase);
      f.qpos.push_back(q);
      f.values.insert(f.values.end(), {0.01 * q, 20 * q});
    }
    track.frames.push_back(f);
  }
  return track;
}

ClipOptions Options() {
  ClipOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.fps = kFps;
  return options;
}

std::string TempPath(const char* name) {
  return "/tmp/armbench_bench_video_" + std::to_string(getpid()) + "_" + name;
}

void SetFps(benchmark::State& state, int64_t frames) {
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}

// CPU time of the whole process, every thread (llvmpipe's and libx264's included) [ms].
double ProcessCpuMs() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return 1e3 * (u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-3 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// CPU per frame over every thread: on a shared machine it moves much less with the load than
// the wall-clock fps (which is what a user waits for on a quiet one).
void SetCpuPerFrame(benchmark::State& state, double start_ms, int64_t frames) {
  state.counters["cpu_ms/frame"] = (ProcessCpuMs() - start_ms) / std::max<int64_t>(frames, 1);
}

void BM_RenderOnly(benchmark::State& state) {
  const std::vector<Track> tracks = {SwingTrack(90, "render")};
  FrameRenderer renderer(tracks, Options(), RenderQuality::kFast);
  int64_t frames = 0;
  for (auto _ : state) {
    renderer.RenderOnly(static_cast<int>(frames % 90));
    mjr_finish();  // wait for the GL to finish the frame
    ++frames;
  }
  SetFps(state, frames);
}

// state.range(0): 1 with the ghost (and its outline: a mask pass), 0 without.
void BM_RenderReadback(benchmark::State& state) {
  const std::vector<Track> tracks = {SwingTrack(90, "readback", 0, state.range(0) != 0)};
  FrameRenderer renderer(tracks, Options(), RenderQuality::kFast);
  std::vector<unsigned char> rgb(renderer.frame_bytes());
  int64_t frames = 0;
  const double cpu = ProcessCpuMs();
  for (auto _ : state) {
    renderer.RenderClipFrame(static_cast<int>(frames % 90), rgb.data());
    benchmark::DoNotOptimize(rgb.data());
    ++frames;
  }
  SetFps(state, frames);
  SetCpuPerFrame(state, cpu, frames);
}

// RGB -> yuv420p conversion and libx264 encoding of pre-rendered frames, into a temporary MP4.
void BM_EncodeOnly(benchmark::State& state) {
  constexpr int kDistinct = 30;
  const std::vector<Track> tracks = {SwingTrack(kDistinct, "encode")};
  std::vector<std::vector<unsigned char>> rendered;
  {
    FrameRenderer renderer(tracks, Options(), RenderQuality::kFast);
    for (int k = 0; k < kDistinct; ++k) {
      rendered.emplace_back(renderer.frame_bytes());
      renderer.RenderClipFrame(k, rendered.back().data());
    }
  }
  const std::string path = TempPath("encode.mp4");
  int64_t frames = 0;
  const double cpu = ProcessCpuMs();
  {
    Mp4Encoder encoder(path, kWidth, kHeight, kFps);
    for (auto _ : state) {
      encoder.Encode(rendered[frames % kDistinct].data(), /*bottom_up=*/true);
      ++frames;
    }
    encoder.Finish();  // the encoder's look-ahead frames: small next to hundreds of frames
    state.SetLabel(encoder.encoder_name());
  }
  std::remove(path.c_str());
  SetFps(state, frames);
  SetCpuPerFrame(state, cpu, frames);
}

// The whole WriteClip (set-up, render thread + encoder thread, MP4 trailer, rename) of a clip
// of state.range(0) frames with state.range(1) tracks side by side, with ghosts if
// state.range(2): /1/0 is the observer study's clip (ER3, no ghost), /1/1 the ER3 with a ghost
// and its outline, heavier than any shipped setpoint clip (those are of the 3-DOF arm), /5/1
// five tiles with ghosts, the layout of a five-controller comparison (arm3_all).
void BM_WriteClip(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  std::vector<Track> tracks;
  for (int i = 0; i < state.range(1); ++i)
    tracks.push_back(SwingTrack(frames, "track " + std::to_string(i), i, state.range(2) != 0));
  const std::string path = TempPath("clip.mp4");
  int64_t total = 0;
  const double cpu = ProcessCpuMs();
  for (auto _ : state) {
    WriteClip(tracks, Options(), path);
    total += frames;
  }
  std::remove(path.c_str());
  SetFps(state, total);
  SetCpuPerFrame(state, cpu, total);
}

BENCHMARK(BM_RenderOnly)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_RenderReadback)
    ->Arg(0)
    ->Arg(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2);
BENCHMARK(BM_EncodeOnly)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_WriteClip)
    ->Args({150, 1, 0})
    ->Args({150, 1, 1})
    ->Args({150, 2, 1})
    ->Args({150, 5, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace armbench::video

BENCHMARK_MAIN();
