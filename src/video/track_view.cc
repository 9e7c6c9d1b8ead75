#include "video/track_view.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace armbench::video {
namespace {

constexpr float kGhostTint[3] = {0.55f, 0.8f, 1.0f};

// Room for the arm, its ghost and decorations (sites, lights are separate).
int SceneCapacity(const mjModel* m) { return 2 * (m->ngeom + m->nsite) + 200; }

}  // namespace

TrackView::TrackView(const Track& track, const ModelRenderContext* context, const mjvCamera& camera)
    : track_(track),
      context_(context),
      data_(mj_makeData(context->model())),
      camera_(camera),
      table_(track.columns, track.frames, context->con()) {
  const mjModel* m = context->model();
  ARMBENCH_DEMAND(data_ != nullptr);
  if (!track.ghost_qpos.empty()) {
    ARMBENCH_DEMAND(static_cast<int>(track.ghost_qpos.size()) == m->nq);
    ghost_.reset(mj_makeData(m));
    ARMBENCH_DEMAND(ghost_ != nullptr);
    Pose(m, ghost_.get(), track.ghost_qpos.data());
  }
  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, SceneCapacity(m));
  double t_max = 0;
  for (const Frame& f : track.frames) t_max = std::max(t_max, std::fabs(f.t));
  CaptionSize(track.label, track.subtitle, t_max, context->con(), &caption_width_,
              &caption_height_);
}

TrackView::~TrackView() { mjv_freeScene(&scene_); }

void TrackView::Pose(const mjModel* m, mjData* d, const double* qpos) {
  mju_copy(d->qpos, qpos, m->nq);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);
}

void TrackView::Draw(int index, mjrRect viewport) {
  const mjModel* m = context_->model();
  const Frame& frame = track_.frames[std::clamp(index, 0, frame_count() - 1)];
  Pose(m, data_.get(), frame.qpos.data());
  data_->time = frame.t;
  mjv_updateScene(m, data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (ghost_) {
    // Only the moving bodies: the static world (floor, base) is already in the scene.
    const int first = scene_.ngeom;
    mjv_addGeoms(m, ghost_.get(), &option_, nullptr, mjCAT_DYNAMIC, &scene_);
    for (int g = first; g < scene_.ngeom; ++g) {
      float* rgba = scene_.geoms[g].rgba;
      for (int i = 0; i < 3; ++i) rgba[i] = 0.5f * (rgba[i] + kGhostTint[i]);
      rgba[3] = kGhostAlpha;
    }
  }
  const mjrContext* con = context_->con();
  mjr_render(viewport, &scene_, con);
  DrawCaption(viewport, track_.label, track_.subtitle, frame.t, con);
  if (!table_.empty())
    table_.Draw(
        PlaceTable(viewport, caption_width_, caption_height_, table_.width(), table_.height()),
        frame.values, con);
  if (viewport.left > 0)  // separator from the viewport on the left
    mjr_rectangle(mjrRect{viewport.left, viewport.bottom, 2, viewport.height}, 0.05f, 0.05f, 0.05f,
                  1);
}

}  // namespace armbench::video
