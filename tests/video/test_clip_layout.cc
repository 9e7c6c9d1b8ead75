// SPDX-License-Identifier: MIT
// Clip layout: the overlays live in a panel of their own (the 3D scene's pixels are identical
// with and without them), the ghost target is drawn in a colour unlike the arm's, and each tile's
// camera frames that tile's own motion so the arm covers at least a third of the tile's height — on
// a synthetic ER3 track and on the real runs of the five-controller clip (arm3_all) and the
// observer study clip (er3_table2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <vector>

#include "build_info.h"
#include "figures/palette.h"
#include "model/arm_model.h"
#include "runner/batch.h"
#include "runner/metrics.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "studies/study.h"
#include "video/clip.h"
#include "video/follow_camera.h"
#include "video/frame_renderer.h"
#include "video/framing.h"
#include "video/run_track.h"
#include "video/tile_layout.h"

namespace armbench::video::test_clip_layout {
namespace {

constexpr int kW = 640, kH = 480;

class ClipLayout : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadMjcf(std::string(ARMBENCH_SOURCE_DIR) + "/models/er3.xml", "er3");
  }
  Track MakeTrack(bool ghost) const {
    Track t;
    t.model = model_.get();
    t.label = "er3_table2";
    t.subtitle = "controller pd_gravity";
    t.columns = {"tau [N m]", "linear"};
    t.limit_column = 0;
    t.limits.assign(model_->nq, 1.0);  // every value beyond: drawn red
    for (int k = 0; k < 4; ++k) {
      Frame f;
      f.t = k * 0.1;
      f.qpos.assign(model_->nq, 0.0);
      f.qpos[1] = -0.3 + 0.1 * k;
      f.qpos[2] = 0.4;
      f.values.assign(model_->nq * 2, -0.0004 * (k + 1));
      t.frames.push_back(f);
    }
    if (ghost) {
      t.ghost_qpos.assign(model_->nq, 0.0);
      t.ghost_qpos[0] = 1.2;
      t.ghost_qpos[1] = 0.5;
    }
    return t;
  }
  std::vector<unsigned char> Render(const Track& t, bool overlays, mjrRect* scene = nullptr,
                                    std::vector<unsigned char>* arm = nullptr) const {
    ClipOptions o;
    o.width = kW;
    o.height = kH;
    o.overlays = overlays;
    o.camera = "front";  // the same view with and without the ghost (the free one frames it)
    const std::vector<Track> tracks{t};  // the renderer keeps a view of them: must outlive it
    FrameRenderer r(tracks, o, RenderQuality::kFast);
    if (scene) *scene = r.scene_rect(0);
    if (arm) *arm = r.ArmMask(2);
    std::vector<unsigned char> rgb(r.frame_bytes());
    r.RenderClipFrame(2, rgb.data());
    return rgb;
  }
  MjModelPtr model_;
};

bool SamePixel(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, size_t i) {
  return a[i] == b[i] && a[i + 1] == b[i + 1] && a[i + 2] == b[i + 2];
}

bool Inside(const mjrRect& r, int x, int y) {
  return x >= r.left && x < r.left + r.width && y >= r.bottom && y < r.bottom + r.height;
}

// The overlay draws only in its panel: the scene's pixels are byte-identical with and without
// it, the scene keeps at least two thirds of the tile, and it shows the arm (not a flat fill).
TEST_F(ClipLayout, OverlaysNeverTouchTheScene) {
  const Track t = MakeTrack(true);
  mjrRect scene;
  const auto with = Render(t, true, &scene), without = Render(t, false);
  // The overlay changes pixels only outside the scene (in its panel); the scene is
  // byte-identical with and without it.
  long changed = 0, in_scene = 0, distinct = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const size_t i = (static_cast<size_t>(y) * kW + x) * 3;
      const bool differs = !SamePixel(with, without, i);
      changed += differs;
      if (!Inside(scene, x, y)) continue;
      in_scene += differs;
      distinct += x + 1 < kW && with[i] != with[i + 3];
    }
  ASSERT_GT(changed, 1000) << "the overlay drew nothing";
  EXPECT_EQ(in_scene, 0) << "overlay pixels inside the scene";
  EXPECT_GE(3 * scene.width * scene.height, 2 * kW * kH)
      << "the panel takes more than a third of the tile";
  EXPECT_GT(distinct, 1000) << "the scene is a flat background";  // the arm is in it
}

