// SPDX-License-Identifier: MIT
#include "video/track_view.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "figures/palette.h"

namespace armbench::video {
namespace {

// Room for the arm, its ghost and decorations (sites, lights are separate).
int SceneCapacity(const mjModel* m) { return 2 * (m->ngeom + m->nsite) + 200; }

// The subtitle says what the label does not: "controller sofpd_s" under "arm3_all / sofpd_s"
// repeats the variant's name, and costs the 3D view a line of the tile.
std::string CaptionSubtitle(const std::string& label, const std::string& subtitle) {
  const size_t space = subtitle.rfind(' ');
  const std::string last = space == std::string::npos ? subtitle : subtitle.substr(space + 1);
  const bool repeats =
      !last.empty() && label.size() >= last.size() &&
      label.compare(label.size() - last.size(), last.size(), last) == 0 &&
      (label.size() == last.size() || label[label.size() - last.size() - 1] == ' ');
  return repeats ? std::string() : subtitle;
}

// A ghost geom that occupies the same space as the arm's own (a link column the ghost only
// turns about its axis): drawing both flickers (z-fighting), and the arm is already there.
bool CoincidesWithArm(const mjModel* m, const mjvGeom& ghost, const mjData* d) {
  if (ghost.objtype != mjOBJ_GEOM || ghost.objid < 0 || ghost.objid >= m->ngeom) return false;
  const int type = m->geom_type[ghost.objid];
  if (type != mjGEOM_CYLINDER && type != mjGEOM_CAPSULE && type != mjGEOM_SPHERE) return false;
  const double* pos = d->geom_xpos + 3 * ghost.objid;
  const double* mat = d->geom_xmat + 9 * ghost.objid;
  double offset = 0, axis = 0;  // distance of the centres, cosine between the z axes
  for (int i = 0; i < 3; ++i) {
    offset += (pos[i] - ghost.pos[i]) * (pos[i] - ghost.pos[i]);
    axis += mat[3 * i + 2] * ghost.mat[3 * i + 2];
  }
  return offset < 1e-6 && (type == mjGEOM_SPHERE || std::fabs(axis) > 1 - 1e-6);
}

}  // namespace

TrackView::TrackView(const Track& track, const ModelRenderContext* context, const mjvCamera& camera)
    : track_(track),
      context_(context),
      data_(mj_makeData(context->model())),
      camera_(camera),
      subtitle_(CaptionSubtitle(track.label, track.subtitle)),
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
  CaptionSize(track.label, subtitle_, t_max, context->con(), &caption_.width, &caption_.height);
  CaptionSize(track.label, subtitle_, t_max, context->con(), &caption_big_label_.width,
              &caption_big_label_.height, 1);
  CaptionSize(track.label, subtitle_, t_max, context->con(), &caption_all_big_.width,
              &caption_all_big_.height, 3);
}

TrackView::~TrackView() { mjv_freeScene(&scene_); }

TileLayout TrackView::Layout(mjrRect vp) const {
  const TextBox table = table_.empty() ? TextBox{} : TextBox{table_.width(), table_.height()};
  // A strip squeezed by a small tile keeps at least kMinStripHeight.
  const int strip_max = strip_ ? std::max(kMinStripHeight, StripHeight(vp.height)) : 0;
  const int strip_min = strip_ ? kMinStripHeight : 0;
  const TileLayout normal = LayOutTile(vp, caption_, table, strip_min, strip_max, placement_);
  // A bigger caption where the layout keeps its placement and its scene to the pixel.
  const auto same = [&](const TileLayout& l) {
    return l.placement == normal.placement && l.complete() && l.scene.left == normal.scene.left &&
           l.scene.bottom == normal.scene.bottom && l.scene.width == normal.scene.width &&
           l.scene.height == normal.scene.height && l.strip.height == normal.strip.height;
  };
  if (normal.complete()) {
    const int lines[2] = {3, 1};
    const TextBox* boxes[2] = {&caption_all_big_, &caption_big_label_};
    for (int k = 0; k < 2; ++k) {
      TileLayout big = LayOutTile(vp, *boxes[k], table, strip_min, strip_max, placement_);
      if (!same(big)) continue;
      big.big_lines = lines[k];
      return big;
    }
  }
  return normal;
}

