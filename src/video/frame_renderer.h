// SPDX-License-Identifier: MIT
// Renders whole clip frames: every track in its own viewport, overlays included, read back as
// RGB. Owns the OSMesa context, one ModelRenderContext per distinct model, and one TrackView
// per track. All calls must come from the thread that constructed it (the GL context is
// current there).
#pragma once

#include <memory>
#include <vector>

#include "video/clip.h"
#include "video/follow_camera.h"
#include "video/gl_context.h"
#include "video/render_context.h"
#include "video/track_view.h"

namespace armbench::video {

class FrameRenderer {
 public:
  // tracks must outlive the renderer and be valid (CheckTracks). Throws armbench::InputError
  // if the size is above the GL limits, std::runtime_error if GL fails.
  FrameRenderer(const std::vector<Track>& tracks, const ClipOptions& options,
                RenderQuality quality);
  ~FrameRenderer();

  int width() const { return width_; }
  int height() const { return height_; }
  // Frames in the clip: the longest track's; shorter tracks hold their last frame.
  int clip_frames() const { return clip_frames_; }
  const GlLimits& limits() const { return limits_; }
  size_t frame_bytes() const { return static_cast<size_t>(width_) * height_ * 3; }

  // Renders clip frame k (track i shows its frame min(k, n_i - 1)) and reads it back into rgb
  // (frame_bytes(), RGB24, rows bottom-up as OpenGL returns them). No allocation.
  void RenderClipFrame(int k, unsigned char* rgb);
  // Same for the frame of each track nearest to simulated time t.
  void RenderNearest(double t, unsigned char* rgb);
  // Which pixels of clip frame k show an arm (1) or not (0), rows bottom-up: the arms alone
  // in every tile, no floor, ghost or overlays. For tests and diagnostics (allocates).
  std::vector<unsigned char> ArmMask(int k);
  // Viewport of track i and the part of it the 3D scene gets (the rest is its panel).
  const mjrRect& viewport(int i) const { return viewports_[i]; }
  mjrRect scene_rect(int i) const { return views_[i]->SceneRect(viewports_[i]); }
  // Where track i's scene, strip, panel, caption and table go (in the font chosen for the clip).
  TileLayout layout(int i) const { return views_[i]->Layout(viewports_[i]); }
  // The following cameras of track i's frames inside --from/--to and the limits they keep
  // (FollowCameras; no cameras with a named MJCF camera).
  const FollowPath& follow_path(int i) const { return paths_[i]; }
  // Renders only (no readback), for benchmarks; then ReadPixels reads it back.
  void RenderOnly(int k);
  void ReadPixels(unsigned char* rgb);

 private:
  // Makes the track views with their fonts at this mjtFontScale, laid out alike
  // (UniformPlacement); whether every tile shows its text whole and keeps its scene most of the
  // tile, and the smallest scene's square side [px].
  bool MakeViews(const std::vector<Track>& tracks, const ClipOptions& options, int fontscale,
                 int* smallest_square);
  // The steps of the constructor, in order.
  void CreateContexts(const std::vector<Track>& tracks, int fontscale, RenderQuality quality);
  void SelectFrames(const std::vector<Track>& tracks, const ClipOptions& options);
  void ChooseFontScale(const std::vector<Track>& tracks, const ClipOptions& options, int fontscale);
  void PlaceCameras(const std::vector<Track>& tracks, const ClipOptions& options);
  void Render();  // draws frame_of_track_ (the ghosts' masks first, then the frame)
  // Reads the frame as the contexts' buffers hold it (contexts_ or mask_contexts_).
  void ReadRaw(const std::vector<std::unique_ptr<ModelRenderContext>>& from, unsigned char* rgb);
  void PaintBackground(unsigned char* rgb) const;
  // Darkens the rim of each ghost's visible part (ghost_mask_) in the read-back frame.
  void OutlineGhosts(unsigned char* rgb) const;

  int width_, height_, clip_frames_ = 0;
  OsMesaContext gl_;
  GlLimits limits_;
  std::vector<std::unique_ptr<ModelRenderContext>> contexts_;
  std::vector<std::unique_ptr<TrackView>> views_;  // views_[i] draws tracks[i]
  std::vector<int> context_of_track_;
  std::vector<mjrRect> viewports_;
  std::vector<FollowPath> paths_;
  std::vector<int> frame_of_track_;
  std::vector<int> first_frame_, frame_count_;  // per track, the frames inside --from/--to
  bool full_frame_tiled_ = true;
  std::vector<unsigned char> scratch_;  // one viewport, when several contexts share a frame
  bool any_ghost_ = false;
  // With ghosts, mask_contexts_[c] holds the masks of contexts_[c]'s tracks: a buffer of its
  // own, so the software rasterizer draws the masks while the frame is set up, and both are
  // read back once it is drawn (one wait per frame, not two).
  std::vector<std::unique_ptr<ModelRenderContext>> mask_contexts_;
  bool mask_drawn_ = false;                // the last Render drew masks, not read back yet
  std::vector<unsigned char> ghost_mask_;  // RGB, rows bottom-up: non-black where a ghost shows
};

// Programming-error checks on the recorded tracks (ARMBENCH_DEMAND): at least one track, each
// with a model, at least one frame, qpos of size nq, values of size rows x columns.
void CheckTracks(const std::vector<Track>& tracks);

}  // namespace armbench::video
