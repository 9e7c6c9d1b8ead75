// Headless clip throughput at 640x480 on the ER3: render only, render + readback, encode only
// and the whole WriteClip pipeline (render thread + encoder thread), as frames per second of
// wall-clock time ("fps" counters; llvmpipe and libx264 use several threads, so real time is
// what matters).
#include <benchmark/benchmark.h>
#include "build_info.h"

#include <unistd.h>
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

// `frames` frames of every joint swinging, with a two-column overlay table, like a run's
// recording.
Track SwingTrack(int frames, const std::string& label, double phase = 0) {
  const mjModel* m = Er3();
  Track track;
  track.model = m;
  track.label = label;
  track.subtitle = "controller bench";
  track.columns = {"e [rad]", "tau [N m]"};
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

void BM_RenderReadback(benchmark::State& state) {
  const std::vector<Track> tracks = {SwingTrack(90, "readback")};
  FrameRenderer renderer(tracks, Options(), RenderQuality::kFast);
  std::vector<unsigned char> rgb(renderer.frame_bytes());
  int64_t frames = 0;
  for (auto _ : state) {
    renderer.RenderClipFrame(static_cast<int>(frames % 90), rgb.data());
    benchmark::DoNotOptimize(rgb.data());
    ++frames;
  }
  SetFps(state, frames);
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
}

// The whole WriteClip (set-up, render thread + encoder thread, MP4 trailer, rename) of a clip
// of state.range(0) frames with state.range(1) tracks side by side.
void BM_WriteClip(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  std::vector<Track> tracks;
  for (int i = 0; i < state.range(1); ++i)
    tracks.push_back(SwingTrack(frames, "track " + std::to_string(i), i));
  const std::string path = TempPath("clip.mp4");
  int64_t total = 0;
  for (auto _ : state) {
    WriteClip(tracks, Options(), path);
    total += frames;
  }
  std::remove(path.c_str());
  SetFps(state, total);
}

BENCHMARK(BM_RenderOnly)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_RenderReadback)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_EncodeOnly)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_WriteClip)
    ->Args({150, 1})
    ->Args({150, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace armbench::video

BENCHMARK_MAIN();