void TrackView::set_strip(StripKind kind, int first, int last) {
  strip_.reset();
  if (kind != StripKind::kNone && !track_.columns.empty())
    strip_ = std::make_unique<PlotStrip>(track_, kind, first, last);
}

void TrackView::set_cameras(std::vector<mjvCamera> per_frame) {
  ARMBENCH_DEMAND(static_cast<int>(per_frame.size()) == frame_count());
  cameras_ = std::move(per_frame);
}

void TrackView::DrawArmMask(int index, mjrRect viewport) {
  const mjModel* m = context_->model();
  index = std::clamp(index, 0, frame_count() - 1);
  const Frame& frame = track_.frames[index];
  if (!cameras_.empty()) camera_ = cameras_[index];
  Pose(m, data_.get(), frame.qpos.data());
  mjv_updateScene(m, data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  for (int g = 0; g < scene_.ngeom; ++g) {  // the floor is not the arm: not drawn
    const int type = scene_.geoms[g].type;
    if (type == mjGEOM_PLANE || type == mjGEOM_HFIELD) scene_.geoms[g].segid = -1;
  }
  mjr_rectangle(viewport, 0, 0, 0, 1);
  scene_.flags[mjRND_SEGMENT] = scene_.flags[mjRND_IDCOLOR] = 1;
  mjr_render(SceneRect(viewport), &scene_, context_->con());
  scene_.flags[mjRND_SEGMENT] = scene_.flags[mjRND_IDCOLOR] = 0;
}

void TrackView::Pose(const mjModel* m, mjData* d, const double* qpos) {
  mju_copy(d->qpos, qpos, m->nq);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);
}