// The ghost target is yellow (red and green over blue by 30 levels), ringed by an outline drawn
// only where the ghost is, and its mean colour is at least 40 levels from the arm's.
TEST_F(ClipLayout, GhostYellowOutlinedUnlikeArm) {
  std::vector<unsigned char> arm;
  const auto with = Render(MakeTrack(true), false, nullptr, &arm),
             without = Render(MakeTrack(false), false);
  // Ghost pixels: where the two renders differ (the same fixed camera for both: the free one
  // would frame the ghost too and move everything). Their colour
  // leans to the ghost's yellow (red and green well above blue), unlike the ER3's white, grey and
  // orange links' blend.
  // The outline: pixels in the outline colour, all where the ghost changed the frame, enough
  // of them to ring the ghost at 640x480 (2 px wide), and none without a ghost.
  const auto outline = [](const std::vector<unsigned char>& rgb, size_t i) {
    const figures::Colour& c = figures::kGhostOutlineColour;
    return rgb[i] == static_cast<unsigned char>(255 * c.r) &&
           rgb[i + 1] == static_cast<unsigned char>(255 * c.g) &&
           rgb[i + 2] == static_cast<unsigned char>(255 * c.b);
  };
  long rim = 0, rim_elsewhere = 0, rim_without = 0;
  for (size_t i = 0; i + 2 < with.size(); i += 3) {
    rim += outline(with, i);
    rim_elsewhere += outline(with, i) && SamePixel(with, without, i);
    rim_without += outline(without, i);
  }
  EXPECT_GT(rim, 400) << "no outline around the ghost";
  EXPECT_EQ(rim_elsewhere, 0);
  EXPECT_EQ(rim_without, 0);
  // The outline is a rim, not a fill: most of the ghost keeps its colour.
  double r = 0, g = 0, b = 0;
  long n = 0;
  for (size_t i = 0; i + 2 < with.size(); i += 3) {
    if (SamePixel(with, without, i) || outline(with, i)) continue;
    r += with[i];
    g += with[i + 1];
    b += with[i + 2];
    ++n;
  }
  std::printf("ghost at 640x480: %ld px inside, %ld px outline\n", n, rim);
  ASSERT_GT(n, 2000) << "ghost not visible at 640x480";
  EXPECT_GT(g / n, b / n + 30) << "ghost not yellow: mean rgb " << r / n << " " << g / n << " "
                               << b / n;
  EXPECT_GT(r / n, b / n + 30);
  // And unlike the arm's own mean colour (its pixels in the render without the ghost).
  double ar = 0, ag = 0, ab = 0;
  long an = 0;
  for (size_t i = 0; i + 2 < without.size(); i += 3)
    if (arm[i / 3]) {
      ar += without[i];
      ag += without[i + 1];
      ab += without[i + 2];
      ++an;
    }
  ASSERT_GT(an, 2000);
  const double dr = r / n - ar / an, dg = g / n - ag / an, db = b / n - ab / an;
  EXPECT_GT(std::sqrt(dr * dr + dg * dg + db * db), 40)
      << "arm mean rgb " << ar / an << " " << ag / an << " " << ab / an;
}

// A settled arm keeps its ghost mask (no mask pass): the frame equals one rendered afresh.
TEST_F(ClipLayout, ReusedGhostMaskGivesTheSameFrame) {
  Track t = MakeTrack(true);
  t.frames[3].qpos = t.frames[2].qpos;  // the arm holds still from frame 2 to 3
  ClipOptions o;
  o.camera = "front";  // a fixed camera: the mask may be reused
  const std::vector<Track> tracks{t};
  FrameRenderer reused(tracks, o, RenderQuality::kFast), fresh(tracks, o, RenderQuality::kFast);
  std::vector<unsigned char> a(reused.frame_bytes()), b(fresh.frame_bytes());
  reused.RenderClipFrame(2, a.data());
  reused.RenderClipFrame(3, a.data());
  fresh.RenderClipFrame(3, b.data());
  EXPECT_TRUE(a == b);
  // And a moving arm gets a new mask: frame 1 after frame 3 equals frame 1 afresh.
  reused.RenderClipFrame(1, a.data());
  FrameRenderer fresh1(tracks, o, RenderQuality::kFast);
  fresh1.RenderClipFrame(1, b.data());
  EXPECT_TRUE(a == b);
}

