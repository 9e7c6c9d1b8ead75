// SPDX-License-Identifier: MIT
#include "video/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "figures/palette.h"
#include "video/camera.h"
#include "video/follow_camera.h"
#include "video/layout.h"

namespace armbench::video {
namespace {

// Width [px] of the ghost's outline.
constexpr int kGhostOutlineWidth = 2;
// A font is small enough when the text leaves the scene (and strip) this share of the tile.
constexpr double kRoomySceneShare = 0.7;
// Pixels an arm's silhouette may fall short of the balls that outline it (rasterization).
constexpr int kArmShareMarginPx = 2;
// The largest font a clip's panel may get (mjtFontScale).
constexpr int kLargestFontScale = mjFONTSCALE_300;

// The fraction of the scene's height an arm must span to cover a third of its tile's height
// (with kArmShareMarginPx for the rasterized silhouette against the balls' outline).
double ArmShareOfScene(const mjrRect& tile, const mjrRect& scene) {
  return ((tile.height + 2) / 3 + kArmShareMarginPx) / static_cast<double>(scene.height);
}

// The cameras of frames [first, last] of a track following its arm (FollowCameras: its own
// motion and ghost, never another tile's), and for the frames outside that range (a --frame
// beyond --from/--to) the camera of the nearest one inside: one camera per frame of the track.
std::vector<mjvCamera> TrackCameras(const Track& track, int first, int last, const mjModel* m,
                                    double aspect, double min_fraction, FollowPath* path) {
  MjDataPtr d(mj_makeData(m));
  ARMBENCH_DEMAND(d != nullptr);
  std::vector<std::vector<Sphere>> frames;
  std::vector<double> times;
  for (int i = first; i <= last; ++i) {
    TrackView::Pose(m, d.get(), track.frames[i].qpos.data());
    AddArmSpheres(m, d.get(), &frames.emplace_back());
    times.push_back(track.frames[i].t);
  }
  std::vector<Sphere> ghost;
  if (!track.ghost_qpos.empty()) {
    TrackView::Pose(m, d.get(), track.ghost_qpos.data());
    AddArmSpheres(m, d.get(), &ghost);
  }
  *path = FollowCameras(frames, times, ghost, m->vis.global.fovy, aspect, min_fraction);
  std::vector<mjvCamera> cameras;
  for (int i = 0; i < static_cast<int>(track.frames.size()); ++i)
    cameras.push_back(path->cameras[std::clamp(i, first, last) - first]);
  return cameras;
}

// One free camera for every tile (--camera shared): from the default view direction, the
// closest camera that frames every arm in every frame of every track (and their ghosts) in the
// narrowest of the tiles' scenes, so one scale and one view hold across the tiles.
mjvCamera SharedCamera(const std::vector<Track>& tracks, const std::vector<const mjModel*>& models,
                       const std::vector<int>& first, const std::vector<int>& count,
                       double aspect) {
  std::vector<Sphere> balls;
  for (size_t i = 0; i < tracks.size(); ++i) {
    MjDataPtr d(mj_makeData(models[i]));
    ARMBENCH_DEMAND(d != nullptr);
    for (int f = first[i]; f < first[i] + count[i]; ++f) {
      TrackView::Pose(models[i], d.get(), tracks[i].frames[f].qpos.data());
      AddArmSpheres(models[i], d.get(), &balls);
    }
    if (!tracks[i].ghost_qpos.empty()) {
      TrackView::Pose(models[i], d.get(), tracks[i].ghost_qpos.data());
      AddArmSpheres(models[i], d.get(), &balls);
    }
  }
  return FramingCamera(balls, models[0]->vis.global.fovy, aspect);
}

// One panel placement for every tile of a clip (five 426x360 tiles mixed side and under
// panels by a few pixels of caption width): of the placements some tile would pick for itself
// and in which every tile shows its text whole, the one whose smallest scene square is the
// largest. Returns that placement, or nullopt when the tiles agree already or none fits all.
std::optional<PanelPlacement> UniformPlacement(const std::vector<std::unique_ptr<TrackView>>& views,
                                               const std::vector<mjrRect>& viewports) {
  std::vector<PanelPlacement> own;
  for (size_t i = 0; i < views.size(); ++i) own.push_back(views[i]->Layout(viewports[i]).placement);
  if (std::all_of(own.begin(), own.end(), [&](PanelPlacement p) { return p == own.front(); }))
    return std::nullopt;
  std::optional<PanelPlacement> best;
  int best_square = -1;
  for (const PanelPlacement p : own) {
    int smallest = 1 << 30;
    bool fits = true;
    for (size_t i = 0; i < views.size(); ++i) {
      views[i]->set_placement(p);
      const TileLayout l = views[i]->Layout(viewports[i]);
      fits = fits && l.complete() && l.placement == p;
      smallest = std::min(smallest, std::min(l.scene.width, l.scene.height));
      views[i]->set_placement(std::nullopt);
    }
    if (fits && smallest > best_square) {
      best = p;
      best_square = smallest;
    }
  }
  return best;
}

}  // namespace

bool FrameRenderer::MakeViews(const std::vector<Track>& tracks, const ClipOptions& options,
                              int fontscale, int* smallest_square) {
  for (auto& c : contexts_) c->SetFontScale(fontscale);
  views_.clear();
  for (size_t i = 0; i < tracks.size(); ++i) {
    views_.push_back(
        std::make_unique<TrackView>(tracks[i], contexts_[context_of_track_[i]].get(), mjvCamera{}));
    views_.back()->set_overlays(options.overlays);
    views_.back()->set_strip(options.strip, first_frame_[i], first_frame_[i] + frame_count_[i] - 1);
  }
  const std::optional<PanelPlacement> placement = UniformPlacement(views_, viewports_);
  bool roomy = true;
  *smallest_square = 1 << 30;
  for (size_t i = 0; i < views_.size(); ++i) {
    views_[i]->set_placement(placement);
    const TileLayout l = views_[i]->Layout(viewports_[i]);
    roomy = roomy && l.complete() &&
            l.scene.height + l.strip.height >= kRoomySceneShare * viewports_[i].height;
    *smallest_square = std::min(*smallest_square, std::min(l.scene.width, l.scene.height));
  }
  return roomy;
}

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
  const int fontscale = FontScaleForHeight(height_);
  viewports_ = TileViewports(static_cast<int>(tracks.size()), width_, height_);
  CreateContexts(tracks, fontscale, quality);
  SelectFrames(tracks, options);
  ChooseFontScale(tracks, options, fontscale);
  PlaceCameras(tracks, options);
  frame_of_track_.assign(tracks.size(), 0);
  long covered = 0;
  for (const mjrRect& r : viewports_) covered += static_cast<long>(r.width) * r.height;
  full_frame_tiled_ = covered == static_cast<long>(width_) * height_;
  for (const auto& v : views_) any_ghost_ = any_ghost_ || v->has_ghost();
  if (any_ghost_) {
    ghost_mask_.resize(frame_bytes());
    for (const auto& c : contexts_)  // the masks draw no text nor shadows
      mask_contexts_.push_back(std::make_unique<ModelRenderContext>(
          c->source(), width_, height_, mjFONTSCALE_50, quality, kUnusedShadowSize,
          /*draws_shadows=*/false));
  }
}

