#include "video/track_view.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "figures/palette.h"

namespace armbench::video {
namespace {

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
  table_.set_limits(track.limit_column, track.limits);
  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, SceneCapacity(m));
  double t_max = 0;
  for (const Frame& f : track.frames) t_max = std::max(t_max, std::fabs(f.t));
  CaptionSize(track.label, track.subtitle, t_max, context->con(), &caption_width_,
              &caption_height_);
}

TrackView::~TrackView() { mjv_freeScene(&scene_); }

namespace {
constexpr int kPanelPad = 5;  // [px]
}  // namespace

// The overlay panel's height: caption and table side by side when the viewport is wide enough,
// else stacked (as PlaceTable places them).
mjrRect TrackView::SceneRect(mjrRect vp) const {
  const int table_h = table_.empty() ? 0 : table_.height();
  const bool side = table_.empty() || caption_width_ + table_.width() + 3 * kPanelPad <= vp.width;
  const int panel =
      (side ? std::max(caption_height_, table_h) : caption_height_ + kPanelPad + table_h) +
      2 * kPanelPad;
  const int h = std::max(vp.height / 3, vp.height - panel);  // the scene keeps >= 1/3 of the tile
  return mjrRect{vp.left, vp.bottom + vp.height - h, vp.width, h};
}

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
      rgba[0] = figures::kGhostColour.r;  // one flat colour unlike any link's
      rgba[1] = figures::kGhostColour.g;
      rgba[2] = figures::kGhostColour.b;
      rgba[3] = kGhostAlpha;
    }
  }
  const mjrContext* con = context_->con();
  const mjrRect scene = SceneRect(viewport);
  mjr_render(scene, &scene_, con);
  if (overlays_) {
    const mjrRect panel{viewport.left, viewport.bottom, viewport.width,
                        viewport.height - scene.height};
    mjr_rectangle(panel, figures::kPanelColour.r, figures::kPanelColour.g, figures::kPanelColour.b,
                  1);
    DrawCaption(panel, track_.label, track_.subtitle, frame.t, con);
    if (!table_.empty())
      table_.Draw(
          PlaceTable(panel, caption_width_, caption_height_, table_.width(), table_.height()),
          frame.values, con);
  }
  if (viewport.left > 0)  // separator from the viewport on the left
    mjr_rectangle(mjrRect{viewport.left, viewport.bottom, 2, viewport.height}, 0.05f, 0.05f, 0.05f,
                  1);
}

}  // namespace armbench::video