const Frame& TrackView::BuildScene(int index) {
  const mjModel* m = context_->model();
  index = std::clamp(index, 0, frame_count() - 1);
  const Frame& frame = track_.frames[index];
  if (!cameras_.empty()) camera_ = cameras_[index];
  Pose(m, data_.get(), frame.qpos.data());
  data_->time = frame.t;
  mjv_updateScene(m, data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  ghost_first_ = scene_.ngeom;
  if (ghost_) {
    // Only the moving bodies: the static world (floor, base) is already in the scene.
    mjv_addGeoms(m, ghost_.get(), &option_, nullptr, mjCAT_DYNAMIC, &scene_);
    int kept = ghost_first_;
    for (int g = ghost_first_; g < scene_.ngeom; ++g) {
      if (CoincidesWithArm(m, scene_.geoms[g], data_.get())) continue;
      mjvGeom& geom = scene_.geoms[kept++] = scene_.geoms[g];
      geom.rgba[0] = figures::kGhostColour.r;  // one flat colour unlike any link's
      geom.rgba[1] = figures::kGhostColour.g;
      geom.rgba[2] = figures::kGhostColour.b;
      geom.rgba[3] = kGhostAlpha;
      geom.emission = kGhostEmission;  // bright whatever the light: it reads as a marker
      geom.transparent = 1;
      geom.reflectance = 0;
      // Decor casts no shadow (mjr_render): a ghost's shadow on the floor would read as a
      // second, dark arm.
      geom.category = mjCAT_DECOR;
    }
    scene_.ngeom = kept;
  }
  return frame;
}

bool TrackView::GhostMaskStale(int index) const {
  // 1e-5 rad or 1e-5 m moves a link of a metre by 0.01 mm: far below a pixel at any clip size.
  constexpr double kTolerance = 1e-5;
  if (!mask_drawn_) return true;
  index = std::clamp(index, 0, frame_count() - 1);
  const std::vector<double>& q = track_.frames[index].qpos;
  for (size_t i = 0; i < q.size(); ++i)
    if (std::fabs(q[i] - mask_qpos_[i]) > kTolerance) return true;
  const mjvCamera& c = cameras_.empty() ? camera_ : cameras_[index];
  const mjvCamera& m = mask_camera_;
  bool moved = c.type != m.type || c.fixedcamid != m.fixedcamid ||
               std::fabs(c.distance - m.distance) > kTolerance ||
               std::fabs(c.azimuth - m.azimuth) > kTolerance ||
               std::fabs(c.elevation - m.elevation) > kTolerance;
  for (int i = 0; i < 3; ++i) moved = moved || std::fabs(c.lookat[i] - m.lookat[i]) > kTolerance;
  return moved;
}

void TrackView::DrawGhostMask(int index, mjrRect viewport, const ModelRenderContext& into) {
  if (!ghost_) {
    mjr_rectangle(viewport, 0, 0, 0, 1);
    return;
  }
  const Frame& frame = BuildScene(index);
  mask_qpos_ = frame.qpos;  // same size every frame: no allocation after the first
  mask_camera_ = camera_;
  mask_drawn_ = true;
  // In segmentation mode a geom is drawn in the colour of segid + 1 (segid -1: black): the arm
  // in black still hides the ghost behind it. The floor is left out (the ghost is above it), and
  // shadows, reflections and the skybox are off: the pass costs little next to the frame's.
  int kept = 0;
  for (int g = 0; g < scene_.ngeom; ++g) {
    const mjvGeom& geom = scene_.geoms[g];
    if (geom.type == mjGEOM_PLANE || geom.type == mjGEOM_HFIELD) continue;
    mjvGeom& k = scene_.geoms[kept++] = geom;
    k.segid = g < ghost_first_ ? -1 : 0;
    if (g >= ghost_first_) {  // opaque: the mask is where the ghost is, not how much of it
      k.transparent = 0;
      k.rgba[3] = 1;
    }
  }
  scene_.ngeom = kept;
  mjr_rectangle(viewport, 0, 0, 0, 1);
  const mjtByte shadow = scene_.flags[mjRND_SHADOW], reflection = scene_.flags[mjRND_REFLECTION],
                skybox = scene_.flags[mjRND_SKYBOX];
  scene_.flags[mjRND_SHADOW] = scene_.flags[mjRND_REFLECTION] = scene_.flags[mjRND_SKYBOX] = 0;
  scene_.flags[mjRND_SEGMENT] = scene_.flags[mjRND_IDCOLOR] = 1;
  mjr_render(SceneRect(viewport), &scene_, into.con());
  scene_.flags[mjRND_SEGMENT] = scene_.flags[mjRND_IDCOLOR] = 0;
  scene_.flags[mjRND_SHADOW] = shadow;
  scene_.flags[mjRND_REFLECTION] = reflection;
  scene_.flags[mjRND_SKYBOX] = skybox;
}

void TrackView::Draw(int index, mjrRect viewport) {
  const Frame& frame = BuildScene(index);
  const mjrContext* con = context_->con();
  const TileLayout layout = Layout(viewport);
  mjr_render(layout.scene, &scene_, con);
  if (overlays_) {
    const figures::Colour& c = figures::kPanelColour;
    if (layout.panel.width > 0 && layout.panel.height > 0)
      mjr_rectangle(layout.panel, c.r, c.g, c.b, 1);
    if (strip_ && layout.strip.height > 0) strip_->Draw(layout.strip, frame.t, con);
    if (layout.caption.height > 0)
      DrawCaption(layout.caption, track_.label, subtitle_, frame.t, con, layout.big_lines);
    if (layout.table.height > 0) table_.Draw(layout.table, frame.values, con);
  }
  if (viewport.left > 0)  // separator from the viewport on the left
    mjr_rectangle(mjrRect{viewport.left, viewport.bottom, 2, viewport.height}, 0.05f, 0.05f, 0.05f,
                  1);
}

}  // namespace armbench::video
