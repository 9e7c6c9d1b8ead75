// SPDX-License-Identifier: MIT
// Everything needed to draw one track into its viewport: its own mjData (posed with
// mj_kinematics, never mj_forward, so rendering cannot touch the run), an optional ghost
// mjData at Track::ghost_qpos, the abstract scene, options, camera and overlay table.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/arm_model.h"
#include "video/clip.h"
#include "video/overlay.h"
#include "video/plot_strip.h"
#include "video/render_context.h"
#include "video/tile_layout.h"

namespace armbench::video {

// Ghost look: one flat colour (figures::kGhostColour) at this opacity.
constexpr float kGhostAlpha = 0.55f;
constexpr float kGhostEmission = 0.35f;
// A plot strip squeezed by a small tile keeps at least this height [px]: below it mjr_figure
// leaves no room for the plot under its title (measured: 48 px draws a flat line).
constexpr int kMinStripHeight = 60;

class TrackView {
 public:
  // `track` and `context` must outlive the view; context->source() == track.model.
  TrackView(const Track& track, const ModelRenderContext* context, const mjvCamera& camera);
  ~TrackView();
  TrackView(const TrackView&) = delete;
  TrackView& operator=(const TrackView&) = delete;

  const Track& track() const { return track_; }
  int frame_count() const { return static_cast<int>(track_.frames.size()); }
  // Renders frame `index` into `viewport` of the context's offscreen buffer, which must be
  // selected: the 3D scene (arm, ghost) in SceneRect(viewport) and, when overlays are on, the
  // caption and table in the panel under it, so they never cover the arm. No allocation.
  void Draw(int index, mjrRect viewport);
  // The arm alone (no floor, ghost or overlays), each geom in a flat non-black colour on black,
  // for tests that measure where the arm is.
  void DrawArmMask(int index, mjrRect viewport);
  // Where the ghost is visible (not behind the arm or the floor): non-black on black in
  // SceneRect(viewport) of `into`'s offscreen buffer (selected; a context of the same model),
  // for the ghost's outline. Draws nothing but black without a ghost.
  void DrawGhostMask(int index, mjrRect viewport, const ModelRenderContext& into);
  bool has_ghost() const { return ghost_ != nullptr; }
  // Whether the ghost's mask of frame `index` may differ from the last one DrawGhostMask drew:
  // the arm (which hides the ghost) or the camera moved by more than a small fraction of a
  // pixel. A settled arm keeps its mask, and the clip skips the mask pass. No allocation.
  bool GhostMaskStale(int index) const;
  // Where the scene, strip, panel, caption and table go in a viewport (LayOutTile with this
  // track's caption and table in the context's font). The same with overlays off (the panel is
  // left empty), so the scene is the same either way.
  TileLayout Layout(mjrRect viewport) const;
  // The part of a viewport the 3D scene gets (Layout(viewport).scene).
  mjrRect SceneRect(mjrRect viewport) const { return Layout(viewport).scene; }
  void set_camera(const mjvCamera& camera) {
    camera_ = camera;
    cameras_.clear();
  }
  // One camera per frame of the track (a camera following the arm), size frame_count().
  void set_cameras(std::vector<mjvCamera> per_frame);
  void set_overlays(bool on) { overlays_ = on; }
  // Lays the tile out with this panel placement only (nullopt: the best for this tile alone).
  void set_placement(std::optional<PanelPlacement> only) { placement_ = only; }
  // A plot strip of frames [first, last] between the scene and the panel (kNone: none).
  void set_strip(StripKind kind, int first, int last);

  // Poses d at qpos: mj_kinematics, mj_comPos (for camera/light targets), mj_camlight.
  static void Pose(const mjModel* m, mjData* d, const double* qpos);

 private:
  // Poses the arm at frame `index` (clamped), takes its camera, and builds scene_: the arm, and
  // from ghost_first_ on, the ghost's geoms. Returns the frame.
  const Frame& BuildScene(int index);

  const Track& track_;
  const ModelRenderContext* context_;
  MjDataPtr data_;
  MjDataPtr ghost_;                // null when the track has no ghost
  int ghost_first_ = 0;            // scene_.geoms[ghost_first_, ngeom) are the ghost's
  std::vector<double> mask_qpos_;  // the arm's pose and camera of the last ghost mask
  mjvCamera mask_camera_{};
  bool mask_drawn_ = false;
  mjvOption option_;
  mjvCamera camera_;                // the camera of the frame being drawn
  std::vector<mjvCamera> cameras_;  // per frame; empty: camera_ throughout
  mjvScene scene_;
  std::string subtitle_;  // the caption's second line: Track::subtitle unless the label has it
  OverlayTable table_;
  TextBox caption_;  // [px]
  // The caption with its first 1 or all 3 lines in the big font, where that costs the scene
  // nothing (a side panel whose table is wider than the caption, e.g. one ER3 tile).
  TextBox caption_big_label_, caption_all_big_;
  std::unique_ptr<PlotStrip> strip_;  // null: no strip
  bool overlays_ = true;
  std::optional<PanelPlacement> placement_;
  int over_limit_column_ = -1;  // table column whose |value| > limit turns red (-1: none)
};

}  // namespace armbench::video