// One render context per distinct model (an mjrContext holds one model's assets).
void FrameRenderer::CreateContexts(const std::vector<Track>& tracks, int fontscale,
                                   RenderQuality quality) {
  int tile_side = 0;  // the shadow map follows the largest tile (FastShadowSize)
  for (const mjrRect& r : viewports_) tile_side = std::max({tile_side, r.width, r.height});
  for (const Track& t : tracks) {
    int c = 0;
    while (c < static_cast<int>(contexts_.size()) && contexts_[c]->source() != t.model) ++c;
    if (c == static_cast<int>(contexts_.size()))
      contexts_.push_back(std::make_unique<ModelRenderContext>(
          t.model, width_, height_, fontscale, quality, FastShadowSize(tile_side)));
    context_of_track_.push_back(c);
  }
}

// --from/--to: the frames of each track inside [t_from, t_to].
void FrameRenderer::SelectFrames(const std::vector<Track>& tracks, const ClipOptions& options) {
  for (const Track& t : tracks) {
    const std::vector<Frame>& f = t.frames;
    int first = 0, last = static_cast<int>(f.size()) - 1;
    while (first < static_cast<int>(f.size()) && f[first].t < options.t_from - 1e-9) ++first;
    while (last >= first && f[last].t > options.t_to + 1e-9) --last;
    if (first > last)
      throw InputError("--from/--to: no recorded frame between the two times (the run lasts " +
                       std::to_string(f.back().t) + " s)");
    first_frame_.push_back(first);
    frame_count_.push_back(last - first + 1);
    clip_frames_ = std::max(clip_frames_, last - first + 1);
  }
}

// The largest font (from the frame's height down) whose caption and table fit every tile whole
// and leave its scene most of the tile (five tiles at 640x480 or 640x360 get the smallest).
// Then a larger one where it costs the scene nothing: a panel with room to spare (one ER3
// tile's side panel) gets text that reads from the back of a room.
void FrameRenderer::ChooseFontScale(const std::vector<Track>& tracks, const ClipOptions& options,
                                    int fontscale) {
  int chosen = 0, square = 0;
  for (int scale = fontscale; scale > 0 && !chosen; scale = SmallerFontScale(scale))
    if (MakeViews(tracks, options, scale, &square)) chosen = scale;
  if (chosen) {
    bool larger = false;
    for (int scale = kLargestFontScale; scale > chosen && !larger;
         scale = SmallerFontScale(scale)) {
      int s = 0;
      larger = MakeViews(tracks, options, scale, &s) && s >= square;
    }
    if (!larger) MakeViews(tracks, options, chosen, &square);
  }
}