// Height [px] of the rows of tile i (in its scene) where the mask (of a frame `width` px wide)
// has an arm pixel.
int ArmHeight(const std::vector<unsigned char>& mask, const mjrRect& vp, int width = kW) {
  int lo = vp.bottom + vp.height, hi = -1;
  for (int y = vp.bottom; y < vp.bottom + vp.height; ++y)
    for (int x = vp.left; x < vp.left + vp.width; ++x)
      if (mask[static_cast<size_t>(y) * width + x]) {
        lo = std::min(lo, y);
        hi = std::max(hi, y);
        break;
      }
  return hi < lo ? 0 : hi - lo + 1;
}

// With the free (following) camera the ER3 arm covers at least a third of the tile's height in
// every frame of a synthetic track.
TEST_F(ClipLayout, ArmFillsAThirdOfTheTile) {
  const std::vector<Track> tracks{MakeTrack(true)};
  ClipOptions o;
  FrameRenderer r(tracks, o, RenderQuality::kFast);
  for (int k = 0; k < r.clip_frames(); ++k)
    EXPECT_GE(ArmHeight(r.ArmMask(k), r.viewport(0)), kH / 3) << "frame " << k;
}

// The recorded tracks of every run of a scenario, as the runner hands them to the clip; the
// runs own the models the tracks point to.
struct Recorded {
  std::deque<PreparedRun> runs;
  std::vector<Track> tracks;
};

void Record(const std::string& name, double fps, Recorded* out) {
  const Scenario parent = LoadScenario(std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/" + name, {},
                                       RegisteredStudyCatalog());
  for (const ChildSpec& c : ExpandChildren(parent)) {
    PreparedRun& run =
        out->runs.emplace_back(PrepareRun(c.label.empty() ? parent : ChildScenario(parent, c)));
    RunOutput result = ExecuteRun(run);
    const nlohmann::json metrics = ComputeMetrics(run, result.record);
    // The track as run and compare build it (video/run_track.h).
    out->tracks.push_back(
        TrackOfRun(MakeRunView(run, 0, c.label, false, result.record, metrics), parent.name, fps));
  }
}

// Whether the mask has an arm pixel on the border of the tile's scene: an arm the camera
// clips (the 8 % framing margin keeps a framed arm off it).
bool TouchesBorder(const std::vector<unsigned char>& mask, const mjrRect& scene, int width) {
  const auto at = [&](int x, int y) { return mask[static_cast<size_t>(y) * width + x] != 0; };
  for (int x = scene.left; x < scene.left + scene.width; ++x)
    if (at(x, scene.bottom) || at(x, scene.bottom + scene.height - 1)) return true;
  for (int y = scene.bottom; y < scene.bottom + scene.height; ++y)
    if (at(scene.left, y) || at(scene.left + scene.width - 1, y)) return true;
  return false;
}

// The camera path of a tile: one view direction throughout, and between consecutive frames a
// zoom (ratio of distances) and a move across the view within the limits the path states,
// which are at most the fastest pace's: the view follows the arm, it never jumps or shakes.
void ExpectSmoothPath(const FollowPath& p, const Track& track, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_FALSE(p.cameras.empty());
  const mjvCamera& c0 = p.cameras.front();
  const View v = ViewOf(45, 1, c0.azimuth, c0.elevation);  // the axes only
  const auto position = [&](const mjvCamera& c, const double* axis) {
    double r = 0;
    for (int i = 0; i < 3; ++i) r += (c.lookat[i] - c.distance * v.forward[i]) * axis[i];
    return r;
  };
  double lateral = 0, zoom = 0;  // the largest per-frame changes
  for (size_t i = 1; i < p.cameras.size(); ++i) {
    const mjvCamera &a = p.cameras[i - 1], &b = p.cameras[i];
    ASSERT_EQ(b.azimuth, c0.azimuth);
    ASSERT_EQ(b.elevation, c0.elevation);
    const double across = std::hypot(position(b, v.right) - position(a, v.right),
                                     position(b, v.up) - position(a, v.up)) /
                          std::min(a.distance, b.distance);
    const double ratio = std::fabs(std::log(b.distance / a.distance));
    EXPECT_LE(across, p.max_lateral_step * (1 + 1e-9)) << "frame " << i;
    EXPECT_LE(ratio, p.max_zoom_step * (1 + 1e-9) + 1e-12) << "frame " << i;
    lateral = std::max(lateral, across);
    zoom = std::max(zoom, ratio);
  }
  std::printf(
      "  camera: elevation %.0f, pace zoom %g/s lateral %g/s smoothed %g s; largest "
      "change per frame: distance x %.3f, across %.1f %% of it\n",
      c0.elevation, p.pace.zoom, p.pace.lateral, p.pace.smoothing, std::exp(zoom), 100 * lateral);
  // Per second of the recording (its frames lie on the 1 ms steps: 1/30 s apart on average).
  const double dt = (track.frames.back().t - track.frames.front().t) / (track.frames.size() - 1);
  EXPECT_LE(p.max_zoom_step, kFollowMaxZoom * dt * (1 + 1e-9));
  EXPECT_LE(p.max_lateral_step, kFollowMaxLateral * dt * (1 + 1e-9));
}

