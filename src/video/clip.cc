// SPDX-License-Identifier: MIT
// WriteClip / WriteStill: validation, atomic output, and the two-thread render -> encode
// pipeline (the render thread owns the GL context; the encoder thread converts and encodes).
#include "video/clip.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <thread>

#include "core/error.h"
#include "core/atomic_output.h"
#include "video/camera.h"
#include "video/frame_queue.h"
#include "video/frame_renderer.h"
#include "video/gl_context.h"
#include "video/mp4_encoder.h"
#include "video/png_writer.h"
#include "video/progress.h"

namespace armbench::video {
namespace {

// Frames rendered ahead of the encoder: enough to absorb jitter, little memory (~1 MB each).
constexpr int kQueuedFrames = 3;
// One frame per 1 ms simulation step at most (armbench's timestep).
constexpr double kMaxFps = 1000;
// At least one frame per 100 simulated seconds (time base 1/fps stays representable).
constexpr double kMinFps = 0.01;
// 8K UHD. The software renderer needs several bytes per pixel in several buffers: 8192x8192
// took 5.8 GB and 166 s for one still here, and 16384x16384 cannot make its framebuffer.
constexpr long kMaxPixels = 7680L * 4320L;

std::string SizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

std::vector<const mjModel*> ModelsOf(const std::vector<Track>& tracks) {
  std::vector<const mjModel*> models;
  for (const Track& t : tracks) models.push_back(t.model);
  return models;
}

const char* ModelName(const mjModel* m) { return m->names; }  // names[0] is the model name

// Renders every clip frame on this thread and encodes on a second one, so the two overlap.
void RenderAndEncode(FrameRenderer& renderer, Mp4Encoder& encoder, ProgressBar& progress) {
  FrameQueue queue(kQueuedFrames, renderer.frame_bytes());
  std::exception_ptr encoder_error;
  std::atomic<int> encoded{0};
  std::thread encoder_thread([&] {
    try {
      while (unsigned char* rgb = queue.PopFull()) {
        encoder.Encode(rgb, /*bottom_up=*/true);
        queue.ReleaseEmpty(rgb);
        ++encoded;
      }
    } catch (...) {
      encoder_error = std::current_exception();
      queue.Abort();
    }
  });
  try {
    for (int k = 0; k < renderer.clip_frames(); ++k) {
      unsigned char* rgb = queue.AcquireEmpty();
      if (!rgb) break;  // the encoder failed; its error is rethrown below
      renderer.RenderClipFrame(k, rgb);
      queue.PushFull(rgb);
      progress.Update(encoded);
    }
    queue.Close();
  } catch (...) {
    queue.Abort();
    encoder_thread.join();
    throw;
  }
  encoder_thread.join();
  if (encoder_error) std::rethrow_exception(encoder_error);
}

// The writers name the temporary; the user wants to hear about the file they asked for.
[[noreturn]] void RethrowNamingOutput(const WriteFailed& e, const AtomicOutput& output) {
  std::string what = e.what();
  for (size_t p; (p = what.find(output.temp_path())) != std::string::npos;)
    what.replace(p, output.temp_path().size(), output.path());
  throw WriteFailed(what);
}

}  // namespace

void ValidateClipOptions(const ClipOptions& options, const std::vector<const mjModel*>& models,
                         const ClipOrigins& origins) {
  const auto prefix = [](const std::string& o) { return o.empty() ? o : o + ": "; };
  std::string at = prefix(origins.size);
  const std::string size = SizeText(options.width, options.height);
  if (options.width <= 0 || options.height <= 0)
    throw InputError(at + "expected a positive width and height, got " + size);
  if (options.width % 2 != 0 || options.height % 2 != 0)
    throw InputError(at + "expected even width and height (H.264 yuv420p), got " + size);
  at = prefix(origins.fps);
  if (!(options.fps >= kMinFps) || !std::isfinite(options.fps) || options.fps > kMaxFps) {
    char fps[64];
    std::snprintf(fps, sizeof(fps), "%g", options.fps);
    throw InputError(
        at + "expected a frame rate in [0.01, 1000] frames per simulated second, got " + fps);
  }
  at = prefix(origins.size);
  if (static_cast<long>(options.width) * options.height > kMaxPixels)
    throw InputError(at + "expected at most 7680x4320 = 33177600 pixels, got " + size);
  const GlLimits& limits = MachineGlLimits();
  if (options.width > limits.max_width || options.height > limits.max_height)
    throw InputError(at + "expected a size of at most " + limits.Describe() + ", got " + size);
  at = prefix(origins.camera);
  if (!options.camera.empty() && options.camera != kSharedCamera) {
    for (const mjModel* m : models) {
      if (!m || mj_name2id(m, mjOBJ_CAMERA, options.camera.c_str()) >= 0) continue;
      const std::string names = CameraNames(m);
      throw InputError(at + "camera '" + options.camera + "' not found in model '" + ModelName(m) +
                       "'; " +
                       (names.empty() ? std::string("the model has no cameras (omit the camera "
                                                    "for the default free camera)")
                                      : "valid cameras: " + names));
    }
  }
}

void ValidateClipOptions(const ClipOptions& options, const std::vector<const mjModel*>& models,
                         const std::string& origin) {
  ValidateClipOptions(options, models, ClipOrigins{origin, origin, origin});
}

void WriteClip(const std::vector<Track>& tracks, const ClipOptions& options,
               const std::string& path) {
  CheckTracks(tracks);
  ValidateClipOptions(options, ModelsOf(tracks), "");
  AtomicOutput output(path);  // fails now, before rendering, if the path is unwritable
  FrameRenderer renderer(tracks, options, RenderQuality::kFast);
  ProgressBar progress(path, renderer.clip_frames(), options.progress);
  try {
    Mp4Encoder encoder(output.temp_path(), options.width, options.height, options.fps);
    RenderAndEncode(renderer, encoder, progress);
    encoder.Finish();
  } catch (const WriteFailed& e) {
    RethrowNamingOutput(e, output);
  }
  output.Commit();
  progress.Finish();
}

void WriteStill(const std::vector<Track>& tracks, const ClipOptions& options, double t,
                const std::string& path) {
  CheckTracks(tracks);
  ValidateClipOptions(options, ModelsOf(tracks), "");
  AtomicOutput output(path);
  FrameRenderer renderer(tracks, options, RenderQuality::kModel);
  std::vector<unsigned char> rgb(renderer.frame_bytes());
  renderer.RenderNearest(t, rgb.data());
  try {
    WritePng(output.temp_path(), options.width, options.height, rgb.data(), /*bottom_up=*/true);
  } catch (const WriteFailed& e) {
    RethrowNamingOutput(e, output);
  }
  output.Commit();
}

}  // namespace armbench::video
