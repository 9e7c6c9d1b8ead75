#include "video/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "video/camera.h"
#include "video/layout.h"

namespace armbench::video {
namespace {

// At most this many frames per track are posed to find the arm's extent for the free camera.
constexpr int kFramingSamples = 64;

Bounds MotionBounds(const Track& track, const mjModel* m, mjData* d) {
  Bounds box;
  const int n = static_cast<int>(track.frames.size());
  const int samples = std::min(n, kFramingSamples);
  for (int s = 0; s < samples; ++s) {
    const int i = samples == 1 ? 0 : static_cast<int>(std::lround(s * (n - 1.0) / (samples - 1)));
    TrackView::Pose(m, d, track.frames[i].qpos.data());
    box.Add(ArmBounds(m, d));
  }
  if (!track.ghost_qpos.empty()) {
    TrackView::Pose(m, d, track.ghost_qpos.data());
    box.Add(ArmBounds(m, d));
  }
  return box;
}

}  // namespace

void CheckTracks(const std::vector<Track>& tracks) {
  ARMBENCH_DEMAND(!tracks.empty());
  for (const Track& t : tracks) {
    ARMBENCH_DEMAND(t.model != nullptr);
    ARMBENCH_DEMAND(!t.frames.empty());
    ARMBENCH_DEMAND(t.ghost_qpos.empty() || static_cast<int>(t.ghost_qpos.size()) == t.model->nq);
    const size_t values = t.frames.front().values.size();
    ARMBENCH_DEMAND(t.columns.empty() ? values == 0 : values % t.columns.size() == 0);
    for (const Frame& f : t.frames) {
      ARMBENCH_DEMAND(static_cast<int>(f.qpos.size()) == t.model->nq);
      ARMBENCH_DEMAND(f.values.size() == values);
    }
  }
}

FrameRenderer::FrameRenderer(const std::vector<Track>& tracks, const ClipOptions& options,
                             RenderQuality quality)
    : width_(options.width), height_(options.height) {
  CheckTracks(tracks);
  limits_ = gl_.QueryLimits();
  if (width_ > limits_.max_width || height_ > limits_.max_height)
    throw InputError("expected a size of at most " + limits_.Describe() + ", got " +
                     std::to_string(width_) + "x" + std::to_string(height_));

  // One render context per distinct model (an mjrContext holds one model's assets).
  const int fontscale = FontScaleForHeight(height_);
  for (const Track& t : tracks) {
    int c = 0;
    while (c < static_cast<int>(contexts_.size()) && contexts_[c]->source() != t.model) ++c;
    if (c == static_cast<int>(contexts_.size()))
      contexts_.push_back(
          std::make_unique<ModelRenderContext>(t.model, width_, height_, fontscale, quality));
    context_of_track_.push_back(c);
  }

  viewports_ = TileViewports(static_cast<int>(tracks.size()), width_, height_);

  // The free camera frames the union of all tracks' motion, so side-by-side views match.
  Bounds all;
  if (options.camera.empty()) {
    for (size_t i = 0; i < tracks.size(); ++i) {
      const mjModel* m = contexts_[context_of_track_[i]]->model();
      MjDataPtr d(mj_makeData(m));
      ARMBENCH_DEMAND(d != nullptr);
      all.Add(MotionBounds(tracks[i], m, d.get()));
    }
  }
  size_t largest_viewport = 0;
  for (size_t i = 0; i < tracks.size(); ++i) {
    const ModelRenderContext* context = contexts_[context_of_track_[i]].get();
    const mjrRect& vp = viewports_[i];
    const mjvCamera camera = options.camera.empty()
                                 ? FramingCamera(all, context->model()->vis.global.fovy,
                                                 static_cast<double>(vp.width) / vp.height)
                                 : NamedCamera(context->model(), options.camera);
    views_.push_back(std::make_unique<TrackView>(tracks[i], context, camera));
    clip_frames_ = std::max(clip_frames_, views_.back()->frame_count());
    largest_viewport = std::max(largest_viewport, static_cast<size_t>(vp.width) * vp.height * 3);
  }
  frame_of_track_.assign(tracks.size(), 0);
  if (contexts_.size() > 1) scratch_.resize(largest_viewport);
}

FrameRenderer::~FrameRenderer() {
  views_.clear();
  contexts_.clear();  // free the mjrContexts while the GL context still exists
}

void FrameRenderer::Render() {
  for (size_t c = 0; c < contexts_.size(); ++c) {
    contexts_[c]->Select();
    for (size_t i = 0; i < views_.size(); ++i)
      if (context_of_track_[i] == static_cast<int>(c))
        views_[i]->Draw(frame_of_track_[i], viewports_[i]);
  }
}

void FrameRenderer::ReadPixels(unsigned char* rgb) {
  if (contexts_.size() == 1) {
    mjr_readPixels(rgb, nullptr, mjrRect{0, 0, width_, height_}, contexts_[0]->con());
    return;
  }
  // Each context drew its tracks into its own framebuffer: read each viewport from the
  // framebuffer that holds it and place its rows (bottom-up, like the full frame).
  for (size_t i = 0; i < views_.size(); ++i) {
    const mjrRect& vp = viewports_[i];
    mjr_readPixels(scratch_.data(), nullptr, vp, contexts_[context_of_track_[i]]->con());
    const size_t row = static_cast<size_t>(vp.width) * 3;
    for (int y = 0; y < vp.height; ++y)
      std::memcpy(rgb + (static_cast<size_t>(vp.bottom + y) * width_ + vp.left) * 3,
                  scratch_.data() + y * row, row);
  }
}

void FrameRenderer::RenderOnly(int k) {
  for (size_t i = 0; i < views_.size(); ++i)
    frame_of_track_[i] = std::min(k, views_[i]->frame_count() - 1);
  Render();
}

void FrameRenderer::RenderClipFrame(int k, unsigned char* rgb) {
  RenderOnly(k);
  ReadPixels(rgb);
}

void FrameRenderer::RenderNearest(double t, unsigned char* rgb) {
  for (size_t i = 0; i < views_.size(); ++i) {
    const std::vector<Frame>& frames = views_[i]->track().frames;
    // Frames are in time order: the nearest is next to the first frame at or after t.
    auto it = std::lower_bound(frames.begin(), frames.end(), t,
                               [](const Frame& f, double time) { return f.t < time; });
    int k = static_cast<int>(it - frames.begin());
    if (k == static_cast<int>(frames.size()) || (k > 0 && t - frames[k - 1].t <= frames[k].t - t))
      --k;
    frame_of_track_[i] = k;
  }
  Render();
  ReadPixels(rgb);
}

}  // namespace armbench::video
