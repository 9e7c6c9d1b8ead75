// Everything needed to draw one track into its viewport: its own mjData (posed with
// mj_kinematics, never mj_forward, so rendering cannot touch the run), an optional ghost
// mjData at Track::ghost_qpos, the abstract scene, options, camera and overlay table.
#pragma once

#include <mujoco/mujoco.h>

#include "model/arm_model.h"
#include "video/clip.h"
#include "video/overlay.h"
#include "video/render_context.h"

namespace armbench::video {

// Ghost look: the real geom colour halfway to a pale blue, at this opacity.
constexpr float kGhostAlpha = 0.3f;

class TrackView {
 public:
  // `track` and `context` must outlive the view; context->source() == track.model.
  TrackView(const Track& track, const ModelRenderContext* context, const mjvCamera& camera);
  ~TrackView();
  TrackView(const TrackView&) = delete;
  TrackView& operator=(const TrackView&) = delete;

  const Track& track() const { return track_; }
  int frame_count() const { return static_cast<int>(track_.frames.size()); }
  // Renders frame `index` (3D scene, ghost, caption, table) into `viewport` of the context's
  // offscreen buffer, which must be selected. No allocation.
  void Draw(int index, mjrRect viewport);

  // Poses d at qpos: mj_kinematics, mj_comPos (for camera/light targets), mj_camlight.
  static void Pose(const mjModel* m, mjData* d, const double* qpos);

 private:
  const Track& track_;
  const ModelRenderContext* context_;
  MjDataPtr data_;
  MjDataPtr ghost_;  // null when the track has no ghost
  mjvOption option_;
  mjvCamera camera_;
  mjvScene scene_;
  OverlayTable table_;
  int caption_width_ = 0, caption_height_ = 0;  // [px], for placing the table beside it
};

}  // namespace armbench::video
