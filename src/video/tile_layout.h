// SPDX-License-Identifier: MIT
// Where the parts of one tile go: the 3D scene, the optional plot strip, and the panel with the
// caption and the numeric table, so that no text row is ever cut and the scene keeps as much of
// the tile as the text leaves.
#pragma once

#include <mujoco/mujoco.h>

#include <optional>

namespace armbench::video {

// The size [px] of a block of text (the caption or the table); 0 x 0 for none.
struct TextBox {
  int width = 0, height = 0;
};

enum class PanelPlacement {
  kUnderBeside,   // panel under the scene: caption at its left, table at its right
  kUnderStacked,  // panel under the scene: caption over table
  kSide,          // panel right of the scene, full tile height: caption over table
  kCaptionOnly,   // panel under the scene, the table left out (it fits nowhere)
  kNone,          // no text fits: the scene takes the tile
};

struct TileLayout {
  PanelPlacement placement = PanelPlacement::kNone;
  mjrRect scene{0, 0, 0, 0};    // the 3D view
  mjrRect strip{0, 0, 0, 0};    // the plot strip (height 0: none), between scene and panel
  mjrRect panel{0, 0, 0, 0};    // the panel's background (height or width 0: none)
  mjrRect caption{0, 0, 0, 0};  // inside panel
  mjrRect table{0, 0, 0, 0};    // inside panel (0 x 0: no table)
  int big_lines = 0;            // caption lines in the big font (set by TrackView::Layout)
  // Every row of the caption and the table is inside the panel (nothing left out).
  bool complete() const {
    return placement != PanelPlacement::kCaptionOnly && placement != PanelPlacement::kNone;
  }
};

// The layout of a tile in OpenGL pixels (origin bottom-left). Of the placements whose text fits
// the tile whole and leave the scene at least a third of the tile's height (with a strip: a
// quarter), the one whose scene holds the largest square (an arm is about as tall as wide; a
// side panel wins only when the tile is wide); ties go to the panel under the scene. A strip of
// strip_max px (0: none) gives way down to strip_min where the scene would keep less than a
// third; a side panel is not offered with a strip. `only` restricts the choice to one placement
// (a clip lays out all its tiles alike); where that placement does not fit, the result is as
// if nothing but the caption, or nothing at all, fitted. Pure arithmetic, no allocation.
TileLayout LayOutTile(mjrRect tile, TextBox caption, TextBox table, int strip_min = 0,
                      int strip_max = 0, std::optional<PanelPlacement> only = std::nullopt);

}  // namespace armbench::video