// The free cameras of each tile follow that tile's own arm (and keep its ghost in view), so
// every arm fills its tile: a static arm is not shrunk by another tile's sweep, nor a settled
// arm by its own first swing.
void FrameRenderer::PlaceCameras(const std::vector<Track>& tracks, const ClipOptions& options) {
  size_t largest_viewport = 0;
  paths_.resize(tracks.size());
  mjvCamera shared{};
  if (options.camera == kSharedCamera && !tracks.empty()) {
    std::vector<const mjModel*> models;
    double aspect = 1e300;
    for (size_t i = 0; i < tracks.size(); ++i) {
      models.push_back(contexts_[context_of_track_[i]]->model());
      const mjrRect scene = views_[i]->SceneRect(viewports_[i]);
      aspect = std::min(aspect, static_cast<double>(scene.width) / scene.height);
    }
    shared = SharedCamera(tracks, models, first_frame_, frame_count_, aspect);
  }
  for (size_t i = 0; i < tracks.size(); ++i) {
    const ModelRenderContext* context = contexts_[context_of_track_[i]].get();
    const mjrRect& vp = viewports_[i];
    const mjrRect scene = views_[i]->SceneRect(vp);  // the camera frames the 3D part
    const int first = first_frame_[i], last = first + frame_count_[i] - 1;
    if (options.camera == kSharedCamera) {
      views_[i]->set_camera(shared);
    } else if (options.camera.empty()) {
      views_[i]->set_cameras(TrackCameras(tracks[i], first, last, context->model(),
                                          static_cast<double>(scene.width) / scene.height,
                                          ArmShareOfScene(vp, scene), &paths_[i]));
    } else {
      views_[i]->set_camera(NamedCamera(context->model(), options.camera));
    }
    largest_viewport = std::max(largest_viewport, static_cast<size_t>(vp.width) * vp.height * 3);
  }
  if (contexts_.size() > 1) scratch_.resize(largest_viewport);
}

FrameRenderer::~FrameRenderer() {
  views_.clear();
  mask_contexts_.clear();
  contexts_.clear();  // free the mjrContexts while the GL context still exists
}

void FrameRenderer::Render() {
  bool stale = false;  // a mask pass only when some ghost's mask may have changed
  for (size_t i = 0; i < views_.size() && any_ghost_ && !stale; ++i)
    stale = views_[i]->has_ghost() && views_[i]->GhostMaskStale(frame_of_track_[i]);
  if (stale) {  // the ghosts' masks, read back with the frame (ReadPixels)
    for (size_t c = 0; c < mask_contexts_.size(); ++c) {
      mask_contexts_[c]->Select();
      if (!full_frame_tiled_) mjr_rectangle(mjrRect{0, 0, width_, height_}, 0, 0, 0, 1);
      for (size_t i = 0; i < views_.size(); ++i)
        if (context_of_track_[i] == static_cast<int>(c))
          views_[i]->DrawGhostMask(frame_of_track_[i], viewports_[i], *mask_contexts_[c]);
    }
  }
  mask_drawn_ = mask_drawn_ || stale;
  // Whatever no viewport covers (beside a centred last row) is cleared to black here and
  // painted with the background on readback.
  if (!full_frame_tiled_)
    for (const auto& c : contexts_) {
      c->Select();
      mjr_rectangle(mjrRect{0, 0, width_, height_}, 0, 0, 0, 1);
    }
  for (size_t c = 0; c < contexts_.size(); ++c) {
    contexts_[c]->Select();
    for (size_t i = 0; i < views_.size(); ++i)
      if (context_of_track_[i] == static_cast<int>(c))
        views_[i]->Draw(frame_of_track_[i], viewports_[i]);
  }
}

// MuJoCo clears the 3D view to black where no geom is (the models have no skybox): those
// pixels, exactly (0, 0, 0) (lit geometry, shadows and the overlay panel never are), get a
// vertical grey-blue gradient that the dark links and the floor stand out against.
void FrameRenderer::PaintBackground(unsigned char* rgb) const {
  const figures::Colour& c = figures::kClipBackground;
  for (int y = 0; y < height_; ++y) {  // rows bottom-up
    const float lift = 0.75f + 0.45f * static_cast<float>(y) / height_;
    const unsigned char r = static_cast<unsigned char>(std::min(255.0f, 255 * c.r * lift));
    const unsigned char g = static_cast<unsigned char>(std::min(255.0f, 255 * c.g * lift));
    const unsigned char b = static_cast<unsigned char>(std::min(255.0f, 255 * c.b * lift));
    unsigned char* p = rgb + static_cast<size_t>(y) * width_ * 3;
    for (int x = 0; x < width_; ++x, p += 3)
      if ((p[0] | p[1] | p[2]) == 0) {
        p[0] = r;
        p[1] = g;
        p[2] = b;
      }
  }
}