// In every frame of the clip (width x height) the arm is inside its tile's scene (never
// clipped) and its bounding box covers at least a third of the tile's height (the camera
// follows the arm; the panel leaves the scene most of the tile), and the camera's path is
// smooth (ExpectSmoothPath). Prints the smallest and the median share of the tile's height.
void ExpectArmsFillTheirTiles(const std::vector<Track>& tracks, int width, int height) {
  ClipOptions o;
  o.width = width;
  o.height = height;
  FrameRenderer r(tracks, o, RenderQuality::kFast);
  const int n = static_cast<int>(tracks.size());
  std::vector<std::vector<int>> heights(n);
  std::vector<int> clipped(n, 0);
  for (int k = 0; k < r.clip_frames(); ++k) {
    const std::vector<unsigned char> mask = r.ArmMask(k);
    for (int i = 0; i < n; ++i) {
      heights[i].push_back(ArmHeight(mask, r.viewport(i), width));
      clipped[i] += TouchesBorder(mask, r.scene_rect(i), width);
    }
  }
  for (int i = 0; i < n; ++i) {
    const std::string what =
        tracks[i].label + " at " + std::to_string(width) + "x" + std::to_string(height);
    const int tile = r.viewport(i).height;
    const std::vector<int>& h = heights[i];
    const size_t low = std::min_element(h.begin(), h.end()) - h.begin();
    std::vector<int> sorted = h;
    std::sort(sorted.begin(), sorted.end());
    const mjrRect sc = r.scene_rect(i);
    std::printf(
        "%s: scene %dx%d of %dx%d, arm height / tile height: min %.1f %% (t = %.2f s), median %.0f "
        "%% of %zu "
        "frames\n",
        what.c_str(), sc.width, sc.height, r.viewport(i).width, tile, 100.0 * h[low] / tile,
        tracks[i].frames[low].t, 100.0 * sorted[sorted.size() / 2] / tile, h.size());
    for (size_t k = 0; k < h.size(); ++k)
      EXPECT_GE(3 * h[k], tile) << what << ", t = " << tracks[i].frames[k].t << " s";
    EXPECT_EQ(clipped[i], 0) << what << ": frames with the arm on the scene's border";
    ExpectSmoothPath(r.follow_path(i), tracks[i], what);
  }
}

// One test per size: each renders the five tiles' masks of every frame of the clip at its
// default 30 fps (within ctest's timeout).
void ExpectFiveControllerTilesFilled(int width, int height) {
  Recorded r;
  constexpr double kFps = 30;
  Record("arm3_all.json", kFps, &r);
  ASSERT_EQ(r.tracks.size(), 5u);
  ExpectArmsFillTheirTiles(r.tracks, width, height);
}

// ExpectArmsFillTheirTiles on the five-controller clip (arm3_all) at 640x480, the default size.
TEST(ClipLayoutRuns, FiveTilesFrameTheirArmAt640x480) {
  ExpectFiveControllerTilesFilled(640, 480);  // the default size
}
// ExpectArmsFillTheirTiles on the five-controller clip at 640x360 (213x180 tiles).
TEST(ClipLayoutRuns, FiveTilesFrameTheirArmAt640x360) {
  ExpectFiveControllerTilesFilled(640, 360);  // 213x180 tiles, the smallest font
}
// ExpectArmsFillTheirTiles on the five-controller clip at 1280x720.
TEST(ClipLayoutRuns, FiveTilesFrameTheirArmAt1280x720) {
  ExpectFiveControllerTilesFilled(1280, 720);
}

// ExpectArmsFillTheirTiles on the observer study's clip (er3_table2) at 640x480, 640x360 and
// 1280x720.
TEST(ClipLayoutRuns, ObserverStudyArmFillsItsTile) {
  Recorded r;
  constexpr double kFps = 10;
  Record("er3_table2.json", kFps, &r);
  ASSERT_EQ(r.tracks.size(), 1u);
  ExpectArmsFillTheirTiles(r.tracks, 640, 480);
  ExpectArmsFillTheirTiles(r.tracks, 640, 360);
  ExpectArmsFillTheirTiles(r.tracks, 1280, 720);
}

bool Within(const mjrRect& inner, const mjrRect& outer) {
  return inner.left >= outer.left && inner.bottom >= outer.bottom &&
         inner.left + inner.width <= outer.left + outer.width &&
         inner.bottom + inner.height <= outer.bottom + outer.height;
}
bool Overlap(const mjrRect& a, const mjrRect& b) {
  return a.width > 0 && a.height > 0 && b.width > 0 && b.height > 0 && a.left < b.left + b.width &&
         b.left < a.left + a.width && a.bottom < b.bottom + b.height &&
         b.bottom < a.bottom + a.height;
}

// The layout's text boxes lie whole in the panel, the panel in the tile, and none of them
// over the scene or the strip; a complete layout holds the caption and the table at full size.
void ExpectSoundLayout(const TileLayout& l, const mjrRect& tile, TextBox caption, TextBox table,
                       const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_TRUE(Within(l.scene, tile));
  EXPECT_GE(3 * l.scene.height, tile.height - l.strip.height) << "scene under a third";
  if (l.strip.height > 0) {
    EXPECT_TRUE(Within(l.strip, tile));
  }
  EXPECT_FALSE(Overlap(l.strip, l.scene));
  if (l.placement == PanelPlacement::kNone) return;
  EXPECT_TRUE(Within(l.panel, tile));
  EXPECT_FALSE(Overlap(l.panel, l.scene));
  EXPECT_FALSE(Overlap(l.panel, l.strip));
  EXPECT_TRUE(Within(l.caption, l.panel));
  EXPECT_EQ(l.caption.width, caption.width);
  EXPECT_EQ(l.caption.height, caption.height);
  if (!l.complete()) return;
  if (table.width > 0) {
    EXPECT_TRUE(Within(l.table, l.panel));
    EXPECT_FALSE(Overlap(l.table, l.caption));
    EXPECT_EQ(l.table.width, table.width);
    EXPECT_EQ(l.table.height, table.height);
  }
}

// Over tile sizes from 60x60 to 960x720, with and without a table and a strip, the layout is
// sound (ExpectSoundLayout): text whole inside the panel or left out, never over the scene.
TEST(TileLayout, TextFitsWholeOrIsLeftOut) {
  for (int w = 60; w <= 960; w += 37)
    for (int h = 60; h <= 720; h += 41)
      for (const TextBox caption : {TextBox{70, 26}, TextBox{150, 55}})
        for (const TextBox table : {TextBox{}, TextBox{80, 46}, TextBox{300, 127}})
          for (const int strip : {0, 90}) {
            const mjrRect tile{13, 7, w, h};
            const TileLayout l = LayOutTile(tile, caption, table, strip ? 60 : 0, strip);
            ExpectSoundLayout(l, tile, caption, table,
                              std::to_string(w) + "x" + std::to_string(h) + " table " +
                                  std::to_string(table.width) + " strip " + std::to_string(strip));
          }
}

// The panel goes beside a wide tile (640x240), under a smaller one with caption and table side
// by side (426x360) or stacked (200x400), and is left out of a tile too small (120x100).
TEST(TileLayout, WideSidePanelSmallTextUnder) {
  const TextBox caption{150, 55}, table{150, 74};
  EXPECT_EQ(LayOutTile({0, 0, 640, 240}, caption, table).placement, PanelPlacement::kSide);
  EXPECT_EQ(LayOutTile({0, 0, 426, 360}, caption, table).placement, PanelPlacement::kUnderBeside);
  EXPECT_EQ(LayOutTile({0, 0, 200, 400}, caption, table).placement, PanelPlacement::kUnderStacked);
  EXPECT_EQ(LayOutTile({0, 0, 120, 100}, caption, table).placement, PanelPlacement::kNone);
}