void FrameRenderer::ReadPixels(unsigned char* rgb) {
  ReadRaw(contexts_, rgb);
  if (mask_drawn_) ReadRaw(mask_contexts_, ghost_mask_.data());
  mask_drawn_ = false;
  PaintBackground(rgb);
  if (any_ghost_) OutlineGhosts(rgb);
}

// A ghost pixel within kGhostOutlineWidth pixels (along a row or a column) of a pixel where no
// ghost shows is on its rim: painted in the outline colour. The rim lies inside the ghost's
// visible part, so the outline never covers the arm or widens the ghost.
void FrameRenderer::OutlineGhosts(unsigned char* rgb) const {
  const figures::Colour& c = figures::kGhostOutlineColour;
  const unsigned char r = static_cast<unsigned char>(255 * c.r),
                      g = static_cast<unsigned char>(255 * c.g),
                      b = static_cast<unsigned char>(255 * c.b);
  const auto ghost = [&](int x, int y) {
    const unsigned char* p = &ghost_mask_[(static_cast<size_t>(y) * width_ + x) * 3];
    return (p[0] | p[1] | p[2]) != 0;
  };
  for (size_t i = 0; i < views_.size(); ++i) {
    if (!views_[i]->has_ghost()) continue;
    const mjrRect s = views_[i]->SceneRect(viewports_[i]);
    const int x1 = s.left + s.width - 1, y1 = s.bottom + s.height - 1;
    for (int y = s.bottom; y <= y1; ++y)
      for (int x = s.left; x <= x1; ++x) {
        if (!ghost(x, y)) continue;
        bool rim = false;
        for (int d = 1; d <= kGhostOutlineWidth && !rim; ++d)
          rim = x - d < s.left || x + d > x1 || y - d < s.bottom || y + d > y1 ||
                !ghost(x - d, y) || !ghost(x + d, y) || !ghost(x, y - d) || !ghost(x, y + d);
        if (!rim) continue;
        unsigned char* p = rgb + (static_cast<size_t>(y) * width_ + x) * 3;
        p[0] = r;
        p[1] = g;
        p[2] = b;
      }
  }
}

void FrameRenderer::ReadRaw(const std::vector<std::unique_ptr<ModelRenderContext>>& from,
                            unsigned char* rgb) {
  if (from.size() == 1) {
    from[0]->Select();
    mjr_readPixels(rgb, nullptr, mjrRect{0, 0, width_, height_}, from[0]->con());
    return;
  }
  // Each context drew its tracks into its own framebuffer: read each viewport from the
  // framebuffer that holds it and place its rows (bottom-up, like the full frame).
  if (!full_frame_tiled_) std::memset(rgb, 0, frame_bytes());  // gaps: background on readback
  for (size_t i = 0; i < views_.size(); ++i) {
    const mjrRect& vp = viewports_[i];
    ModelRenderContext& context = *from[context_of_track_[i]];
    context.Select();
    mjr_readPixels(scratch_.data(), nullptr, vp, context.con());
    const size_t row = static_cast<size_t>(vp.width) * 3;
    for (int y = 0; y < vp.height; ++y)
      std::memcpy(rgb + (static_cast<size_t>(vp.bottom + y) * width_ + vp.left) * 3,
                  scratch_.data() + y * row, row);
  }
}

void FrameRenderer::RenderOnly(int k) {
  for (size_t i = 0; i < views_.size(); ++i)
    frame_of_track_[i] = first_frame_[i] + std::min(k, frame_count_[i] - 1);
  Render();
}

std::vector<unsigned char> FrameRenderer::ArmMask(int k) {
  for (size_t i = 0; i < views_.size(); ++i)
    frame_of_track_[i] = first_frame_[i] + std::min(k, frame_count_[i] - 1);
  for (size_t c = 0; c < contexts_.size(); ++c) {
    contexts_[c]->Select();
    for (size_t i = 0; i < views_.size(); ++i)
      if (context_of_track_[i] == static_cast<int>(c))
        views_[i]->DrawArmMask(frame_of_track_[i], viewports_[i]);
  }
  std::vector<unsigned char> rgb(frame_bytes());
  ReadRaw(contexts_, rgb.data());
  std::vector<unsigned char> mask(static_cast<size_t>(width_) * height_);
  for (size_t p = 0; p < mask.size(); ++p)
    mask[p] = (rgb[3 * p] | rgb[3 * p + 1] | rgb[3 * p + 2]) != 0;
  return mask;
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