// The clips armbench makes (the controller study's five tiles, one to five controller tiles,
// the observer study's ER3 alone or beside another) at sizes from 320x240 up: the font chosen
// for the clip lets every tile show its caption and every table row whole.
TEST_F(ClipLayout, EveryTextRowFitsFrom320x240Up) {
  MjModelPtr arm3 = LoadMjcf(std::string(ARMBENCH_SOURCE_DIR) + "/models/arm3.xml", "arm3");
  Track controller;
  controller.model = arm3.get();
  controller.label = "arm3_all / sofpd_s";
  controller.columns = {"e [rad]", "tau [N m]"};
  Frame f;
  f.t = 12;
  f.qpos.assign(arm3->nq, 0.0);
  f.values.assign(arm3->nq * 2, -12.345);
  controller.frames = {f};
  Track observer = MakeTrack(false);
  observer.label = "er3_table2_paper_regime";
  observer.columns = {"tau [N m]", "linear", "stsmo", "momentum"};
  for (Frame& g : observer.frames) g.values.assign(model_->nq * 4, -123.456);
  // From which frame height on each case must show all its text (smaller tiles leave the table
  // out, never cut it: TextFitsWholeOrIsLeftOut); a plot strip wants 640x480 at least.
  struct Case {
    std::vector<Track> tracks;
    const char* name;
    int from_height;
  };
  const std::vector<Case> cases = {
      {{controller}, "1 controller", 240},
      {std::vector<Track>(5, controller), "5 controllers", 360},
      {std::vector<Track>(2, observer), "2 ER3 observer tiles", 360},
      {{observer}, "1 ER3 observer tile", 240},
  };
  for (const auto& [w, h] :
       {std::pair{320, 240}, std::pair{426, 240}, std::pair{640, 360}, std::pair{640, 480},
        std::pair{854, 480}, std::pair{1280, 720}, std::pair{1920, 1080}})
    for (const Case& c : cases)
      for (const StripKind strip : {StripKind::kNone, StripKind::kError}) {
        if (h < (strip == StripKind::kNone ? c.from_height : 480)) continue;
        ClipOptions o;
        o.width = w;
        o.height = h;
        o.strip = strip;
        o.camera = "front";  // the layout does not depend on the camera
        FrameRenderer r(c.tracks, o, RenderQuality::kFast);
        const std::string clip = std::to_string(w) + "x" + std::to_string(h) + " " + c.name;
        for (size_t i = 1; i < c.tracks.size(); ++i)  // one placement for all of a clip's tiles
          EXPECT_EQ(static_cast<int>(r.layout(static_cast<int>(i)).placement),
                    static_cast<int>(r.layout(0).placement))
              << clip;
        for (size_t i = 0; i < c.tracks.size(); ++i) {
          const TileLayout l = r.layout(static_cast<int>(i));
          const std::string what = std::to_string(w) + "x" + std::to_string(h) + " " + c.name +
                                   (strip == StripKind::kNone ? "" : " with a strip");
          EXPECT_TRUE(l.complete()) << what << ": text left out";
          EXPECT_TRUE(Within(l.caption, l.panel) && Within(l.table, l.panel) &&
                      !Overlap(l.caption, l.table) && !Overlap(l.panel, l.scene) &&
                      Within(l.panel, r.viewport(static_cast<int>(i))))
              << what;
          EXPECT_GT(l.table.height, 0) << what;
        }
      }
}

// One ER3 tile's side panel, narrower caption than table: the caption takes the big font where
// that leaves the scene exactly as large as with the normal one.
TEST_F(ClipLayout, RoomySidePanelGetsABigCaption) {
  Track observer = MakeTrack(false);
  observer.columns = {"tau [N m]", "linear", "stsmo", "momentum"};
  for (Frame& g : observer.frames) g.values.assign(model_->nq * 4, -123.456);
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1280, 720}}) {
    ClipOptions o;
    o.width = w;
    o.height = h;
    o.camera = "front";
    const std::vector<Track> tracks{observer};
    FrameRenderer r(tracks, o, RenderQuality::kFast);
    const TileLayout l = r.layout(0);
    EXPECT_EQ(l.placement, PanelPlacement::kSide) << w << "x" << h;
    EXPECT_GT(l.big_lines, 0) << w << "x" << h;
    EXPECT_TRUE(Within(l.caption, l.panel) && !Overlap(l.caption, l.table)) << w << "x" << h;
  }
}

// The top-left pixel of a frame (background) is not black: its r + g + b exceeds 150.
TEST_F(ClipLayout, BackgroundIsNotBlack) {
  const auto rgb = Render(MakeTrack(false), true);
  const size_t top_left = (static_cast<size_t>(kH - 1) * kW) * 3;  // rows bottom-up
  EXPECT_GT(rgb[top_left] + rgb[top_left + 1] + rgb[top_left + 2], 150);
}

}  // namespace
}  // namespace armbench::video::test_clip_layout
